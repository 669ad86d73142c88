// A simulation scenario (scenarios/*.yaml): the robot, the true plant (friction, torque limits,
// disturbances), the uncertainty delta, the initial state, the controller and its references and
// gains. Loaded through spec::Node, so every mistake is a SpecError naming the file, line,
// column, key and value. The schema is documented in the README ("Simulation").
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "runtime/control/braking_sequence.h"
#include "runtime/control/pid.h"
#include "runtime/control/references.h"
#include "runtime/control/vsc.h"
#include "runtime/model/params.h"
#include "runtime/sim/disturbance.h"
#include "runtime/sim/friction.h"
#include "spec/robot_spec.h"

namespace underact::sim {

enum class ControllerType { joint_vsc, joint_pid, cartesian_vsc, cartesian_pid };
const char* controller_name(ControllerType t);
inline bool is_cartesian(ControllerType t) {
  return t == ControllerType::cartesian_vsc || t == ControllerType::cartesian_pid;
}
inline bool is_pid(ControllerType t) {
  return t == ControllerType::joint_pid || t == ControllerType::cartesian_pid;
}

struct Scenario {
  std::string file;  ///< where it was loaded from
  std::string name;  ///< the `name` key, else the file's stem
  spec::RobotSpec robot;
  Params params;          ///< the true parameters (gravity override applied, no tilt)
  Eigen::Vector2d plant_gravity;  ///< the plant's gravity: params.gravity plus the tilt
  double delta = 1.0;     ///< controller parameters = delta x true masses and inertias (§5)
  double duration = 0.0;  ///< s
  double period = 0.001;  ///< control period, s
  int substeps = 4;       ///< RK4 steps per period
  int log_every = 1;      ///< one trajectory row every so many periods
  Eigen::VectorXd q0, qd0;  ///< rad, rad/s (dim n)
  FrictionModel friction;
  Eigen::VectorXd torque_limit;  ///< N·m (dim r), +inf = none
  Disturbance disturbance;

  ControllerType controller = ControllerType::joint_vsc;
  /// q^d of the n joints (joint space), or x_a^d of the r active task coordinates (Cartesian).
  std::vector<control::Reference> references;
  control::VscGains vsc, vsc_braked;  ///< VSC: on q_c / x_a, and on q_a once braked
  control::PidGains pid, pid_braked;  ///< PID: likewise, before the gain scale
  control::BrakeThresholds brake;
  bool wrap_after_brake = false;  ///< joint space: wrap the active errors once (21) takes over
  double gain_scale = 1.0;  ///< PID: lambda of PidGains::scaled
  /// PID: the VSC scenario whose peak torque the gain scale is searched to match (or null).
  std::shared_ptr<const Scenario> match_peak_torque;

  double angle_tolerance = 0.1 * M_PI / 180.0;  ///< rad: joint errors counted as settled
  double task_tolerance = 0.001;                ///< m: task errors counted as settled
};

/// Loads and validates a scenario file; the robot path is relative to the scenario's folder.
Scenario load_scenario(const std::string& path);
/// Validates scenario text; `file` names it in messages and anchors relative paths.
Scenario parse_scenario(const std::string& yaml, const std::string& file);

}  // namespace underact::sim
