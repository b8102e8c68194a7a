// Running the gaittune binary from tests: exit code and combined output, and fresh temporary folders.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"

namespace gaittune::testing {

struct CliResult {
  int code;
  std::string out;
};

inline CliResult runCli(const std::string& args, bool mergeStderr = true) {
  const std::string cmd = std::string(GAITTUNE_BINARY) + " " + args + (mergeStderr ? " 2>&1" : " 2>/dev/null");
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

// A new empty folder, unique to this call (support/temp_dir.hpp), removed when the test process ends.
inline std::string freshTempDir(const std::string& name) { return uniqueTempDir("cli_" + name); }

// Every entry under dir: files with their bytes, folders as "<dir>" (a new empty folder counts as a change), to
// check that a refused command left a folder as it was.
inline std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.is_directory()) {
      m[e.path().string()] = "<dir>";
      continue;
    }
    std::ifstream f(e.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << f.rdbuf();
    m[e.path().string()] = bytes.str();
  }
  return m;
}

}  // namespace gaittune::testing
