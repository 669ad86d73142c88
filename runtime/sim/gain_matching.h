// The fair comparison of §5: the PID baselines run with "the same saturation levels for the
// torque at the active joint" (§5.1) and "the same level of torque as the one given by the VSC"
// (§5.2). The PID's torque is saturated at the VSC's peak |tau| (min with the scenario's own
// limit), and its gain scale lambda (PidGains::scaled: every closed-loop pole times lambda) is
// the smallest at which the PID's peak reaches that level. The peak grows with lambda but may
// jump (J1-PID: from 9 to 27 N·m between lambda = 5.3 and 5.34, where the driving joint's swing
// changes); a plain match of the peak would then have no solution, the saturated one does.
// lambda is bracketed by doubling or halving from the scenario's gain_scale, then bisected in
// log lambda to a relative width of 1e-4.
#pragma once

#include "runtime/sim/scenario.h"

namespace underact::sim {

struct GainMatch {
  double gain_scale = 1.0;   ///< lambda found
  double peak_torque = 0.0;  ///< the PID's peak |tau| with it, N·m
  int runs = 0;              ///< simulations made
  bool matched = false;      ///< within tolerance (false: the bracket could not be found)
};

/// `pid` with its actuators saturated at `target` N·m (or its own limit, if lower).
Scenario saturated_at(const Scenario& pid, double target);

/// Searches the smallest lambda for the PID scenario `pid` at which its peak |tau_a| reaches
/// (1 - rel_tol) `target` N·m; matched if that peak is within `rel_tol` of `target`. Call it on
/// saturated_at(pid, target) for the paper's comparison (run_scenario does).
GainMatch match_peak_torque(const Scenario& pid, double target, double rel_tol = 1e-3);

}  // namespace underact::sim
