#include "runtime/sim/plant_batch.h"

#include <cmath>
#include <stdexcept>

namespace underact::sim {

namespace {

int checked_count(int count) {
  if (count < 1) throw std::invalid_argument("PlantBatch: count must be at least 1");
  return count;
}

}  // namespace

PlantBatch::PlantBatch(std::unique_ptr<model::ArmModel> truth, PlantConfig config, int count)
    : truth_(std::move(truth)),
      config_(std::move(config)),
      count_(checked_count(count)),
      rk4_(2 * truth_->dof() * count_),
      y_(Eigen::VectorXd::Zero(2 * truth_->dof() * count_)),
      tau_a_(Eigen::VectorXd::Zero(truth_->partition().r() * count_)),
      force_(truth_->dof() * count_),
      dist_(truth_->dof()) {
  check_plant_config(config_, dof(), truth_->partition().r());  // as Plant's
  has_disturbance_ = !config_.disturbance.is_zero();
}

void PlantBatch::reset(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& qd) {
  const Eigen::Index m = static_cast<Eigen::Index>(dof()) * count_;
  if (q.size() != m || qd.size() != m)
    throw std::invalid_argument("PlantBatch::reset: q and qd need n x count values");
  t_ = t;
  y_.head(m) = q;
  y_.tail(m) = qd;
  tau_a_.setZero();
}

void PlantBatch::derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) noexcept {
  const model::Partition& part = truth_->partition();
  const int n = dof(), c = count_;
  const Eigen::Index m = static_cast<Eigen::Index>(n) * c;
  const double* q = y.data();
  const double* qd = y.data() + m;
  // Generalised force besides the brakes: tau (tau_p = 0, eq. (2)) - f + d, as Plant's.
  if (has_disturbance_) config_.disturbance.torque(t, dist_);
  for (int i = 0; i < n; ++i) {
    const double d = has_disturbance_ ? dist_[i] : 0.0;
    double* f = force_.data() + static_cast<Eigen::Index>(i) * c;
    for (int a = 0; a < c; ++a) f[a] = d - config_.friction.torque(i, qd[i * c + a]);
  }
  for (int k = 0; k < part.r(); ++k) {
    double* f = force_.data() + static_cast<Eigen::Index>(part.actuated[k]) * c;
    const double* tau = tau_a_.data() + static_cast<Eigen::Index>(k) * c;
    for (int a = 0; a < c; ++a) f[a] += tau[a];
  }
  for (Eigen::Index i = 0; i < m; ++i) dy[i] = qd[i];  // dq/dt
  // eq. (1) solved for every arm: in one call of the batched kernel, or arm by arm.
  const double* in[] = {q, qd, force_.data()};
  double* out[] = {dy.data() + m};
  truth_->evaluate_batch(model::KernelId::forward_dynamics, c, in, out, nullptr);
}

void PlantBatch::step(const Eigen::Ref<const Eigen::VectorXd>& tau_a, double period) noexcept {
  const model::Partition& part = truth_->partition();
  for (int k = 0; k < part.r(); ++k) {
    const double lim = config_.torque_limit[k];
    for (int a = 0; a < count_; ++a) {
      const Eigen::Index j = static_cast<Eigen::Index>(k) * count_ + a;
      const double cmd = std::isfinite(tau_a[j]) ? tau_a[j] : 0.0;
      tau_a_[j] = cmd > lim ? lim : (cmd < -lim ? -lim : cmd);  // actuator saturation
    }
  }
  const double h = period / config_.substeps;
  auto f = [this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    derivative(t, y, dy);
  };
  const double t0 = t_;
  for (int s = 0; s < config_.substeps; ++s) rk4_.step(f, t0 + s * h, y_, h);
  t_ = t0 + period;
}

}  // namespace underact::sim
