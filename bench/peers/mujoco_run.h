// A scenario's plant in MuJoCo and the torques one of its runs applied, so that MuJoCo steps the
// same model through the same torques for the same simulated time: step_bench's
// BM_Run/F1/mujoco_rk4, checked against the numeric plant in tests/bench/mujoco_run_test.cc.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "bench/peers/mujoco_step.h"
#include "runtime/sim/scenario.h"
#include "runtime/sim/simulation.h"

namespace underact::peers {

/// MuJoCo's model of the true arm of `sc` (sim::make_plant): plant_params(sc) (delta on the
/// masses and inertias), the plant's gravity, each joint's viscous friction as its damping, a
/// time step of period / substeps (one mj_step per RK4 substep). No joint limits, no contacts:
/// mjcf_chain's model. Throws std::invalid_argument where MuJoCo would not step the plant's
/// dynamics: a dry (Coulomb or breakaway) friction part (the plant's is a smooth tanh, MuJoCo's
/// frictionloss a constraint) or a disturbance. Brakes are the plant's alone (MuJoCo has none).
std::unique_ptr<MujocoStep> mujoco_plant(const sim::Scenario& sc);

/// The joint torques a finished run applied (after saturation), one column per control period
/// (the log's rows but the final one), one row per joint: the log's tau_ columns on the actuated
/// joints, 0 on the passive ones. Throws std::invalid_argument unless the run logged every
/// period (log_every = 1) to its end.
Eigen::MatrixXd applied_joint_torques(const sim::Simulation& run);

}  // namespace underact::peers
