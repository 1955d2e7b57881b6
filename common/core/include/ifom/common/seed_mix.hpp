// splitmix64 (Steele, Lea, Flood 2014), the one mixer of the project's seeds: the
// finaliser and the golden gamma increment. Every deterministic stream that derives a
// seed or a draw from (seed, index) uses these, so the same inputs give the same bits on
// every platform (the standard fixes neither std::hash nor the distributions).
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

namespace ifom {

inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;

// The splitmix64 finaliser of z (a bijection of the 64-bit words).
constexpr std::uint64_t splitmix64_finalise(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// FNV-1a, 64 bit, of a text: a platform-independent hash of a name.
constexpr std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const char c : text) {
    h = (h ^ static_cast<std::uint8_t>(c)) * 0x100000001B3ULL;
  }
  return h;
}

// A 64-bit word to a uniform double in [0, 1): its top 53 bits x 2^-53.
inline double unit_interval_of(std::uint64_t word) {
  constexpr int kMantissaBits = 53;
  return static_cast<double>(word >> (64 - kMantissaBits)) * std::ldexp(1.0, -kMantissaBits);
}

} // namespace ifom
