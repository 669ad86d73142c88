#include "runtime/sim/signal_chain.h"

#include <cmath>
#include <stdexcept>

#include "runtime/sim/random.h"

namespace underact::sim {

MeasurementConfig MeasurementConfig::none(int n) {
  MeasurementConfig c;
  c.count_step = c.position_sigma = c.velocity_sigma = Eigen::VectorXd::Zero(n);
  return c;
}

bool MeasurementConfig::active() const {
  return delay_periods != 0 || !count_step.isZero(0.0) || !position_sigma.isZero(0.0) ||
         !velocity_sigma.isZero(0.0);
}

Measurement::Measurement(MeasurementConfig config, int n) : config_(std::move(config)) {
  if (config_.count_step.size() != n || config_.position_sigma.size() != n ||
      config_.velocity_sigma.size() != n)
    throw std::invalid_argument("Measurement: one value per joint is needed");
  if (config_.delay_periods < 0 || (config_.count_step.array() < 0).any() ||
      (config_.position_sigma.array() < 0).any() || (config_.velocity_sigma.array() < 0).any())
    throw std::invalid_argument("Measurement: delays, count steps and sigmas are non-negative");
  line_ = Eigen::MatrixXd::Zero(2 * n, config_.delay_periods + 1);
  reset();
}

void Measurement::reset() {
  rng_.seed(splitmix64(config_.seed));
  taken_ = 0;
}

void Measurement::measure(const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& qd,
                          Eigen::Ref<Eigen::VectorXd> q_read,
                          Eigen::Ref<Eigen::VectorXd> qd_read) noexcept {
  const int n = static_cast<int>(q.size());
  const long slots = line_.cols();
  auto sample = line_.col(taken_ % slots);
  for (int i = 0; i < n; ++i) {
    double p = q[i], v = qd[i];
    const double step = config_.count_step[i];
    if (step > 0.0) p = std::round(p / step) * step;  // the encoder's count
    if (config_.position_sigma[i] > 0.0) p += config_.position_sigma[i] * standard_normal(rng_);
    if (config_.velocity_sigma[i] > 0.0) v += config_.velocity_sigma[i] * standard_normal(rng_);
    sample[i] = p;
    sample[n + i] = v;
  }
  ++taken_;
  // The sample of delay_periods instants ago, or the first while fewer have been taken.
  const long k = taken_ - 1 - config_.delay_periods;
  const auto read = line_.col((k < 0 ? 0 : k) % slots);
  q_read = read.head(n);
  qd_read = read.tail(n);
}

Actuation::Actuation(ActuationConfig config, int r)
    : config_(config), prev_(Eigen::VectorXd::Zero(r)) {
  if (!(config_.response_k > 0.0) || !(config_.torque_noise >= 0.0))
    throw std::invalid_argument("Actuation: k must be positive and the noise non-negative");
  reset();
}

void Actuation::reset() {
  rng_.seed(splitmix64(config_.seed));
  prev_.setZero();
}

void Actuation::apply(const Eigen::Ref<const Eigen::VectorXd>& tau_des,
                      Eigen::Ref<Eigen::VectorXd> tau) noexcept {
  const double k = config_.response_k;
  for (int i = 0; i < tau.size(); ++i) {
    // The first-order torque response: tau_k = tau_(k-1) + k (tau_des - tau_(k-1)).
    // A non-finite command counts as zero (as the plant counts it).
    const double des = std::isfinite(tau_des[i]) ? tau_des[i] : 0.0;
    const double t = k == 1.0 ? tau_des[i] : prev_[i] + k * (des - prev_[i]);
    prev_[i] = t;
    tau[i] = config_.torque_noise > 0.0 ? t + config_.torque_noise * standard_normal(rng_) : t;
  }
}

}  // namespace underact::sim
