#pragma once
// SplitMix64 (Steele, Lea, Flood 2014): the small, seedable generator behind
// every random tie-break, so that a seed gives the same plan everywhere.
#include <cstdint>

namespace taut::pibt8 {

inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace taut::pibt8
