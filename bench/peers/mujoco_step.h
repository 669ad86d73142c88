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
  MujocoStep(const model::Params& p, double dt);
  /// The same with joint damping (dim n, N·m·s/rad: MuJoCo's dof_damping, the passive force
  /// -damping_i qdot_i, evaluated at every RK4 stage as the plant's viscous friction is).
  MujocoStep(const model::Params& p, double dt, const Eigen::Ref<const Eigen::VectorXd>& damping);

  int dof() const { return chain_.model()->nv; }
  double dt() const { return chain_.model()->opt.timestep; }

  /// Sets (q, qd) (dim n each) and the time to zero.
  void set_state(const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& qd);
  /// mj_resetData (applied forces, warnings and the time cleared), then set_state(q, qd).
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>& qd);
  /// Advances by dt with the joint torques tau (dim n) applied: one mj_step.
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau);
  /// Advances by `steps` dt with tau held (dim n): a zero-order hold over `steps` mj_steps.
  void hold(const Eigen::Ref<const Eigen::VectorXd>& tau, int steps);
  /// How many warnings MuJoCo has raised since the last reset (a bad state it reset, say).
  int warnings() const;

  Eigen::Map<const Eigen::VectorXd> q() const { return {chain_.data()->qpos, dof()}; }
  Eigen::Map<const Eigen::VectorXd> qd() const { return {chain_.data()->qvel, dof()}; }

 private:
  MujocoChain chain_;
};

}  // namespace underact::peers
