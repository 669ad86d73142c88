// Why a run did not converge (docs/scenario.md, "Diagnosis"): the findings of a RunSummary
// (run_summary.h) and the coupling check of the run's partition, as one line. The coupling check
// of one arm is computed once per process and shared (diagnosis_context).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "runtime/coupling/coupling_stats.h"
#include "runtime/model/params.h"
#include "runtime/sim/run_summary.h"

namespace underact::sim {

/// The evidence of a diagnosis beyond the summary: the names, and the coupling check of the
/// run's partition (q_c in joint space, x_a in Cartesian space).
struct DiagnosisContext {
  static constexpr double kUnbounded = std::numeric_limits<double>::infinity();
  std::vector<std::string> actuated, passive, driving;  ///< joint names, the summary's order
  std::vector<std::string> names;  ///< every joint's name, spec order (final_error_deg's)
  bool joint_space = true;
  std::string choice_name;               ///< "q_c" or "x_a"
  std::vector<std::string> choice;       ///< the run's q_c (or x_a)
  coupling::CouplingStats choice_stats;  ///< its coupling index (model/coupling.h)
  /// Its torque authority (joint space; coupling/torque_authority.h); unbounded by default.
  coupling::AuthorityStats choice_authority = {0, kUnbounded, kUnbounded, kUnbounded, 0.0};
  std::vector<std::string> recommended;  ///< `underact check`'s first choice
  bool recommended_differs = false;      ///< not the run's choice (as a set)
  /// A controller that balances the passive joints instead of braking them (the LQR): no q_c,
  /// no driving joints; a passive joint far from its set-point has fallen.
  bool balancing = false;
};

/// Runs the coupling check of the spec's partition (the index does not depend on delta, which
/// scales M) for the diagnosis of a run in joint or Cartesian space.
DiagnosisContext diagnosis_context(const description::RobotSpec& spec, const model::Params& params,
                                   bool joint_space);

/// The context of a balancing controller's run (the LQR, docs/linearization.md): the names
/// only; no coupling check, since it controls no q_c.
DiagnosisContext balancing_context(const description::RobotSpec& spec);

/// Thresholds of the diagnosis (docs/scenario.md, "Diagnosis").
inline constexpr double kSaturatedShare = 0.10;  ///< an actuator at its limit 10 % of the run
inline constexpr double kSpinningTurns = 1.0;    ///< a driving joint more than a turn from q0
inline constexpr double kFallenDeg = 90.0;       ///< a balanced passive joint this far off: fallen

/// One line, the findings separated by "; ", for a run that did not converge (empty if it
/// did): every actuator at its limit for at least kSaturatedShare of the run; every passive
/// joint never inside the brake window (with brake_window_closest); every driving joint that
/// turned kSpinningTurns or more (of a balancing controller: every actuated joint, and every
/// passive joint kFallenDeg or more from its set-point at the end); singular steps; in joint space
/// a q_c short of torque authority (AuthorityStats::enough()); a weakly coupled choice
/// (CouplingStats::weak()) and the choice `underact check` ranks first where that is another,
/// or a choice that is not weak but ranked below another (by the ranking of `underact check`:
/// the torque authority, then the index); and, when
/// none of these holds, the final error against the tolerance.
std::string diagnose(const RunSummary& s, const DiagnosisContext& context);

}  // namespace underact::sim
