#include "runtime/control/pid.h"

#include <limits>
#include <stdexcept>

namespace underact::control {

PidGains PidGains::scaled(double lambda) const {
  return {lambda * lambda * kp, lambda * kd, lambda * lambda * lambda * ki};
}

PidLaw::PidLaw(PidGains gains) : gains_(std::move(gains)), integral_(gains_.size()) {
  const int r = gains_.size();
  for (const Eigen::MatrixXd* m : {&gains_.kp, &gains_.kd, &gains_.ki})
    if (m->rows() != r || m->cols() != r)
      throw std::invalid_argument("PID: K_p, K_d and K_i must all be r x r");
  integral_.setZero();
}

void PidLaw::required_acceleration(const VecRef& e, const VecRef& e_dot, const VecRef& xdd_ref,
                                   double dt, Eigen::Ref<Eigen::VectorXd> xdd_r,
                                   Eigen::Ref<Eigen::VectorXd> s) noexcept {
  integral_ += dt * e;
  xdd_r = xdd_ref;
  xdd_r.noalias() += gains_.kd * e_dot;
  xdd_r.noalias() += gains_.kp * e;
  xdd_r.noalias() += gains_.ki * integral_;
  s.setConstant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace underact::control
