// io::shortest / yamlNumber / significant (io/number_format.hpp): every double the tool writes reads back bit for bit
// through each reader the tool and its users have (strtod, yaml-cpp, the CSV reader, nlohmann JSON), the text is the
// shortest that does, and people's numbers have 4 significant digits.
#include "gaittune/io/number_format.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "gaittune/control/controller_params.hpp"
#include "gaittune/io/files.hpp"
#include "support/temp_dir.hpp"

namespace gaittune::io {
namespace {

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Awkward values: random bit patterns over the whole range (NaN payloads skipped: no text format keeps them),
// subnormals, the extremes, signed zero, and decimals that have no exact binary form.
std::vector<double> samples() {
  std::vector<double> v = {0.1,
                           0.2,
                           0.3,
                           0.05,
                           1.6,
                           1e300,
                           -1e300,
                           1e-300,
                           0.0,
                           -0.0,
                           1.0,
                           100.0,
                           123456789012345678.0,
                           DBL_MAX,
                           -DBL_MAX,
                           DBL_MIN,
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           DBL_MIN / 3,
                           std::nextafter(DBL_MIN, 0.0),
                           2.2250738585072011e-308,
                           0.1 + 0.2,
                           1.0 / 3,
                           M_PI,
                           std::nextafter(1.0, 2.0),
                           std::nextafter(1.0, 0.0)};
  std::mt19937_64 rng(20261216);
  while (v.size() < 20000) {
    const double x = std::bit_cast<double>(rng());
    if (!std::isnan(x)) v.push_back(x);
  }
  // Subnormals with random mantissas.
  for (int i = 0; i < 2000; ++i) v.push_back(std::bit_cast<double>(rng() & 0x800FFFFFFFFFFFFFull));
  return v;
}

int significantDigits(const std::string& s) {
  const auto e = s.find_first_of("eE");
  const std::string mant = s.substr(0, e);
  std::string d;
  for (char c : mant)
    if (c >= '0' && c <= '9') d += c;
  const auto first = d.find_first_not_of('0');
  if (first == std::string::npos) return 1;
  d = d.substr(first);
  // Trailing zeros of an integer ("100") are placeholders, not significant digits.
  while (d.size() > 1 && d.back() == '0') d.pop_back();
  return static_cast<int>(d.size());
}

TEST(NumberFormat, ShortestReadsBackBitForBitWithStrtod) {
  for (double v : samples()) {
    const std::string s = shortest(v);
    EXPECT_TRUE(sameBits(std::strtod(s.c_str(), nullptr), v)) << s;
  }
}

TEST(NumberFormat, ShortestIsTheShortest) {
  // The fewest significant digits that read back, found by printf alone (independent of std::to_chars): the text
  // has exactly that many digits, or (an integer in fixed notation, printed exactly, where it is no longer) is no
  // longer than the scientific text of that many digits.
  int checked = 0;
  for (double v : samples()) {
    if (v == 0 || !std::isfinite(v)) continue;
    char sci[64];
    int m = 1;
    for (; m <= 17; ++m) {
      std::snprintf(sci, sizeof sci, "%.*e", m - 1, v);
      if (sameBits(std::strtod(sci, nullptr), v)) break;
    }
    ASSERT_LE(m, 17);
    const std::string s = shortest(v);
    EXPECT_LE(s.size(), std::string(sci).size()) << s << " is longer than " << sci;
    if (s.find_first_of(".e") != std::string::npos) {  // braces: gtest's macro is an if/else (-Wdangling-else)
      EXPECT_EQ(significantDigits(s), m) << s << " vs " << sci;
    }
    ++checked;
  }
  EXPECT_GT(checked, 20000);
  EXPECT_EQ(shortest(0.05), "0.05");
  EXPECT_EQ(shortest(0.3), "0.3");
  EXPECT_EQ(shortest(1.6), "1.6");
  EXPECT_EQ(shortest(-0.0), "-0");
  EXPECT_EQ(shortest(1e300), "1e+300");
}

TEST(NumberFormat, YamlNumbersReadBackBitForBitWithYamlCpp) {
  for (double v : samples()) {
    const std::string s = yamlNumber(v);
    const YAML::Node n = YAML::Load("x: " + s)["x"];
    double back = 0;
    ASSERT_NO_THROW(back = n.as<double>()) << s;
    EXPECT_TRUE(sameBits(back, v)) << s;
    // YAML 1.1 readers (PyYAML, ROS 2 tools) take an exponent without a point for a string.
    if (s.find('e') != std::string::npos) {
      EXPECT_NE(s.find('.'), std::string::npos) << s;
    }
  }
  // Non-finite values the way YAML spells them.
  EXPECT_EQ(yamlNumber(NAN), ".nan");
  EXPECT_EQ(yamlNumber(INFINITY), ".inf");
  EXPECT_EQ(yamlNumber(-INFINITY), "-.inf");
  EXPECT_TRUE(std::isnan(YAML::Load("x: .nan")["x"].as<double>()));
  EXPECT_EQ(YAML::Load("x: " + yamlNumber(INFINITY))["x"].as<double>(), INFINITY);
  EXPECT_EQ(YAML::Load("x: " + yamlNumber(-INFINITY))["x"].as<double>(), -INFINITY);
  EXPECT_EQ(yamlNumber(1e-7), "1.0e-07");
}

TEST(NumberFormat, DoubleLiteralsAlwaysHaveAPoint) {
  EXPECT_EQ(doubleLiteral(100), "100.0");
  EXPECT_EQ(doubleLiteral(0.05), "0.05");
  EXPECT_EQ(doubleLiteral(1e300), "1.0e+300");
  for (double v : samples()) {
    const std::string s = doubleLiteral(v);
    EXPECT_NE(s.find('.'), std::string::npos) << s;
    EXPECT_TRUE(sameBits(std::strtod(s.c_str(), nullptr), v)) << s;
  }
}

TEST(NumberFormat, CsvWriterRoundTripsEveryDouble) {
  const std::string dir = gaittune::testing::uniqueTempDir("numfmt");
  const std::vector<double> v = samples();
  {
    CsvWriter w(dir + "/x.csv", {"a", "b", "c", "d"});
    for (size_t i = 0; i + 4 <= v.size(); i += 4) w.row({v[i], v[i + 1], v[i + 2], v[i + 3]});
    w.row({NAN, INFINITY, -INFINITY, -0.0});
    w.close();
  }
  const CsvTable t = readCsv(dir + "/x.csv");
  ASSERT_EQ(t.rows.size(), v.size() / 4 + 1);
  for (size_t i = 0; i + 4 <= v.size(); i += 4)
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(sameBits(t.rows[i / 4][k], v[i + k])) << v[i + k];
  const auto& last = t.rows.back();
  EXPECT_TRUE(std::isnan(last[0]));
  EXPECT_EQ(last[1], INFINITY);
  EXPECT_EQ(last[2], -INFINITY);
  EXPECT_TRUE(sameBits(last[3], -0.0));
  // And it is the short text, not 17 digits.
  EXPECT_NE(readFile(dir + "/x.csv").find("\n0.1,0.2,0.3,0.05\n"), std::string::npos);
}

TEST(NumberFormat, JsonDumpRoundTripsEveryFiniteDouble) {
  // summary.json, robustness.json, state files and cycle.json are nlohmann dumps: exact too.
  nlohmann::json j = nlohmann::json::array();
  const std::vector<double> v = samples();
  for (double x : v) j.push_back(x);
  const nlohmann::json back = nlohmann::json::parse(j.dump());
  for (size_t i = 0; i < v.size(); ++i) EXPECT_TRUE(sameBits(back[i].get<double>(), v[i])) << v[i];
  EXPECT_EQ(nlohmann::json(0.05).dump(), "0.05");
}

TEST(NumberFormat, ControllerParamsFileRoundTripsAndIsShort) {
  ControllerParams p;
  p.splineMin = 0.05;
  p.kRoll = 1234.5678901234567;
  p.sigmaCut = std::numeric_limits<double>::denorm_min();
  p.groundMass = 1e12;
  const std::string y = p.toYaml();
  EXPECT_NE(y.find("spline_min: 0.05  #"), std::string::npos) << y;
  const ControllerParams q = ControllerParams::fromYamlString(y, "test");
  for (const auto& s : ControllerParams::specs()) EXPECT_TRUE(sameBits(p.value(s), q.value(s))) << s.name;
}

TEST(NumberFormat, SignificantDigitsForPeople) {
  EXPECT_EQ(significant(0.050000000000000003), "0.05");
  EXPECT_EQ(significant(1234.56), "1235");
  EXPECT_EQ(significant(12345.6), "1.235e+04");
  EXPECT_EQ(significant(0.29999999999999999), "0.3");
  EXPECT_EQ(significant(M_PI, 3), "3.14");
  EXPECT_EQ(significant(-0.0), "0");
  EXPECT_EQ(significant(NAN), "n/a");
  EXPECT_EQ(significant(INFINITY), "inf");
}

}  // namespace
}  // namespace gaittune::io
