#include "runtime/control/cartesian_controller.h"

#include <stdexcept>

#include "runtime/control/orientation.h"

namespace underact::control {

CartesianController::CartesianController(std::unique_ptr<model::ArmModel> model,
                                         std::vector<Reference> references,
                                         std::unique_ptr<AccelerationLaw> law)
    : Controller(std::move(model), static_cast<int>(references.size())),
      references_(std::move(references)),
      law_(std::move(law)),
      x_(3),
      xd_(model_->task_rows()),
      J_(model_->task_rows(), model_->dof()) {
  const model::Partition& part = model_->partition();
  if (!part.has_cartesian())
    throw std::invalid_argument("CartesianController: this robot has no Cartesian law");
  const int r = part.r();
  if (static_cast<int>(references_.size()) != r || law_->size() != r)
    throw std::invalid_argument("CartesianController: r references and a law of size r needed");
  e_dot_ = xdd_ref_ = xdd_r_ = Eigen::VectorXd::Zero(r);
  R_ = Eigen::Matrix3d::Identity();
  int orientation = 0;
  for (int k = 0; k < r; ++k)
    if (part.cartesian[k] >= 3) orientation_[part.cartesian[k] - 3] = k, ++orientation;
  if (orientation != 0 && orientation != 3)
    throw std::invalid_argument("CartesianController: roll, pitch and yaw come all three or none");
}

void CartesianController::step(double t, const VecRef& q, const VecRef& qd, double dt) noexcept {
  const model::Partition& part = model_->partition();
  model_->tip(q, x_);
  model_->jacobian(q, J_);
  xd_.noalias() = J_ * qd;  // eq. (7)
  Eigen::Vector3d e_o = Eigen::Vector3d::Zero(), w_d = e_o, wdot_d = e_o, rpy_d = e_o;
  if (orientation_[0] >= 0) {  // R_d of the rpy references, its angular velocity, the error
    Eigen::Vector3d rate, acceleration;
    for (int i = 0; i < 3; ++i) {
      const ReferenceSample d = references_[orientation_[i]].evaluate(t);
      rpy_d[i] = d.value, rate[i] = d.rate, acceleration[i] = d.acceleration;
    }
    model_->tip_rotation(q, R_);
    e_o = orientation_error(rpy_matrix(rpy_d), R_);
    rpy_angular_motion(rpy_d, rate, acceleration, w_d, wdot_d);
  }
  for (int k = 0; k < part.r(); ++k) {
    const int c = part.cartesian[k];
    if (c >= 3) {  // orientation: e_o, omega_d - omega, omega_dot_d
      const int i = c - 3;
      reference_[k] = rpy_d[i];
      error_[k] = e_o[i];
      e_dot_[k] = w_d[i] - xd_[c];
      xdd_ref_[k] = wdot_d[i];
      continue;
    }
    const ReferenceSample d = references_[k].evaluate(t);
    reference_[k] = d.value;
    error_[k] = d.value - x_[c];  // x~_a = x_a^d - x_a
    e_dot_[k] = d.rate - xd_[c];
    xdd_ref_[k] = d.acceleration;
  }
  law_->required_acceleration(error_, e_dot_, xdd_ref_, dt, xdd_r_, s_);  // eq. (23), (24)
  record_status(model_->cartesian_torque(q, qd, xdd_r_, tau_));           // eq. (12)
}

}  // namespace underact::control
