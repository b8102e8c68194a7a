// Warnings about a robot's files (missing meshes, placeholder inertias) are news once per run: a tune loads its
// robot once per evaluator, and one run printed the same mesh warnings a hundred times.
#pragma once

#include <mutex>
#include <set>
#include <string>

namespace gaittune {

// True the first time this process asks about this text (thread-safe).
inline bool firstTimeInProcess(const std::string& message) {
  static std::mutex mutex;
  static std::set<std::string> seen;
  const std::lock_guard<std::mutex> lock(mutex);
  return seen.insert(message).second;
}

}  // namespace gaittune
