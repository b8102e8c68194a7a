// Helpers of the tune tests: temporary folders, problem files written with absolute paths, running the binary.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"

namespace gaittune::tune::testing {

inline const std::string kSrc = GAITTUNE_SOURCE_DIR;
inline const std::string kBin = GAITTUNE_BINARY;

// A new empty folder, unique to this call (support/temp_dir.hpp), removed when the test process ends.
inline std::string freshDir(const std::string& name) { return gaittune::testing::uniqueTempDir("tune_" + name); }

inline std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

// problems/tiny.yaml with its relative paths made absolute and `replace` applied (pairs of old -> new).
inline std::string tinyProblemText(std::initializer_list<std::pair<std::string, std::string>> replace = {}) {
  std::string t = readText(kSrc + "/problems/tiny.yaml");
  auto sub = [&](const std::string& a, const std::string& b) {
    const auto p = t.find(a);
    if (p != std::string::npos) t.replace(p, a.size(), b);
  };
  sub("../models/quadruped.urdf", kSrc + "/models/quadruped.urdf");
  sub("params/hand.yaml", kSrc + "/problems/params/hand.yaml");
  for (const auto& [a, b] : replace) sub(a, b);
  return t;
}

// Runs a shell command; returns its exit code (-1 if it did not exit normally).
inline int run(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

}  // namespace gaittune::tune::testing
