#include "runtime/control/lqr_controller.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "runtime/model/linearization.h"

namespace underact::control {

namespace {

Eigen::VectorXd weights_or_ones(const Eigen::VectorXd& w, Eigen::Index size, const char* what,
                                bool positive) {
  if (w.size() == 0) return Eigen::VectorXd::Ones(size);
  if (w.size() != size)
    throw std::invalid_argument(fmt::format("LQR: {} weights, {} needed", w.size(), size));
  for (Eigen::Index i = 0; i < size; ++i)
    if (!(positive ? w[i] > 0 : w[i] >= 0) || !std::isfinite(w[i]))
      throw std::invalid_argument(fmt::format("LQR: the {} weight {} must be {}", what, w[i],
                                              positive ? "positive" : "non-negative"));
  return w;
}

}  // namespace

LqrController::LqrController(std::unique_ptr<model::ArmModel> model,
                             const Eigen::VectorXd& setpoint, const LqrWeights& weights,
                             double period)
    : Controller(std::move(model), static_cast<int>(setpoint.size())) {
  const model::Partition& part = model_->partition();
  const int n = part.n, r = part.r();
  if (setpoint.size() != n)
    throw std::invalid_argument(fmt::format("LQR: the set-point needs {} entries", n));
  q_eq_ = setpoint;
  // The equilibrium: eq. (1) at rest, M 0 + b(q*, 0) = tau, with no torque at a passive joint.
  Eigen::VectorXd b(n);
  model_->bias(q_eq_, Eigen::VectorXd::Zero(n), b);
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  for (int j : part.passive)
    if (std::abs(b[j]) > 1e-9 * scale)
      throw std::invalid_argument(fmt::format(
          "LQR: the set-point is no equilibrium with the passive joints free: gravity pulls "
          "passive joint {} with {:.6g} N m there, and no actuated torque holds it",
          j + 1, b[j]));
  tau_eq_.resize(r);
  for (int k = 0; k < r; ++k) tau_eq_[k] = b[part.actuated[k]];

  const model::LinearModel d =
      discretize(linearize(*model_, q_eq_, Eigen::VectorXd::Zero(n), tau_eq_), period);
  Eigen::VectorXd qw(2 * n);
  qw << weights_or_ones(weights.q, n, "position", false),
      weights_or_ones(weights.qd, n, "velocity", false);
  const Eigen::MatrixXd Q = qw.asDiagonal();
  const Eigen::MatrixXd R = weights_or_ones(weights.tau, r, "torque", true).asDiagonal();
  design_ = discrete_lqr(d.A, d.B, Q, R);
  dx_.resize(2 * n);
  reference_ = q_eq_;
  s_.setConstant(std::numeric_limits<double>::quiet_NaN());  // no sliding surface
}

void LqrController::step(double, const VecRef& q, const VecRef& qd, double) noexcept {
  const auto n = q_eq_.size();
  dx_.head(n) = q - q_eq_;
  dx_.tail(n) = qd;
  tau_.noalias() = -design_.K * dx_;
  tau_ += tau_eq_;
  error_ = q_eq_ - q;
  record_status(0);
}

}  // namespace underact::control
