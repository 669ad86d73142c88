// The fair comparison of §5 of the paper: the PID baselines run with "the same saturation levels
// for the torque at the active joint" (§5.1) and "the same level of torque as the one given by
// the VSC" (§5.2). The PID's torque is saturated at the VSC's peak |tau| T (min with the
// scenario's own limit), and its gain scale lambda (PidGains::scaled: every closed-loop pole
// times lambda) is the smallest at which the PID's peak reaches T on the branch where that peak
// grows with lambda (docs/scenario.md, "The PID's gain scale").
//
// The peak is not monotone in lambda. Above some scale it grows (roughly as lambda², the torque
// of the first error loop) and may jump (J1-PID at delta = 1: from 9 to 27 N·m between lambda =
// 5.3 and 5.34, where the driving joint's swing changes); a plain match of the peak would then
// have no solution, the saturated one does. Below some scale the loop is too slow to hold the
// arm against the model error delta, the arm falls and the PID saturates again (J1-PID at delta
// = 0.7: the peak is T for lambda <= 1.5, 1.78 N·m < T = 2.24 N·m at lambda = 2, T again from
// lambda ~ 2.3). "The smallest lambda that reaches T" is then 0, which is no controller at all:
// the match is the lower edge of the growing branch, the crossing just above the highest scale
// (searched downwards from the scenario's gain_scale) whose peak stays below T.
//
// The search:
//  1. peak(lambda0) below T (lambda0: the scenario's gain_scale): double lambda until the peak
//     reaches T; none by lambda0 2^40 is a failure (the PID cannot use the VSC's torque).
//  2. peak(lambda0) at T: step lambda down by 2^(1/4) until the peak is below T. None by
//     lambda0 2^-20 means every PID saturates at T whatever its gain: nothing to match, and the
//     scenario's gain_scale is kept (GainMatch::saturated_everywhere).
//  3. Bisect the bracket in log lambda to a relative width of 1e-4; the match is its upper end.
#pragma once

#include "runtime/sim/scenario.h"

namespace underact::sim {

struct GainMatch {
  double gain_scale = 1.0;   ///< lambda found
  double peak_torque = 0.0;  ///< the PID's peak |tau| with it, N·m
  int runs = 0;              ///< simulations made
  /// The peak is within tolerance of the target (false only when it cannot reach it; then
  /// searched_from/to and their peaks say where it looked).
  bool matched = false;
  /// Every scale searched, lambda0 2^-20 ... lambda0, saturates at the target: lambda0 kept.
  bool saturated_everywhere = false;
  double searched_from = 0.0, searched_to = 0.0;  ///< the scale range searched
  double peak_from = 0.0, peak_to = 0.0;          ///< the peaks at its ends, N·m
};

/// `pid` with its actuators saturated at `target` N·m (or its own limit, if lower).
Scenario saturated_at(const Scenario& pid, double target);

/// The match above for the PID scenario `pid` and the target peak `target` N·m, with "reaches"
/// meaning a peak of at least (1 - rel_tol) target. Call it on saturated_at(pid, target) for the
/// paper's comparison (run_scenario does).
GainMatch match_peak_torque(const Scenario& pid, double target, double rel_tol = 1e-3);

}  // namespace underact::sim
