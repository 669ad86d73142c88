#include "bench/peers/mujoco_step.h"

#include <stdexcept>

namespace underact::peers {

MujocoStep::MujocoStep(const Params& p, double dt) : chain_(p) {
  if (chain_.model()->opt.integrator != mjINT_RK4)
    throw std::logic_error("MujocoStep: the chain's MJCF must select integrator=\"RK4\"");
  if (!(dt > 0.0)) throw std::invalid_argument("MujocoStep: dt must be positive");
  chain_.model()->opt.timestep = dt;
}

void MujocoStep::set_state(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd) {
  mjData* d = chain_.data();
  Eigen::Map<Eigen::VectorXd>(d->qpos, dof()) = q;
  Eigen::Map<Eigen::VectorXd>(d->qvel, dof()) = qd;
  d->time = 0.0;
}

void MujocoStep::step(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  Eigen::Map<Eigen::VectorXd>(chain_.data()->qfrc_applied, dof()) = tau;
  mj_step(chain_.model(), chain_.data());
}

}  // namespace underact::peers
