// One simulation run of a scenario: the plant (plant.h) under a controller (control/), stepped
// once per control period, with a preallocated trajectory log and running metrics (brake times,
// settle time, peak torques, task errors). A step allocates nothing and does no I/O, so a whole
// run can be timed from a benchmark:
//
//   const auto sc = underact::sim::load_scenario("scenarios/J1.yaml");
//   underact::sim::Simulation sim(sc);
//   sim.run();                       // or: sim.reset(); while (!sim.done()) sim.step();
//   sim.finish(); const underact::sim::RunSummary s = sim.summary();   // run_summary.h
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "runtime/control/controller.h"
#include "runtime/sim/plant.h"
#include "runtime/sim/run_metrics.h"
#include "runtime/sim/scenario.h"
#include "runtime/sim/signal_chain.h"

namespace underact::sim {

/// How a PID run's gain scale was chosen (gain_matching.h): NaN where the scenario's applies.
struct PidTuning {
  double gain_scale = std::numeric_limits<double>::quiet_NaN();  ///< lambda (NaN: the scenario's)
  double matched_peak_torque = std::numeric_limits<double>::quiet_NaN();  ///< N·m it was matched to
};

/// The trajectory: preallocated rows (t, q, qdot, tau, s, brakes, holding torques, tip,
/// references), filled one row per logged step.
struct TrajectoryLog {
  std::vector<std::string> columns;
  Eigen::MatrixXd rows;  ///< capacity x columns (row-wise fill; only the first `count` are used)
  int count = 0;
  Eigen::Ref<const Eigen::MatrixXd> used() const { return rows.topRows(count); }
  int column(const std::string& name) const;  ///< -1 if there is none
};

class Simulation {
 public:
  /// Builds the plant (plant_params, tilt, friction, limits), the controller (on
  /// controller_params: delta scales one of the two, `delta_on`) and the signal chain between
  /// them (measurement, actuation: signal_chain.h) of `scenario`; a PID uses the tuning's gain
  /// scale if given, else the scenario's.
  explicit Simulation(const Scenario& scenario, PidTuning tuning = {});

  /// Back to t = 0 at the scenario's initial state; clears the log and the metrics.
  void reset();
  /// True once all control periods are done.
  bool done() const { return step_ >= steps_ || limit_.reached(); }
  /// One control period: control at t_k (on the measured state), brakes, the actuators, the plant
  /// over [t_k, t_k + T], the log row and the metrics, then the joint limits (a joint beyond its
  /// own ends the run, `joint_limits: stop`). Allocates nothing.
  void step() noexcept;
  /// Evaluates the controller at the final time on the true state (so the final errors are the
  /// arm's, not a noisy or delayed reading's), logs the last row and closes the metrics.
  void finish() noexcept;
  /// reset(), every step(), finish().
  void run();

  RunSummary summary() const;
  const TrajectoryLog& trajectory() const { return log_; }
  Plant& plant() { return *plant_; }
  control::Controller& controller() { return *controller_; }
  const Scenario& scenario() const { return scenario_; }
  long steps() const { return steps_; }
  double gain_scale() const { return gain_scale_; }

 private:
  /// The controller at t on the measured state (`measured`, where the scenario measures) or the
  /// true one, and the brakes it commands.
  void control_at(double t, bool measured = true) noexcept;
  void log_row(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) noexcept;
  void update_metrics(double t) noexcept;
  void check_joint_limits(double t) noexcept;

  Scenario scenario_;
  double gain_scale_, matched_peak_torque_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<control::Controller> controller_;
  Measurement measurement_;  // what the controller reads (scenario `measurement`)
  Actuation actuation_;      // what the actuators apply (scenario `actuation`)
  bool measuring_ = false, actuating_ = false;  // off: the exact state and torques pass
  long steps_ = 0, step_ = 0;
  TrajectoryLog log_;
  RunMetrics metrics_;
  bool finished_ = false;
  Eigen::VectorXd lower_, upper_;  // the spec's joint limits (rad or m; -inf, +inf: none)
  JointLimitHit limit_;            // set once a joint passes its limit
  // Workspace.
  Eigen::VectorXd q_, qd_, x_;
  Eigen::VectorXd q_read_, qd_read_, tau_out_;  // measured state, torques to the plant
};

/// The true arm of a scenario: plant_params(scenario), the plant's gravity (tilt included),
/// friction, limits, disturbances; `substeps` > 0 overrides the scenario's RK4 substeps.
std::unique_ptr<Plant> make_plant(const Scenario& scenario, int substeps = 0);
/// The controller's model: the scenario's robot with controller_params(scenario) (§5).
std::unique_ptr<model::ArmModel> make_controller_model(const Scenario& scenario);

/// Runs a scenario; a PID scenario with match_peak_torque first runs the named VSC scenario and
/// runs the PID saturated at its peak torque, at the smallest gain scale that reaches it
/// (gain_matching.h).
std::unique_ptr<Simulation> run_scenario(const Scenario& scenario);

/// The CSV text of a trajectory: a header, then one row per logged step (round-trip exact).
void write_trajectory_csv(std::ostream& out, const TrajectoryLog& log);

}  // namespace underact::sim
