// The arm module (§6): reads (q, qdot) from "joint_state", runs the joint-space VSC with its
// braking sequence (control::JointController: eq. (20), then eq. (21) once the passive joint is
// braked), or the trajectory tracker of an exciting run (control::TrajectoryController: every
// brake released throughout), and writes the torques, the brake commands and the sliding
// surface to "arm_command" (tau: r, brakes: p as 0/1, s: r). Before the law it guards the
// measurement: non-finite values or a joint beyond its position or velocity limit trip the safety
// gate; a non-finite torque is caught by the actuator. Once the gate is latched it commands zero
// torque and every brake.
//
// A brake takes time to engage; eq. (21) assumes the passive joints already locked. So (with the
// braking sequence) for `brake_settle` seconds after the last brake is commanded the module holds
// the last torque of eq. (20) (which kept the passive joints still) before it applies eq. (21).
//
// Each cycle it pushes one log record (t, q, qdot, tau, applied tau, s, brakes, safe) into the
// log ring, and keeps the run's metrics (brake times, settling, final error).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "runtime/control/controller.h"
#include "runtime/control/joint_controller.h"
#include "runtime/control/trajectory_controller.h"
#include "runtime/hw/hardware_interface.h"
#include "runtime/rt/log_ring.h"
#include "runtime/rt/module.h"
#include "runtime/rt/safety_gate.h"
#include "runtime/rt/safety_limits.h"
#include "runtime/rt/state_table.h"
#include "runtime/sim/run_metrics.h"

namespace underact::rt {

/// The arm module's metrics (summary.json): read after the run.
struct ArmMetrics {
  sim::RunMetrics
      run;  ///< brake instants, settling, turns, the brake window, as the simulator keeps them
  Eigen::VectorXd final_error;  ///< q^d - q at the last controlled cycle, rad (dim n)
  double last_t = 0.0;          ///< the last controlled cycle
  long cycles = 0;
};

class ArmModule final : public Module {
 public:
  static constexpr const char* kArmCommand = "arm_command";
  static constexpr int kMax = hw::kMaxJoints;

  /// Reads "joint_state" and "actuator_output" (declared by then, or at the first cycle: see
  /// connect()), declares "arm_command". `period`: the arm's period (dt of the law);
  /// `tolerance`: rad, for settling.
  ArmModule(std::unique_ptr<control::JointController> controller, SafetyGate& gate,
            StateTable& table, SafetyLimits limits, LogRing& log, double period, double tolerance,
            double brake_settle = 0.0);
  /// The same with the trajectory tracker of an exciting run: its brakes stay released, its
  /// settling is the actuated joints' tracking error within `tolerance`.
  ArmModule(std::unique_ptr<control::TrajectoryController> controller, SafetyGate& gate,
            StateTable& table, SafetyLimits limits, LogRing& log, double period, double tolerance);
  /// Finds the variables of the other modules; call once all are declared.
  void connect(const StateTable& table);
  const char* name() const noexcept override { return "arm"; }
  void cycle(double t) noexcept override;

  const ArmMetrics& metrics() const { return metrics_; }
  /// The joint-space controller the module runs (either kind).
  const control::Controller& controller() const { return *controller_; }
  /// The braking sequence's controller, or nullptr for the trajectory tracker.
  const control::JointController* joint_controller() const { return joint_; }
  /// False while no brake has been commanded by the braking sequence (always, for the tracker).
  bool in_braked_stage() const { return joint_ && joint_->in_braked_stage(); }
  /// The log columns (sim/log_columns.h): t, q, qdot_*, tau_*, applied_*, s*, brake_*, safe.
  std::vector<std::string> log_columns(const std::vector<std::string>& joint_names) const;

 private:
  struct Owned {  // the controller, and the braking sequence's where it is one
    std::unique_ptr<control::Controller> controller;
    control::JointController* joint = nullptr;
  };
  static Owned own(std::unique_ptr<control::JointController> c);
  ArmModule(Owned controller, SafetyGate& gate, StateTable& table, SafetyLimits limits,
            LogRing& log, double period, double tolerance, double brake_settle);
  void push_log(double t) noexcept;

  std::unique_ptr<control::Controller> controller_;
  control::JointController* joint_ = nullptr;  // the braking sequence's, else null
  SafetyGate& gate_;
  StateTable::Reader joint_state_, actuator_output_;
  StateTable::Writer out_;
  SafetyLimits limits_;
  LogRing& log_;
  double period_, tolerance_, brake_settle_;
  double all_braked_at_ = -1.0;  // when the last brake was commanded (-1: not yet)
  std::array<double, kMax> held_tau_{};
  int n_, r_, p_;
  ArmMetrics metrics_;
  Eigen::VectorXd q_, qd_;
  std::array<double, 2 * kMax> x_{}, applied_{};
  std::array<double, 3 * kMax> cmd_{};
  LogRecord record_;
};

}  // namespace underact::rt
