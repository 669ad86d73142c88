// Portable random numbers for seeded, reproducible runs and sweeps: std::mt19937_64 (whose output
// the C++ standard fixes) turned into uniform and Gaussian values by formulas written out here,
// not by std::uniform_real_distribution or std::normal_distribution, whose algorithms each
// standard library chooses for itself. So a seed gives the same numbers with any compiler.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "description/units.h"

namespace underact::sim {

/// SplitMix64's finaliser: a well-mixed 64-bit value from any 64-bit value (for seeds).
inline std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// A double in [0, 1) from the generator's top 53 bits.
inline double unit_uniform(std::mt19937_64& g) noexcept {
  return static_cast<double>(g() >> 11) * 0x1p-53;
}

/// A standard normal value by Box–Muller on two unit_uniform draws (the cosine branch).
inline double standard_normal(std::mt19937_64& g) noexcept {
  const double u1 = 1.0 - unit_uniform(g), u2 = unit_uniform(g);  // u1 in (0, 1]
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

}  // namespace underact::sim
