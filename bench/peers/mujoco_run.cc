// mujoco_run.h: a scenario's plant as a MujocoStep, and a run's applied torques from its log.
#include "bench/peers/mujoco_run.h"

#include <fmt/format.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/model/partition.h"
#include "runtime/sim/log_columns.h"

namespace underact::peers {

std::unique_ptr<MujocoStep> mujoco_plant(const sim::Scenario& sc) {
  const int n = sc.params.dof();
  Eigen::VectorXd damping(n);
  for (int i = 0; i < n; ++i) {
    const sim::JointFriction& f = sc.friction.joints[static_cast<std::size_t>(i)];
    if (f.coulomb != 0.0 || f.breakaway > 0.0)
      throw std::invalid_argument(fmt::format(
          "{}: joint {} has dry friction, which MuJoCo does not model as the plant does", sc.file,
          i + 1));
    damping[i] = f.viscous;
  }
  if (!sc.disturbance.is_zero())
    throw std::invalid_argument(sc.file + ": MuJoCo's plant has no disturbance");
  model::Params truth = plant_params(sc);
  truth.gravity = sc.plant_gravity;  // as make_plant (a spatial arm's gravity3 is its own)
  return std::make_unique<MujocoStep>(truth, sc.period / sc.substeps, damping);
}

Eigen::MatrixXd applied_joint_torques(const sim::Simulation& run) {
  const sim::Scenario& sc = run.scenario();
  const sim::TrajectoryLog& log = run.trajectory();
  if (sc.log_every != 1 || log.count != run.steps() + 1)
    throw std::invalid_argument(sc.file + ": the run must be finished and log every period");
  const model::Partition part = model::Partition::from_spec(sc.robot);
  const std::vector<std::string> names = sim::LogColumns::joint_names(sc.robot);
  Eigen::MatrixXd tau = Eigen::MatrixXd::Zero(part.n, static_cast<Eigen::Index>(run.steps()));
  for (const int j : part.actuated) {
    const std::string column = "tau_" + names[static_cast<std::size_t>(j)];
    const int c = log.column(column);
    if (c < 0) throw std::logic_error("applied_joint_torques: the log has no " + column);
    tau.row(j) = log.rows.col(c).head(tau.cols()).transpose();
  }
  return tau;
}

}  // namespace underact::peers
