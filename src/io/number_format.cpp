#include "gaittune/io/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace gaittune::io {

std::string shortest(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[64];
  const auto r = std::to_chars(b, b + sizeof b, v);  // no precision: the shortest exact round trip
  return std::string(b, r.ptr);
}

namespace {
// "1e-07" -> "1.0e-07"; "100" -> "100.0" only when integral too is asked for.
std::string withPoint(std::string s, bool integral) {
  if (s.find_first_of(".n") != std::string::npos) return s;  // has a point, or nan/inf
  const auto e = s.find('e');
  if (e != std::string::npos) return s.insert(e, ".0");
  return integral ? s + ".0" : s;
}
}  // namespace

std::string yamlNumber(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return withPoint(shortest(v), false);
}

std::string doubleLiteral(double v) {
  if (!std::isfinite(v)) return shortest(v);
  return withPoint(shortest(v), true);
}

std::string significant(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits < 1 ? 1 : digits, v);
  std::string s = b;
  if (s == "-0") s = "0";  // a sign on zero tells a reader nothing
  return s;
}

}  // namespace gaittune::io
