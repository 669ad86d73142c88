#include "runtime/sim/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "description/units.h"

namespace underact::sim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

void RunMetrics::reset(const model::Partition& part,
                       std::optional<control::BrakeThresholds> window) {
  const int r = part.r(), p = part.p();
  last_unsettled_ = 0.0;
  ever_unsettled_ = false;
  brake_times_.assign(p, kNaN);
  max_tau_ = Eigen::VectorXd::Zero(r);
  max_hold_ = Eigen::VectorXd::Zero(p);
  max_task_error_ = 0.0;
  driving_ = part.driving;
  passive_ = part.passive;
  window_ = window;
  have_q0_ = false;
  q0_ = Eigen::VectorXd::Zero(part.n);
  max_excursion_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(driving_.size()));
  saturated_ = Eigen::VectorXi::Zero(r);
  window_closest_ = Eigen::VectorXd::Constant(p, std::numeric_limits<double>::infinity());
  window_reached_.assign(window ? p : 0, 0);
}

void RunMetrics::observe_joints(const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  if (!have_q0_) {
    q0_ = q;
    have_q0_ = true;
  }
  for (std::size_t k = 0; k < driving_.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    max_excursion_[i] = std::max(max_excursion_[i], std::abs(q[driving_[k]] - q0_[driving_[k]]));
  }
}

void RunMetrics::observe_brake_window(const Eigen::Ref<const Eigen::VectorXd>& q_err,
                                      const Eigen::Ref<const Eigen::VectorXd>& qd) noexcept {
  if (!window_) return;
  for (std::size_t k = 0; k < passive_.size(); ++k) {
    const int j = passive_[k];
    const auto i = static_cast<Eigen::Index>(k);
    const double pos = std::abs(q_err[j]) / window_->position;
    const double vel = std::abs(qd[j]) / window_->velocity;
    window_closest_[i] = std::min(window_closest_[i], std::max(pos, vel));
    // The braking sequence's own test (braking_sequence.h).
    if (pos < 1.0 && vel < 1.0) window_reached_[k] = 1;
  }
}

void RunMetrics::observe_command(const Eigen::Ref<const Eigen::VectorXd>& tau,
                                 const Eigen::Ref<const Eigen::VectorXd>& limit) noexcept {
  for (Eigen::Index k = 0; k < saturated_.size(); ++k)
    if (std::abs(tau[k]) >= limit[k]) ++saturated_[k];
}

void RunMetrics::fill(RunSummary& s, double period) const {
  s.saturated_time_s = saturated_.cast<double>() * period;
  s.driving_joint_turns = max_excursion_ / (2.0 * kPi);
  s.brake_window_reached = window_reached_;
  if (window_)
    s.brake_window_closest = window_closest_;
  else
    s.brake_window_closest.resize(0);
}

void RunMetrics::observe_error(double t, double err, double tol, bool cartesian) noexcept {
  if (cartesian) max_task_error_ = std::max(max_task_error_, err);
  if (!(err < tol)) {
    last_unsettled_ = t;
    ever_unsettled_ = true;
  }
}

void RunMetrics::observe_brakes(double t, const std::vector<char>& engaged) noexcept {
  const std::size_t p = std::min(engaged.size(), brake_times_.size());
  for (std::size_t k = 0; k < p; ++k)
    if (engaged[k] && std::isnan(brake_times_[k])) brake_times_[k] = t;
}

void RunMetrics::observe_torques(const Eigen::Ref<const Eigen::VectorXd>& tau,
                                 const Eigen::Ref<const Eigen::VectorXd>& hold) noexcept {
  max_tau_ = max_tau_.cwiseMax(tau.cwiseAbs());
  max_hold_ = max_hold_.cwiseMax(hold.cwiseAbs());
}

double RunMetrics::settle_time(double end, double period) const {
  if (!ever_unsettled_) return 0.0;
  return settled(end) ? last_unsettled_ + period : kNaN;
}

bool RunMetrics::all_braked() const {
  return std::none_of(brake_times_.begin(), brake_times_.end(),
                      [](double b) { return std::isnan(b); });
}

}  // namespace underact::sim
