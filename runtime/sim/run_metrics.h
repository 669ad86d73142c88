// What a run measured, for the simulator (simulation.h) and the real-time arm module
// (rt/arm_module.h) alike: the metrics are kept while the run goes (RunMetrics, no allocation
// per step) and reported as a RunSummary, written as summary.json (to_json: the keys of
// docs/scenario.md's "summary.json" table). A run that did not converge says why (diagnose()).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "runtime/control/braking_sequence.h"
#include "runtime/coupling/coupling_stats.h"
#include "runtime/io/json.h"
#include "runtime/model/params.h"
#include "runtime/model/partition.h"

namespace underact::sim {

/// The numbers of summary.json. NaN stands for null.
struct RunSummary {
  std::string scenario, controller, backend;
  double delta = 1.0;
  bool converged = false;
  std::vector<double> brake_times_s;  ///< one per passive joint, NaN if never braked
  double settle_time_s = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd final_error_deg;    ///< q^d - q at the end (dim n); joint space only
  Eigen::VectorXd final_task_error_m; ///< x_a^d - x_a at the end (dim r); Cartesian only
  Eigen::VectorXd max_abs_torque;     ///< N·m per actuated joint (dim r), as applied
  double max_task_error_m = std::numeric_limits<double>::quiet_NaN();  ///< Cartesian only
  double duration_s = 0.0;
  double gain_scale = std::numeric_limits<double>::quiet_NaN();  ///< PID only
  double matched_peak_torque = std::numeric_limits<double>::quiet_NaN();  ///< PID matched only
  long singular_steps = 0;
  Eigen::VectorXd max_abs_holding_torque;  ///< N·m per passive joint (dim p)
  Eigen::VectorXd saturated_time_s;        ///< s per actuator (dim r): the command at its limit
  Eigen::VectorXd driving_joint_turns;     ///< per driving joint (dim p): max |q - q0| / 2 pi
  /// Joint space, per passive joint (dim p): ever inside the braking sequence's window; empty
  /// (null) in Cartesian space.
  std::vector<char> brake_window_reached;
  /// Joint space (dim p): how close each passive joint came to the window, the smallest
  /// max(|q~_j| / position, |qd_j| / velocity) of the run (below 1: inside).
  Eigen::VectorXd brake_window_closest;
  std::string diagnosis;  ///< why the run did not converge (one line); empty when it did

  double peak_torque() const { return max_abs_torque.size() ? max_abs_torque.maxCoeff() : 0.0; }
};

/// summary.json of a simulation (one object, keys in the documented order).
io::Json to_json(const RunSummary& s);

/// The evidence of a diagnosis beyond the summary: the names, and the coupling check of the
/// run's partition (q_c in joint space, x_a in Cartesian space).
struct DiagnosisContext {
  std::vector<std::string> actuated, passive, driving;  ///< joint names, the summary's order
  bool joint_space = true;
  std::string choice_name;               ///< "q_c" or "x_a"
  std::vector<std::string> choice;       ///< the run's q_c (or x_a)
  coupling::CouplingStats choice_stats;  ///< its coupling index (model/coupling.h)
  std::vector<std::string> recommended;  ///< `underact check`'s first choice
  bool recommended_differs = false;      ///< not the run's choice (as a set)
};

/// Runs the coupling check of the spec's partition (the index does not depend on delta, which
/// scales M) for the diagnosis of a run in joint or Cartesian space.
DiagnosisContext diagnosis_context(const description::RobotSpec& spec, const Params& params,
                                   bool joint_space);

/// Thresholds of the diagnosis (docs/scenario.md, "Diagnosis").
inline constexpr double kSaturatedShare = 0.10;  ///< an actuator at its limit 10 % of the run
inline constexpr double kSpinningTurns = 1.0;    ///< a driving joint more than a turn from q0

/// One line, the findings separated by "; ", for a run that did not converge (empty if it
/// did): every actuator at its limit for at least kSaturatedShare of the run; every passive
/// joint never inside the brake window (with brake_window_closest); every driving joint that
/// turned kSpinningTurns or more; singular steps; a weakly coupled choice
/// (CouplingStats::weak()) and the choice `underact check` ranks first where that is another,
/// or a choice that is not weak but ranked below another; and, when
/// none of these holds, the final error against the tolerance.
std::string diagnose(const RunSummary& s, const DiagnosisContext& context);

/// The running metrics of one run: settling, brake instants, peak torques, the largest task
/// error. A run is settled from the control instant after the last one whose largest error was
/// not below the tolerance; it converged when it settled before its end and, in joint space,
/// every passive joint was braked.
class RunMetrics {
 public:
  /// For the partition's r actuators, p passive and p driving joints; `window`: the braking
  /// sequence's thresholds in joint space (none in Cartesian space). Allocates (call before
  /// the run).
  void reset(const Partition& part, std::optional<control::BrakeThresholds> window);
  /// A control instant t with the largest |error| of the task; `cartesian`: a task error in
  /// metres (kept as the run's largest), else joint angles.
  void observe_error(double t, double max_abs_error, double tolerance, bool cartesian) noexcept;
  /// The brake commands at t (dim p): the first instant each is on is its brake time.
  void observe_brakes(double t, const std::vector<char>& engaged) noexcept;
  /// The torques applied (dim r) and the brakes' holding torques (dim p) over a period.
  void observe_torques(const Eigen::Ref<const Eigen::VectorXd>& tau,
                       const Eigen::Ref<const Eigen::VectorXd>& hold) noexcept;

  /// The measured joint angles (dim n): the driving joints' largest excursion from the first
  /// angles observed.
  void observe_joints(const Eigen::Ref<const Eigen::VectorXd>& q) noexcept;
  /// Joint space: q~ = q^d - q and qd (dim n); a passive joint inside the brake window
  /// (|q~_j| < position, |qd_j| < velocity) has reached it.
  void observe_brake_window(const Eigen::Ref<const Eigen::VectorXd>& q_err,
                            const Eigen::Ref<const Eigen::VectorXd>& qd) noexcept;
  /// The commanded torques of one control period (dim r, before saturation): an actuator whose
  /// |command| is at or beyond its limit (dim r) counts the period as saturated.
  void observe_command(const Eigen::Ref<const Eigen::VectorXd>& tau,
                       const Eigen::Ref<const Eigen::VectorXd>& limit) noexcept;
  /// Writes the metrics above into the summary's saturated_time_s (the saturated periods times
  /// `period`), driving_joint_turns, brake_window_reached and brake_window_closest.
  void fill(RunSummary& s, double period) const;

  /// The settling time of a run that ended at `end` with control period `period`: 0 if it was
  /// never unsettled, NaN if it was still unsettled at the end.
  double settle_time(double end, double period) const;
  bool settled(double end) const { return !ever_unsettled_ || last_unsettled_ < end; }
  bool all_braked() const;
  const std::vector<double>& brake_times() const { return brake_times_; }
  const Eigen::VectorXd& max_abs_torque() const { return max_tau_; }
  const Eigen::VectorXd& max_abs_holding_torque() const { return max_hold_; }
  double max_task_error() const { return max_task_error_; }

 private:
  double last_unsettled_ = 0.0;
  bool ever_unsettled_ = false;
  std::vector<double> brake_times_;
  Eigen::VectorXd max_tau_, max_hold_;
  double max_task_error_ = 0.0;
  std::vector<int> driving_, passive_;
  std::optional<control::BrakeThresholds> window_;
  bool have_q0_ = false;
  Eigen::VectorXd q0_, max_excursion_, window_closest_;
  Eigen::VectorXi saturated_;  // periods, per actuator
  std::vector<char> window_reached_;
};

}  // namespace underact::sim
