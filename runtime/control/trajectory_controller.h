// Tracking a trajectory of the actuated joints with every passive joint free: the exciting runs
// of identification (`underact excite`, docs/identification.md). The actuated joints q_a follow
// their references through the PID outer law (pid.h) and the collocated partial feedback
// linearisation (Spong 1994, "Partial feedback linearization of underactuated mechanical
// systems"): with tau_p = 0 the passive rows of eq. (2) give
//   qp_dd = -M_pp^-1 (M_pa qa_dd + b_p),
// and the actuated rows the torque
//   tau_a = M_aa qa_dd + M_ap qp_dd + b_a,
// so the model's arm moves its actuated joints with the required accelerations qa_dd while the
// passive joints move by coupling alone. The brakes stay released. The passive joints have no
// reference: their entries of error() are zero and of reference() the measured angle.
#pragma once

#include <memory>
#include <vector>

#include "runtime/control/controller.h"
#include "runtime/control/pid.h"
#include "runtime/control/references.h"

namespace underact::control {

class TrajectoryController final : public Controller {
 public:
  /// `model`: the controller's estimate; `references`: q_a^d of the r actuated joints (spec
  /// order); `law`: the outer law on q_a (size r). Throws std::invalid_argument on a size
  /// mismatch.
  TrajectoryController(std::unique_ptr<model::ArmModel> model, std::vector<Reference> references,
                       PidGains gains);

  void step(double t, const VecRef& q, const VecRef& qd, double dt) noexcept override;
  bool cartesian() const override { return false; }

 private:
  std::vector<Reference> references_;
  PidLaw law_;
  Eigen::MatrixXd M_, Mpp_;                                  // n x n, p x p
  Eigen::VectorXd b_, e_, e_dot_, xdd_ref_, qa_dd_, qp_dd_;  // n; r, r, r, r; p
};

/// The collocated law above on M and b (n x n, n): tau_a (dim r) for the actuated
/// accelerations qa_dd (dim r), with qp_dd (dim p) and Mpp (p x p) as scratch. Returns 0, or 1
/// where M_pp is not positive definite (tau_a is then zero). Allocation-free.
int collocated_torque(const model::Partition& part, const Eigen::MatrixXd& M,
                      const Eigen::VectorXd& b, const VecRef& qa_dd, Eigen::MatrixXd& Mpp,
                      Eigen::VectorXd& qp_dd, Eigen::Ref<Eigen::VectorXd> tau_a) noexcept;

}  // namespace underact::control
