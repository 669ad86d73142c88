#include "runtime/rt/arm_module.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "runtime/sim/log_columns.h"

namespace underact::rt {

ArmModule::ArmModule(std::unique_ptr<control::JointController> controller, SafetyGate& gate,
                     StateTable& table, SafetyLimits limits, LogRing& log, double period,
                     double tolerance, double brake_settle)
    : controller_(std::move(controller)),
      gate_(gate),
      limits_(std::move(limits)),
      log_(log),
      period_(period),
      tolerance_(tolerance),
      brake_settle_(brake_settle) {
  const model::Partition& part = controller_->model().partition();
  n_ = part.n;
  r_ = part.r();
  p_ = part.p();
  if (n_ > kMax) throw std::invalid_argument(fmt::format("arm: at most {} joints", kMax));
  if (limits_.lower.size() != n_ || limits_.upper.size() != n_ || limits_.velocity.size() != n_)
    throw std::invalid_argument("arm: the safety limits need n values each");
  if (1 + 2 * n_ + 3 * r_ + p_ + 1 > LogRecord::kMaxValues)
    throw std::invalid_argument("arm: too many joints for a log record");
  q_ = Eigen::VectorXd::Zero(n_);
  qd_ = Eigen::VectorXd::Zero(n_);
  metrics_.run.reset(part, controller_->braking().thresholds());
  metrics_.final_error = Eigen::VectorXd::Zero(n_);
  out_ = table.declare(kArmCommand, 2 * r_ + p_);
}

void ArmModule::connect(const StateTable& table) {
  joint_state_ = table.reader("joint_state");
  actuator_output_ = table.reader("actuator_output");
}

std::vector<std::string> ArmModule::log_columns(const std::vector<std::string>& names) const {
  sim::LogColumns c(names, controller_->model().partition());
  return c.time_and_state()
      .actuated("tau_")
      .actuated("applied_")
      .surfaces()
      .passive("brake_")
      .add("safe")
      .names();
}

void ArmModule::cycle(double t) noexcept {
  // Read at the start of the cycle.
  joint_state_.read(x_.data());
  actuator_output_.read(applied_.data());
  for (int i = 0; i < n_; ++i) {
    q_[i] = x_[i];
    qd_[i] = x_[n_ + i];
  }
  // Guards.
  if (!gate_.tripped()) {
    bool finite = true;
    for (int i = 0; i < n_; ++i) finite = finite && std::isfinite(q_[i]) && std::isfinite(qd_[i]);
    if (!finite) gate_.trip(Fault::non_finite, 0, t);
    for (int i = 0; i < n_ && finite; ++i) {
      if (q_[i] < limits_.lower[i] || q_[i] > limits_.upper[i])
        gate_.trip(Fault::position_limit, i, t);
      if (std::abs(qd_[i]) > limits_.velocity[i]) gate_.trip(Fault::velocity_limit, i, t);
    }
  }
  if (gate_.tripped()) {
    for (int k = 0; k < r_; ++k) cmd_[k] = 0.0;
    for (int k = 0; k < p_; ++k) cmd_[r_ + k] = 1.0;
    for (int k = 0; k < r_; ++k) cmd_[r_ + p_ + k] = std::numeric_limits<double>::quiet_NaN();
  } else {
    controller_->step(t, q_, qd_, period_);
    const auto& tau = controller_->tau();
    const auto& brakes = controller_->brakes();
    const auto& s = controller_->surface();
    if (controller_->in_braked_stage() && all_braked_at_ < 0.0) all_braked_at_ = t;
    const bool settling = all_braked_at_ >= 0.0 && t - all_braked_at_ < brake_settle_;
    for (int k = 0; k < r_; ++k) {
      if (!controller_->in_braked_stage()) held_tau_[k] = tau[k];
      cmd_[k] = settling ? held_tau_[k] : tau[k];
    }
    for (int k = 0; k < p_; ++k) cmd_[r_ + k] = brakes[k] ? 1.0 : 0.0;
    for (int k = 0; k < r_; ++k) cmd_[r_ + p_ + k] = s[k];
    // Metrics.
    metrics_.run.observe_brakes(t, brakes);
    const Eigen::VectorXd& e = controller_->error();
    metrics_.final_error = e;
    metrics_.run.observe_error(t, e.cwiseAbs().maxCoeff(), tolerance_, false);
    metrics_.run.observe_joints(q_);
    metrics_.run.observe_brake_window(e, qd_);
    metrics_.last_t = t;
    ++metrics_.cycles;
  }
  // Write at the end.
  out_.write(t, cmd_.data());
  push_log(t);
}

void ArmModule::push_log(double t) noexcept {
  double* v = record_.value;
  int c = 0;
  v[c++] = t;
  for (int i = 0; i < 2 * n_; ++i) v[c++] = x_[i];
  for (int k = 0; k < r_; ++k) v[c++] = cmd_[k];
  for (int k = 0; k < r_; ++k) v[c++] = applied_[k];
  for (int k = 0; k < r_; ++k) v[c++] = cmd_[r_ + p_ + k];
  for (int k = 0; k < p_; ++k) v[c++] = cmd_[r_ + k];
  v[c++] = gate_.tripped() ? 1.0 : 0.0;
  record_.count = c;
  log_.push(record_);
}

}  // namespace underact::rt
