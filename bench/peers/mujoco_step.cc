// MujocoStep (mujoco_step.h): mj_step of the chain's MJCF with its RK4 integrator.
#include "bench/peers/mujoco_step.h"

#include <stdexcept>

namespace underact::peers {

MujocoStep::MujocoStep(const model::Params& p, double dt)
    : MujocoStep(p, dt, Eigen::VectorXd::Zero(p.dof())) {}

MujocoStep::MujocoStep(const model::Params& p, double dt,
                       const Eigen::Ref<const Eigen::VectorXd>& damping)
    : chain_(p) {
  if (chain_.model()->opt.integrator != mjINT_RK4)
    throw std::logic_error("MujocoStep: the chain's MJCF must select integrator=\"RK4\"");
  if (!(dt > 0.0)) throw std::invalid_argument("MujocoStep: dt must be positive");
  if (damping.size() != dof() || (damping.array() < 0.0).any())
    throw std::invalid_argument("MujocoStep: damping must have one value >= 0 per joint");
  chain_.model()->opt.timestep = dt;
  Eigen::Map<Eigen::VectorXd>(chain_.model()->dof_damping, dof()) = damping;
}

void MujocoStep::set_state(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd) {
  mjData* d = chain_.data();
  Eigen::Map<Eigen::VectorXd>(d->qpos, dof()) = q;
  Eigen::Map<Eigen::VectorXd>(d->qvel, dof()) = qd;
  d->time = 0.0;
}

void MujocoStep::reset(const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& qd) {
  mj_resetData(chain_.model(), chain_.data());
  set_state(q, qd);
}

void MujocoStep::step(const Eigen::Ref<const Eigen::VectorXd>& tau) { hold(tau, 1); }

void MujocoStep::hold(const Eigen::Ref<const Eigen::VectorXd>& tau, int steps) {
  Eigen::Map<Eigen::VectorXd>(chain_.data()->qfrc_applied, dof()) = tau;
  for (int k = 0; k < steps; ++k) mj_step(chain_.model(), chain_.data());
}

int MujocoStep::warnings() const {
  int count = 0;
  for (const mjWarningStat& w : chain_.data()->warning) count += w.number;
  return count;
}

}  // namespace underact::peers
