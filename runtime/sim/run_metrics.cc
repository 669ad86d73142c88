#include "runtime/sim/run_metrics.h"

#include <algorithm>
#include <cmath>

namespace underact::sim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

io::Json to_json(const RunSummary& s) {
  const bool cart = s.final_task_error_m.size() > 0;
  io::Json brakes = io::Json::array();
  for (double b : s.brake_times_s) brakes.push_back(io::number(b));
  io::Json j;
  j["scenario"] = s.scenario;
  j["controller"] = s.controller;
  j["backend"] = s.backend;
  j["delta"] = io::number(s.delta);
  j["converged"] = s.converged;
  j["brake_times_s"] = brakes;
  j["settle_time_s"] = io::number(s.settle_time_s);
  j["final_error_deg"] = cart ? io::Json(nullptr) : io::vector(s.final_error_deg);
  j["final_task_error_m"] = cart ? io::vector(s.final_task_error_m) : io::Json(nullptr);
  j["max_abs_torque"] = io::vector(s.max_abs_torque);
  j["max_task_error_m"] = io::number(s.max_task_error_m);
  j["max_abs_holding_torque"] = io::vector(s.max_abs_holding_torque);
  j["gain_scale"] = io::number(s.gain_scale);
  j["matched_peak_torque"] = io::number(s.matched_peak_torque);
  j["singular_steps"] = s.singular_steps;
  j["duration_s"] = io::number(s.duration_s);
  return j;
}

void RunMetrics::reset(int r, int p) {
  last_unsettled_ = 0.0;
  ever_unsettled_ = false;
  brake_times_.assign(p, kNaN);
  max_tau_ = Eigen::VectorXd::Zero(r);
  max_hold_ = Eigen::VectorXd::Zero(p);
  max_task_error_ = 0.0;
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
