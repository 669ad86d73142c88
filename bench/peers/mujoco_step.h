// One simulation step of the planar chain in MuJoCo, the reference peer of the plant's step:
// mj_step with MuJoCo's classical RK4 integrator, joint torques held over the step.
#pragma once

#include <Eigen/Core>

#include "bench/peers/mujoco_chain.h"
#include "runtime/model/params.h"

namespace underact::peers {

class MujocoStep {
 public:
  /// The chain of mjcf_chain (integrator="RK4"), stepped with time step dt (s).
  MujocoStep(const Params& p, double dt);

  int dof() const { return chain_.model()->nv; }
  double dt() const { return chain_.model()->opt.timestep; }

  /// Sets (q, qd) (dim n each) and the time to zero.
  void set_state(const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& qd);
  /// Advances by dt with the joint torques tau (dim n) applied: one mj_step.
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau);

  Eigen::Map<const Eigen::VectorXd> q() const { return {chain_.data()->qpos, dof()}; }
  Eigen::Map<const Eigen::VectorXd> qd() const { return {chain_.data()->qvel, dof()}; }

 private:
  MujocoChain chain_;
};

}  // namespace underact::peers
