// The fair comparison of §5: the PID baselines' gains are scaled so that their peak torque
// equals a VSC run's. The PID gain family is PidGains::scaled(lambda) (every closed-loop pole
// times lambda); the peak torque grows with lambda, so lambda is bracketed by doubling or
// halving from the scenario's gain_scale and then bisected (in log lambda) until the peak
// torque is within `rel_tol` of the target.
#pragma once

#include "runtime/sim/scenario.h"

namespace underact::sim {

struct GainMatch {
  double gain_scale = 1.0;   ///< lambda found
  double peak_torque = 0.0;  ///< the PID's peak |tau| with it, N·m
  int runs = 0;              ///< simulations made
  bool matched = false;      ///< within tolerance (false: the bracket could not be found)
};

/// Searches lambda for the PID scenario `pid` so that its peak |tau_a| equals `target` N·m.
GainMatch match_peak_torque(const Scenario& pid, double target, double rel_tol = 1e-3);

}  // namespace underact::sim
