#include "runtime/control/cartesian_controller.h"

#include <stdexcept>

namespace underact::control {

CartesianController::CartesianController(std::unique_ptr<ArmModel> model,
                                         std::vector<Reference> references,
                                         std::unique_ptr<AccelerationLaw> law)
    : Controller(std::move(model), static_cast<int>(references.size())),
      references_(std::move(references)),
      law_(std::move(law)),
      x_(3),
      xd_(model_->task_rows()),
      J_(model_->task_rows(), model_->dof()) {
  const Partition& part = model_->partition();
  if (!part.has_cartesian())
    throw std::invalid_argument("CartesianController: this robot has no Cartesian law");
  const int r = part.r();
  if (static_cast<int>(references_.size()) != r || law_->size() != r)
    throw std::invalid_argument("CartesianController: r references and a law of size r needed");
  e_dot_ = xdd_ref_ = xdd_r_ = Eigen::VectorXd::Zero(r);
}

void CartesianController::step(double t, const VecRef& q, const VecRef& qd, double dt) noexcept {
  const Partition& part = model_->partition();
  model_->tip(q, x_);
  model_->jacobian(q, J_);
  xd_.noalias() = J_ * qd;  // eq. (7)
  for (int k = 0; k < part.r(); ++k) {
    const int c = part.cartesian[k];
    const ReferenceSample d = references_[k].evaluate(t);
    reference_[k] = d.value;
    error_[k] = d.value - x_[c];  // x~_a = x_a^d - x_a
    e_dot_[k] = d.rate - xd_[c];
    xdd_ref_[k] = d.acceleration;
  }
  law_->required_acceleration(error_, e_dot_, xdd_ref_, dt, xdd_r_, s_);  // eq. (23), (24)
  record_status(model_->cartesian_torque(q, qd, xdd_r_, tau_));        // eq. (12)
}

}  // namespace underact::control
