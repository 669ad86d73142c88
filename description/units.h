// π and the degree <-> radian factors, defined once for the generator, the runtime, the tests and
// the benchmarks (here, in the bottom layer every one of them may include). Inputs and reports
// use degrees; everything inside is SI (rad): a value read in degrees is multiplied by
// kRadPerDeg, a value reported in degrees by kDegPerRad.
#pragma once

#include <numbers>

namespace underact {

inline constexpr double kPi = std::numbers::pi;    ///< π, the double nearest it (M_PI's value)
inline constexpr double kRadPerDeg = kPi / 180.0;  ///< radians in one degree: deg -> rad
inline constexpr double kDegPerRad = 180.0 / kPi;  ///< degrees in one radian: rad -> deg

}  // namespace underact
