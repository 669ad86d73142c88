// What a controller is, as a scenario describes it (the `controller:` section of a scenario
// file), and the factory that builds it. The simulator (sim/) and the real-time arm module (rt/)
// both build their controllers here, and get the concrete type they need.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "description/robot_spec.h"
#include "runtime/control/braking_sequence.h"
#include "runtime/control/cartesian_controller.h"
#include "runtime/control/joint_controller.h"
#include "runtime/control/lqr_controller.h"
#include "runtime/control/pid.h"
#include "runtime/control/references.h"
#include "runtime/control/trajectory_controller.h"
#include "runtime/control/vsc.h"
#include "runtime/model/params.h"

namespace underact::control {

enum class ControllerType { joint_vsc, joint_pid, cartesian_vsc, cartesian_pid, lqr, trajectory };
/// "joint_vsc", "joint_pid", "cartesian_vsc", "cartesian_pid", "lqr" or "trajectory" (the
/// scenario key's values).
const char* controller_name(ControllerType t);
inline bool is_cartesian(ControllerType t) {
  return t == ControllerType::cartesian_vsc || t == ControllerType::cartesian_pid;
}
inline bool is_pid(ControllerType t) {
  return t == ControllerType::joint_pid || t == ControllerType::cartesian_pid;
}
/// The joint-space task with the braking sequence (joint_vsc, joint_pid): the paper's.
inline bool uses_brakes(ControllerType t) {
  return t == ControllerType::joint_vsc || t == ControllerType::joint_pid;
}

/// A controller's description: its type, references and gains.
struct ControllerSpec {
  ControllerType type = ControllerType::joint_vsc;
  /// q^d of the n joints (joint space), x_a^d of the r active task coordinates (Cartesian), or
  /// q_a^d of the r actuated joints (trajectory), before anchoring (references.h).
  std::vector<Reference> references;
  VscGains vsc, vsc_braked;  ///< VSC: on q_c / x_a, and on q_a once braked (joint space)
  PidGains pid, pid_braked;  ///< PID: likewise, before the gain scale; trajectory: pid on q_a
  BrakeThresholds brake;     ///< joint space
  ErrorWrap wrap_after_brake = ErrorWrap::none;  ///< joint space: the active errors in (21)
  double gain_scale = 1.0;                       ///< PID: lambda of PidGains::scaled
  LqrWeights lqr;     ///< LQR: the weights (its set-point is references[i]'s value)
  double period = 0;  ///< LQR: the control period its gain is designed for (s)

  bool cartesian() const { return is_cartesian(type); }
  bool pid_law() const { return is_pid(type); }
  bool braking() const { return uses_brakes(type); }
};

/// The joint-space controller of `spec` (a joint_vsc or joint_pid) on `model` (the controller's
/// estimate), its references anchored at the initial angles q0; a PID uses `gain_scale`.
/// Throws std::invalid_argument for a Cartesian spec.
std::unique_ptr<JointController> make_joint_controller(const ControllerSpec& spec,
                                                       std::unique_ptr<model::ArmModel> model,
                                                       const Eigen::VectorXd& q0,
                                                       double gain_scale);
/// The Cartesian controller of `spec` (cartesian_vsc or cartesian_pid), its references anchored
/// at the tip's initial pose x(q0). Throws std::invalid_argument for a joint-space spec.
std::unique_ptr<CartesianController> make_cartesian_controller(
    const ControllerSpec& spec, std::unique_ptr<model::ArmModel> model, const Eigen::VectorXd& q0,
    double gain_scale);
/// The LQR of `spec` (lqr) on `model`, balancing about its constant set-point. Throws
/// std::invalid_argument for another type, and what LqrController throws.
std::unique_ptr<LqrController> make_lqr_controller(const ControllerSpec& spec,
                                                   std::unique_ptr<model::ArmModel> model);
/// The trajectory tracker of `spec` (trajectory) on `model`: its references anchored at the
/// actuated joints' initial angles, the outer law spec.pid. Throws std::invalid_argument for
/// another type.
std::unique_ptr<TrajectoryController> make_trajectory_controller(
    const ControllerSpec& spec, std::unique_ptr<model::ArmModel> model, const Eigen::VectorXd& q0);
/// Any of them, as `spec.type` says.
std::unique_ptr<Controller> make_controller(const ControllerSpec& spec,
                                            std::unique_ptr<model::ArmModel> model,
                                            const Eigen::VectorXd& q0, double gain_scale);

}  // namespace underact::control
