// The local linear model of an arm about a state, for controller design (LQR, MPC) and a local
// controllability check: x = (q, qd), xdot = f(x, tau_a) = (qd, qdd(q, qd, tau)) with eq. (1)
// solved for qdd, linearised as xdot ~ A dx + B dtau_a. Only the actuated joints are inputs (B
// has their columns): the passive ones get no torque. With joints braked, those joints are
// locked (q fixed, qd = qdd = 0) and the state holds the free joints only. The derivatives come
// from the model's kernels (the generated ones, or the numeric model's), so this layer only
// assembles them; docs/linearization.md says what each number is.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "runtime/model/arm_model.h"

namespace underact::model {

/// A continuous- or discrete-time linear model x' = A x + B u (continuous: x' = dx/dt).
struct LinearModel {
  std::vector<int> joints;  ///< the state's joints, spec order: x = (q_joints, qd_joints)
  std::vector<int> inputs;  ///< the input's joints (actuated, spec order): u = tau_inputs
  Eigen::MatrixXd A;        ///< 2m x 2m, m = joints.size()
  Eigen::MatrixXd B;        ///< 2m x inputs.size()
  Eigen::VectorXd qdd;  ///< the free joints' accelerations at the point (m): 0 at an equilibrium
  double dt = 0;        ///< 0: continuous time; else the zero-order-hold period (s)
  /// How the inverse dynamics' derivatives were had: "kernels" (the model's derivative
  /// kernels), or "central differences" of the model's own M q̈ + b (kernels generated without
  /// them: numeric_model.h's five-point differences).
  std::string derivatives;
};

/// The continuous-time linearisation of eq. (1) at (q, qd) with the actuated joints' torques
/// tau_a (r, spec order of the actuated joints; the passive joints get none), every joint in
/// `braked` (passive joints, spec indices) locked: its velocity taken as zero and its
/// acceleration held at zero by the brake. Throws std::invalid_argument for a braked joint that
/// is not passive or a size that does not match. Allocates (it is for design, not the control
/// cycle).
LinearModel linearize(ArmModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& tau_a, const std::vector<int>& braked = {});

/// The zero-order-hold discretisation over dt: [Ad Bd; 0 I] = exp([A B; 0 0] dt). Throws
/// std::invalid_argument for dt <= 0 or a model that is already discrete.
LinearModel discretize(const LinearModel& continuous, double dt);

/// The controllability matrix [B, AB, ..., A^(N-1) B] (N = A's size), continuous or discrete
/// alike, and what its singular values say.
struct Controllability {
  int rank = 0;          ///< singular values above the threshold
  int size = 0;          ///< N: full rank is N
  double smallest = 0;   ///< the N-th singular value (0 when there are fewer columns)
  double largest = 0;    ///< the first
  double threshold = 0;  ///< largest * N * machine epsilon (Eigen's default rank threshold)
};
Controllability controllability(const LinearModel& m);

}  // namespace underact::model
