// A simulation scenario (scenarios/*.yaml): the robot, the true plant (friction, torque limits,
// disturbances), the uncertainty delta, the initial state, the controller and its references and
// gains. Loaded through description::Node, so every mistake is a SpecError naming the file, line,
// column, key and value. The schema is documented in docs/scenario.md.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "description/units.h"
#include "description/yaml_node.h"
#include "runtime/control/controller_factory.h"
#include "runtime/model/arm_model.h"
#include "runtime/model/params.h"
#include "runtime/sim/disturbance.h"
#include "runtime/sim/friction.h"
#include "runtime/sim/signal_chain.h"

namespace underact::sim {

using control::controller_name;
using control::ControllerType;
using control::is_cartesian;
using control::is_pid;

/// Which side of the loop the uncertainty delta scales (`delta_on`, docs/scenario.md).
///  - plant: the true arm has delta x the model's masses and inertias (the controller knows the
///    spec's; delta > 1: the model underestimates);
///  - controller: the controller's model has delta x the true ones (the plant is the spec's).
enum class DeltaSide { controller, plant };
/// "controller" or "plant" (the key's values).
const char* delta_side_name(DeltaSide side);

/// Per-link model errors (`model_errors`, docs/scenario.md): factors on each link's mass,
/// inertia and centre of mass, applied on the side `delta_on` names, on top of delta. All 1 by
/// default. (Its friction offsets are the plant's and already in Scenario::friction.)
struct ModelErrors {
  Eigen::VectorXd mass, inertia, com;  ///< factors per link (dim n)
  /// Whether every factor is 1.
  bool none() const;
};

struct Scenario {
  std::string file;  ///< where it was loaded from
  std::string name;  ///< the `name` key, else the file's stem
  description::RobotSpec robot;
  model::Params params;           ///< the spec's parameters (gravity override applied, no tilt)
  Eigen::Vector2d plant_gravity;  ///< the plant's gravity: params.gravity plus the tilt
  /// The `model` key: the controller's model's parameters (masses, COMs, inertias and the
  /// lengths) from another spec of the same structure, e.g. one `underact identify --out`
  /// wrote; the gravity is the scenario's. Empty: the controller's model is the robot's.
  std::optional<model::Params> model;
  double delta = 1.0;  ///< masses and inertias of one side = delta x the other's (§5)
  DeltaSide delta_on = DeltaSide::plant;  ///< the side delta scales
  double duration = 0.0;                  ///< s
  double period = 0.001;                  ///< control period, s
  int substeps = 4;                       ///< RK4 steps per period
  int log_every = 1;                      ///< one trajectory row every so many periods
  Eigen::VectorXd q0, qd0;                ///< rad, rad/s (dim n)
  FrictionModel friction;
  Eigen::VectorXd torque_limit;   ///< N·m (dim r), +inf = none
  Disturbance disturbance;        ///< pulses: the `perturbation` profile, drawn from its seed
  MeasurementConfig measurement;  ///< what the controller reads (off by default)
  ActuationConfig actuation;      ///< what the actuators apply (off by default)
  ModelErrors model_errors;       ///< per-link factors (all 1 by default)

  /// The controller: its type, references (q^d of the n joints, or x_a^d of the r active task
  /// coordinates) and gains.
  control::ControllerSpec controller;
  /// PID: the VSC scenario whose peak torque the gain scale is searched to match (or null).
  std::shared_ptr<const Scenario> match_peak_torque;

  /// Which dynamics the plant and the controller use (not a scenario key: `simulate --backend`).
  model::Backend backend = model::Backend::best;

  /// `joint_limits: stop` (the default): the run stops at the first control instant a joint is
  /// beyond its spec limits (a hard stop or the arm's safety); `ignore`: limits are not checked.
  bool stop_at_joint_limits = true;

  double angle_tolerance = 0.1 * kRadPerDeg;  ///< rad: joint errors counted as settled
  double task_tolerance = 0.001;              ///< m: task errors counted as settled
};

/// The plant's parameters: `params`, times delta and the model errors on the plant side (the
/// tilt is not applied).
model::Params plant_params(const Scenario& sc);
/// The controller's parameters: `params`, times delta and the model errors on the controller
/// side.
model::Params controller_params(const Scenario& sc);

/// Loads and validates a scenario file; the robot path is relative to the scenario's folder.
Scenario load_scenario(const std::string& path);
/// Validates scenario text; `file` names it in messages and anchors relative paths.
Scenario parse_scenario(const std::string& yaml, const std::string& file);
/// Validates a scenario's parsed YAML document (`root.file()` names it and anchors relative
/// paths): what a sweep (runtime/sweep/) calls on a copy of a scenario with keys changed.
Scenario read_scenario(const description::Node& root);

}  // namespace underact::sim
