// Balancing about an equilibrium by LQR: the discrete-time regulator (lqr.h) of the arm's
// linearisation there (runtime/model/linearization.h), every passive joint free (no brake),
// with the zero-order hold of the control period. At the set-point q* (the passive joints must
// feel no gravity torque there) the actuated joints get their equilibrium torques
// tau_a* = b_a(q*, 0) of eq. (1), and the law is
//   tau_a = tau_a* - K (x - x*),  x = (q, qd), x* = (q*, 0).
// The gain is designed on the controller's model (its estimate of the parameters), once.
#pragma once

#include <memory>

#include "runtime/control/controller.h"
#include "runtime/control/lqr.h"

namespace underact::control {

/// The LQR's weights: Q = diag(q, qd) on the state's deviations (rad, rad/s; a prismatic
/// joint's in m, m/s), R = diag(tau) on the torques' (N m).
struct LqrWeights {
  Eigen::VectorXd q, qd, tau;  ///< n, n and r entries; empty: every weight 1
};

class LqrController final : public Controller {
 public:
  /// `model`: the controller's estimate; `setpoint`: q* (n); `period`: the control period the
  /// gain is designed for (s). Throws std::invalid_argument for wrong sizes, a negative weight,
  /// a torque weight that is not positive, or a set-point where a passive joint feels a torque
  /// (then no torque of the actuated joints holds the arm still there), and std::runtime_error
  /// when the Riccati equation has no stabilising solution (lqr.h).
  LqrController(std::unique_ptr<model::ArmModel> model, const Eigen::VectorXd& setpoint,
                const LqrWeights& weights, double period);

  void step(double t, const VecRef& q, const VecRef& qd, double dt) noexcept override;
  bool cartesian() const override { return false; }

  const LqrSolution& design() const { return design_; }
  const Eigen::VectorXd& equilibrium_torque() const { return tau_eq_; }

 private:
  LqrSolution design_;
  Eigen::VectorXd q_eq_, tau_eq_, dx_;
};

}  // namespace underact::control
