// What a run measured, for the simulator (simulation.h) and the real-time arm module
// (rt/arm_module.h) alike: the metrics are kept while the run goes (RunMetrics, no allocation
// per step) and reported as a RunSummary, written as summary.json (to_json: the keys of the
// README's "summary.json" table).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "runtime/io/json.h"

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

  double peak_torque() const { return max_abs_torque.size() ? max_abs_torque.maxCoeff() : 0.0; }
};

/// summary.json of a simulation (one object, keys in the documented order).
io::Json to_json(const RunSummary& s);

/// The running metrics of one run: settling, brake instants, peak torques, the largest task
/// error. A run is settled from the control instant after the last one whose largest error was
/// not below the tolerance; it converged when it settled before its end and, in joint space,
/// every passive joint was braked.
class RunMetrics {
 public:
  /// For r actuators and p passive joints; allocates (call before the run).
  void reset(int r, int p);
  /// A control instant t with the largest |error| of the task; `cartesian`: a task error in
  /// metres (kept as the run's largest), else joint angles.
  void observe_error(double t, double max_abs_error, double tolerance, bool cartesian) noexcept;
  /// The brake commands at t (dim p): the first instant each is on is its brake time.
  void observe_brakes(double t, const std::vector<char>& engaged) noexcept;
  /// The torques applied (dim r) and the brakes' holding torques (dim p) over a period.
  void observe_torques(const Eigen::Ref<const Eigen::VectorXd>& tau,
                       const Eigen::Ref<const Eigen::VectorXd>& hold) noexcept;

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
};

}  // namespace underact::sim
