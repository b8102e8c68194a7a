// Unique temporary folders for tests: mkdtemp under the system temp dir ($TMPDIR or /tmp), so two test runs on one
// machine (or two tests of one run) never share a folder. Every folder made here is removed when the test process
// ends; GAITTUNE_KEEP_TEST_DIRS set in the environment keeps them for a look.
#pragma once

#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace gaittune::testing {

namespace temp_detail {
struct Registry {
  std::mutex m;
  std::vector<std::string> dirs;
  ~Registry() {
    if (std::getenv("GAITTUNE_KEEP_TEST_DIRS")) return;
    std::error_code ec;
    for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
  }
};
inline Registry& registry() {
  static Registry r;
  return r;
}
}  // namespace temp_detail

// A new empty folder named gaittune_<name>_XXXXXX (XXXXXX unique); <name> only helps a human find it.
inline std::string uniqueTempDir(const std::string& name) {
  std::string path = (std::filesystem::temp_directory_path() / ("gaittune_" + name + "_XXXXXX")).string();
  if (!::mkdtemp(path.data())) throw std::runtime_error("mkdtemp failed for " + path);
  temp_detail::Registry& r = temp_detail::registry();
  std::lock_guard<std::mutex> lock(r.m);
  r.dirs.push_back(path);
  return path;
}

}  // namespace gaittune::testing
