// `count` independent arms of one robot stepped together, for studies that integrate many arms
// at once (sweeps of open-loop torques, regions of attraction, Monte Carlo): the true dynamics
// M(q) qddot + b(q, qdot) = tau - f(qdot) + d(t) of eq. (1), with Plant's friction, actuator
// saturation, disturbance and zero-order hold of tau over RK4 substeps, the forward dynamics of
// every arm in one call of the batched kernel NAME_forward_dynamics_batch (docs/abi.md,
// "Batched kernels"). Every brake is released: the arms' passive joints swing free (a study
// that brakes an arm steps it with Plant).
//
// States in structure of arrays, as the batched kernels take them: q_i of arm k at
// q()[i * count + k] (likewise qd and the torques), through ArmModel::evaluate_batch: a model
// without kernels (the numeric backend) steps them arm by arm. Everything is sized at
// construction; step() allocates nothing and does no I/O.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "runtime/model/arm_model.h"
#include "runtime/sim/integrator.h"
#include "runtime/sim/plant.h"

namespace underact::sim {

class PlantBatch {
 public:
  /// `truth`: the model with the true parameters, shared by every arm; `config` as Plant's.
  /// Throws std::invalid_argument on bad sizes or count < 1.
  PlantBatch(std::unique_ptr<model::ArmModel> truth, PlantConfig config, int count);

  int dof() const { return truth_->dof(); }
  int count() const { return count_; }
  const model::ArmModel& model() const { return *truth_; }
  /// Whether step() calls the batched kernel (else the model arm by arm).
  bool batched() const { return truth_->batched(model::KernelId::forward_dynamics); }

  /// Sets the time and every arm's state (n x count each, structure of arrays).
  void reset(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>& qd);

  /// Advances every arm by one control period with its torques tau_a (r x count, structure of
  /// arrays: actuated joint k of arm a at [k * count + a]) held: saturates them, then
  /// integrates `substeps` RK4 steps. Allocates nothing.
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau_a, double period) noexcept;

  double time() const { return t_; }
  Eigen::Ref<const Eigen::VectorXd> q() const { return y_.head(dof() * count_); }
  Eigen::Ref<const Eigen::VectorXd> qd() const { return y_.tail(dof() * count_); }
  /// The torques applied over the last period, after saturation (r x count).
  const Eigen::VectorXd& applied_torque() const { return tau_a_; }

 private:
  // dy = (qd, qdd) at (t, y) for every arm.
  void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) noexcept;

  std::unique_ptr<model::ArmModel> truth_;
  PlantConfig config_;
  int count_;
  bool has_disturbance_ = false;
  Rk4 rk4_;
  double t_ = 0.0;
  Eigen::VectorXd y_;              // (q, qd), 2 n count
  Eigen::VectorXd tau_a_, force_;  // r count, n count
  Eigen::VectorXd dist_;           // n
};

}  // namespace underact::sim
