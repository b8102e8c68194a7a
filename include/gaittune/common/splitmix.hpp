// splitmix64 (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number generators"): a tiny portable
// generator, so a seed means the same draws on every platform and thread count (std:: distributions are
// implementation-defined). Used for the start perturbations, the tuner's restarts and the ES's steps.
#pragma once

#include <cstdint>

namespace gaittune {

struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1), 53 random bits
};

}  // namespace gaittune
