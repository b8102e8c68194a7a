// The contract every fuzz target checks: an input file's reader either accepts the bytes or throws
// gaittune::InputError (exit 2 on the command line, with file, field and expectation). Any other exception, a
// crash, a hang or a sanitizer report is a bug. Each target is built twice: with libFuzzer (clang,
// -DGAITTUNE_FUZZ=ON, scripts/fuzz.sh) to search, and with replay_main.cpp into an ordinary program that ctest
// runs over the seed corpus (the project's own files and the bad-input corpus), so the targets and every input
// found by fuzzing (fuzz/regressions/) stay checked in every build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "gaittune/common/error.hpp"

#define GAITTUNE_FUZZ_TARGET(body)                                                \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    const std::string text(reinterpret_cast<const char*>(data), size);            \
    try {                                                                         \
      body(text);                                                                 \
    } catch (const gaittune::InputError&) {                                       \
    }                                                                             \
    return 0;                                                                     \
  }
