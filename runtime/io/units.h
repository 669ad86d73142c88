// Unit conversions. Inputs and reports use degrees; everything inside is SI (rad).
#pragma once

#include <cmath>

namespace underact::io {

inline constexpr double kRadPerDeg = M_PI / 180.0;  ///< degrees -> radians
inline constexpr double kDegPerRad = 180.0 / M_PI;  ///< radians -> degrees

}  // namespace underact::io
