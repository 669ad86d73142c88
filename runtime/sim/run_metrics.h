// What a run measured, kept while the run goes, for the simulator (simulation.h) and the
// real-time arm module (rt/arm_module.h) alike: RunMetrics accumulates the metrics (no allocation
// per step) and writes them into a RunSummary (run_summary.h). A run that did not converge says
// why (diagnosis.h).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "runtime/control/braking_sequence.h"
#include "runtime/model/partition.h"
#include "runtime/sim/run_summary.h"

namespace underact::sim {

/// The running metrics of one run: settling, brake instants, peak torques, the largest task
/// error. A run is settled from the control instant after the last one whose largest error was
/// not below the tolerance; it converged when it settled before its end and, in joint space,
/// every passive joint was braked.
class RunMetrics {
 public:
  /// For the partition's r actuators, p passive and p driving joints; `window`: the braking
  /// sequence's thresholds in joint space (none in Cartesian space). Allocates (call before
  /// the run).
  void reset(const model::Partition& part, std::optional<control::BrakeThresholds> window);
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
