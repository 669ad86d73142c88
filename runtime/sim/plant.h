// The simulated arm: the true dynamics M(q) qddot + b(q, qdot) = tau - f(qdot) + d(t), eq. (1),
// through an ArmModel with the true parameters (generated kernels where the robot is compiled
// in, via make_model), with
//  - joint friction f (friction.h) and disturbances d (disturbance.h) the controllers do not know;
//  - actuator saturation |tau_i| <= limit_i of the actuated joints (tau_p = 0, eq. (2));
//  - brakes on the passive joints: a braked joint is held (qdot_j = 0, qddot_j = 0) and the free
//    joints follow the reduced dynamics M_FF qddot_F = (tau - f + d - b)_F; the brake's holding
//    torque (M qddot + b - tau + f - d)_j is recorded. Engaging a brake on a moving joint stops
//    it as a perfectly inelastic impulse at that joint (the other free joints' velocities change
//    by M_FF^-1 e_j lambda), so the state stays consistent;
//  - a zero-order hold of tau over each control period, integrated by RK4 substeps.
// Model/Data style: everything is sized at construction; step() allocates nothing, no I/O.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "runtime/model/arm_model.h"
#include "runtime/sim/disturbance.h"
#include "runtime/sim/friction.h"
#include "runtime/sim/integrator.h"

namespace underact::sim {

struct PlantConfig {
  FrictionModel friction;        ///< one entry per joint
  Eigen::VectorXd torque_limit;  ///< N·m per actuated joint (dim r); +inf = none
  Disturbance disturbance;
  int substeps = 4;  ///< RK4 steps per control period
};

/// Throws std::invalid_argument naming what is wrong with `c` for an arm of n joints, r of them
/// actuated (sizes, smoothing and Stribeck velocities, substeps).
void check_plant_config(const PlantConfig& c, int n, int r);

class Plant {
 public:
  /// `truth`: the model with the true parameters. Throws std::invalid_argument on bad sizes.
  Plant(std::unique_ptr<model::ArmModel> truth, PlantConfig config);

  int dof() const { return truth_->dof(); }
  const model::ArmModel& model() const { return *truth_; }
  const PlantConfig& config() const { return config_; }

  /// Sets the time and the state and releases every brake.
  void reset(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>& qd);

  /// Engages (true) or releases the brake of each passive joint (dim p, spec order). Engaging a
  /// moving joint stops it impulsively (see above). Allocates nothing.
  void set_brakes(const std::vector<char>& engage) noexcept;

  /// Advances by one control period with the commanded torques tau_a (dim r) held constant:
  /// saturates them, then integrates `substeps` RK4 steps. Allocates nothing.
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau_a, double period) noexcept;

  /// qddot (dim n) at (t, q, qd) with the torques last applied and the current brakes, and the
  /// holding torques of the braked joints. Allocates nothing.
  void acceleration(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& qd,
                    Eigen::Ref<Eigen::VectorXd> qdd) noexcept;

  double time() const { return t_; }
  Eigen::Ref<const Eigen::VectorXd> q() const { return y_.head(dof()); }
  Eigen::Ref<const Eigen::VectorXd> qd() const { return y_.tail(dof()); }
  /// The torques applied over the last period, after saturation (dim r).
  const Eigen::VectorXd& applied_torque() const { return tau_a_; }
  /// Brake states of the passive joints (dim p).
  const std::vector<char>& brakes() const { return braked_; }
  /// Holding torques of the passive joints at the start of the last period (0 where free), N·m.
  const Eigen::VectorXd& holding_torque() const { return holding_; }
  /// The tip (x, y, phi) of the current state.
  void tip(Eigen::Ref<Eigen::VectorXd> x) { truth_->tip(q(), x); }

 private:
  void update_held() noexcept;

  std::unique_ptr<model::ArmModel> truth_;
  PlantConfig config_;
  Rk4 rk4_;
  double t_ = 0.0;
  Eigen::VectorXd y_;                // (q, qd), 2n
  std::vector<char> braked_;         // p
  std::vector<char> held_;           // n: the joint is braked
  Eigen::VectorXd tau_a_, holding_;  // r, p
  bool record_holding_ = false;
  bool has_disturbance_ = false;
  // Workspace.
  Eigen::MatrixXd M_, A_, B_;
  Eigen::VectorXd b_, tau_, dist_;
  Eigen::VectorXd qdd_r_, hold_;  // the braked arm's accelerations (r) and holding torques (p)
  std::vector<int> free_;
  int free_count_ = 0;
};

}  // namespace underact::sim
