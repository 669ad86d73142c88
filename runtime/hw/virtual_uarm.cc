#include "runtime/hw/virtual_uarm.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "description/units.h"

namespace underact::hw {

namespace {
constexpr int kMaxCatchUpSteps = 2000;  // per cycle: 0.2 s of physics at 10 kHz
}

VirtualUarm::VirtualUarm(std::unique_ptr<sim::Plant> plant, const Eigen::VectorXd& q0,
                         VirtualArmConfig config)
    : plant_(std::move(plant)), config_(std::move(config)) {
  const model::Partition& part = plant_->model().partition();
  n_ = part.n;
  r_ = part.r();
  p_ = part.p();
  if (n_ > kMax) throw std::invalid_argument(fmt::format("virtual arm: at most {} joints", kMax));
  if (q0.size() != n_) throw std::invalid_argument("virtual arm: q0 needs n values");
  if (static_cast<int>(config_.counts_per_rev.size()) != n_)
    throw std::invalid_argument("virtual arm: one encoder resolution per joint is needed");
  if (static_cast<int>(config_.full_scale_torque.size()) != r_)
    throw std::invalid_argument("virtual arm: one full-scale torque per actuated joint is needed");
  if (config_.dac_bits < 2 || config_.dac_bits > 24)
    throw std::invalid_argument("virtual arm: dac_bits must be in 2..24");
  if (!(config_.plant_period_s > 0.0) || !(config_.brake_delay_s >= 0.0))
    throw std::invalid_argument("virtual arm: bad plant period or brake delay");
  info_.name = "virtual";
  info_.dof = n_;
  info_.actuated = r_;
  info_.passive = p_;
  for (double c : config_.counts_per_rev) {
    if (!(c >= 4.0)) throw std::invalid_argument("virtual arm: counts_per_rev must be >= 4");
    info_.radians_per_count.push_back(2.0 * kPi / c);
  }
  info_.dac_max = (1 << (config_.dac_bits - 1)) - 1;
  info_.dac_min = -(1 << (config_.dac_bits - 1));
  for (double fs : config_.full_scale_torque) {
    if (!(fs > 0.0)) throw std::invalid_argument("virtual arm: full-scale torque must be positive");
    info_.torque_per_count.push_back(fs / info_.dac_max);
  }
  for (auto& d : dac_) d.store(0);
  for (auto& b : brake_cmd_) b.store(0);
  tau_ = Eigen::VectorXd::Zero(r_);
  brakes_.assign(p_, 0);
  target_.assign(p_, 0);
  change_at_.assign(p_, 0.0);
  engaged_at_.assign(p_, std::numeric_limits<double>::quiet_NaN());
  plant_->reset(0.0, q0, Eigen::VectorXd::Zero(n_));
  publish();
}

bool VirtualUarm::read_encoders(std::span<std::int64_t> counts) noexcept {
  double c[kMax];
  counts_.load(c, n_);
  for (int i = 0; i < n_; ++i) counts[i] = static_cast<std::int64_t>(c[i]);
  return true;
}

void VirtualUarm::write_amplifiers(std::span<const std::int32_t> dac) noexcept {
  for (int k = 0; k < r_; ++k) {
    const std::int32_t v =
        dac[k] > info_.dac_max ? info_.dac_max : (dac[k] < info_.dac_min ? info_.dac_min : dac[k]);
    dac_[k].store(v, std::memory_order_seq_cst);
  }
}

void VirtualUarm::write_brakes(std::span<const std::uint8_t> engage) noexcept {
  for (int k = 0; k < p_; ++k) brake_cmd_[k].store(engage[k] ? 1 : 0, std::memory_order_seq_cst);
}

void VirtualUarm::advance(double t) noexcept {
  const double h = config_.plant_period_s;
  for (int steps = 0; plant_->time() + 0.5 * h <= t && steps < kMaxCatchUpSteps; ++steps) {
    const double now = plant_->time();
    for (int k = 0; k < r_; ++k)
      tau_[k] = dac_[k].load(std::memory_order_seq_cst) * info_.torque_per_count[k];
    bool changed = false;
    for (int k = 0; k < p_; ++k) {
      const char cmd = brake_cmd_[k].load(std::memory_order_seq_cst) ? 1 : 0;
      if (cmd != target_[k]) {
        target_[k] = cmd;
        change_at_[k] = now + config_.brake_delay_s;
      }
      if (brakes_[k] != target_[k] && now >= change_at_[k] - 1e-12) {
        brakes_[k] = target_[k];
        changed = true;
        if (brakes_[k] && std::isnan(engaged_at_[k])) engaged_at_[k] = now;
      }
    }
    if (changed) plant_->set_brakes(brakes_);
    plant_->step(tau_, h);
  }
  publish();
}

void VirtualUarm::publish() noexcept {
  double c[kMax];
  const auto q = plant_->q();
  for (int i = 0; i < n_; ++i) c[i] = std::nearbyint(q[i] / info_.radians_per_count[i]);
  counts_.store(c, n_);
  double* s = pub_;
  *s++ = plant_->time();
  for (int i = 0; i < kMax; ++i) *s++ = i < n_ ? q[i] : 0.0;
  for (int i = 0; i < kMax; ++i) *s++ = i < n_ ? plant_->qd()[i] : 0.0;
  for (int i = 0; i < kMax; ++i) *s++ = i < r_ ? plant_->applied_torque()[i] : 0.0;
  for (int i = 0; i < kMax; ++i) *s++ = i < p_ ? brakes_[i] : 0.0;
  state_.store(pub_, 1 + 4 * kMax);
}

VirtualArmState VirtualUarm::state() const noexcept {
  double s[1 + 4 * kMax];
  state_.load(s, 1 + 4 * kMax);
  VirtualArmState out;
  out.t = s[0];
  for (int i = 0; i < kMax; ++i) {
    out.q[i] = s[1 + i];
    out.qd[i] = s[1 + kMax + i];
    out.tau[i] = s[1 + 2 * kMax + i];
    out.brakes[i] = s[1 + 3 * kMax + i];
  }
  return out;
}

}  // namespace underact::hw
