// The paper's claims about its simulations (§5), checked on a Reproduction: each with the
// measured numbers it was judged on. The report lists them; the tests assert them.
#pragma once

#include <string>
#include <vector>

#include "runtime/report/reproduction.h"

namespace underact::report {

struct Claim {
  std::string key;       ///< short name: "vsc_joint_converges", ...
  std::string text;      ///< the claim, as the paper makes it
  bool holds = false;    ///< in our reproduction
  std::string measured;  ///< the numbers it was judged on
};

/// Steady-state errors below this count as the paper's "negligible" (Table 3: up to 0.086°).
inline constexpr double kNegligibleErrorDeg = 0.1;
/// The Cartesian VSC tracks "with good precision" (Table 4: 0.005 m): within 0.01 m.
inline constexpr double kTrackingBoundM = 0.01;
/// "about 5 times smaller": at least 3 times.
inline constexpr double kPidErrorRatioBound = 3.0;

/// max |x~_a| of the PID over that of the VSC, at the same peak torque (C1 or C2).
double pid_error_ratio(const Reproduction& rep, const std::string& vsc);

std::vector<Claim> check_claims(const Reproduction& rep);

}  // namespace underact::report
