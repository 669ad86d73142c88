#include "runtime/sim/run_metrics.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <string_view>

#include "description/units.h"
#include "runtime/model/coupling.h"

namespace underact::sim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Everything check_coupling reads, as bytes: the partition, the ranges and the parameters.
std::string coupling_key(const description::RobotSpec& spec, const Params& p) {
  std::string key;
  const auto add = [&key](const void* data, std::size_t size) {
    key.append(static_cast<const char*>(data), size);
  };
  const auto add_ints = [&](const std::vector<int>& v) {
    const std::size_t n = v.size();
    add(&n, sizeof n);
    add(v.data(), n * sizeof(int));
  };
  add_ints(spec.actuated_joints());
  add_ints(spec.controlled);
  add_ints(spec.cartesian);
  for (const description::JointSpec& j : spec.joints) {
    const std::array<double, 2> r = j.range();
    add(r.data(), sizeof r);
  }
  for (const Eigen::VectorXd* v : {&p.mass, &p.inertia, &p.length, &p.com, &p.axis,
                                   &p.zero_offset, &p.length_across, &p.com_across}) {
    const Eigen::Index n = v->size();
    add(&n, sizeof n);
    add(v->data(), static_cast<std::size_t>(n) * sizeof(double));
  }
  add(p.gravity.data(), 2 * sizeof(double));
  return key;
}

/// check_coupling of one arm, once per process: a sweep's cases of one arm that do not converge
/// (and a PID gain matching's trial runs) share it. The check is deterministic (seeded), so a
/// cached report is the one a fresh check would give. Bounded: cleared beyond 64 arms; a copy
/// is returned, so a clear by another thread never pulls it away.
CouplingReport cached_coupling(const description::RobotSpec& spec, const Params& params) {
  static std::mutex mutex;
  static std::map<std::string, CouplingReport, std::less<>> cache;
  std::string key = coupling_key(spec, params);
  {
    std::lock_guard lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  CouplingReport report = check_coupling(spec, params);  // outside the lock: milliseconds
  std::lock_guard lock(mutex);
  if (cache.size() >= 64) cache.clear();
  return cache.try_emplace(std::move(key), std::move(report)).first->second;
}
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
  j["saturated_time_s"] = io::vector(s.saturated_time_s);
  j["driving_joint_turns"] = io::vector(s.driving_joint_turns);
  if (s.brake_window_reached.empty() && !s.brake_window_closest.size()) {
    j["brake_window_reached"] = nullptr;
    j["brake_window_closest"] = nullptr;
  } else {
    io::Json w = io::Json::array();
    for (char b : s.brake_window_reached) w.push_back(b != 0);
    j["brake_window_reached"] = w;
    j["brake_window_closest"] = io::vector(s.brake_window_closest);
  }
  j["diagnosis"] = s.diagnosis.empty() ? io::Json(nullptr) : io::Json(s.diagnosis);
  return j;
}

DiagnosisContext diagnosis_context(const description::RobotSpec& spec, const Params& params,
                                   bool joint_space) {
  DiagnosisContext c;
  const auto names = [&](const std::vector<int>& idx) { return choice_names(spec, idx); };
  c.actuated = names(spec.actuated_joints());
  c.passive = names(spec.passive_joints());
  c.driving = names(spec.driving_joints());
  c.joint_space = joint_space;
  if (spec.passive_count() == 0) return c;
  const CouplingReport rep = cached_coupling(spec, params);
  const std::vector<CouplingChoice>& all = joint_space ? rep.joint : rep.cartesian;
  const std::vector<int>& order = joint_space ? rep.joint_rank : rep.cartesian_rank;
  const std::vector<int>& own = joint_space ? spec.controlled : spec.cartesian;
  if (all.empty()) return c;
  c.choice_name = joint_space ? "q_c" : "x_a";
  c.choice = choice_names(spec, own, !joint_space);
  for (const CouplingChoice& x : all)
    if (same_choice(x.controlled, own)) c.choice_stats = x.stats;
  const CouplingChoice& best = all[order.front()];
  c.recommended = choice_names(spec, best.controlled, !joint_space);
  // Only a strictly better 5th percentile counts: a tie is no evidence against the run's choice.
  c.recommended_differs = !same_choice(best.controlled, own) && best.stats.p5 > c.choice_stats.p5;
  return c;
}

std::string diagnose(const RunSummary& s, const DiagnosisContext& c) {
  if (s.converged) return "";
  std::vector<std::string> why;
  for (Eigen::Index k = 0; k < s.saturated_time_s.size(); ++k) {
    const double share = s.duration_s > 0.0 ? s.saturated_time_s[k] / s.duration_s : 0.0;
    if (share >= kSaturatedShare)
      why.push_back(fmt::format("torque of {} saturated {:.0f} % of the run",
                                c.actuated[static_cast<std::size_t>(k)], 100.0 * share));
  }
  for (std::size_t k = 0; k < s.brake_window_reached.size(); ++k)
    if (!s.brake_window_reached[k])
      why.push_back(
          fmt::format("passive joint {} never inside the brake window (at best {:.3g} "
                      "times its size)",
                      c.passive[k], s.brake_window_closest[static_cast<Eigen::Index>(k)]));
  for (Eigen::Index k = 0; k < s.driving_joint_turns.size(); ++k)
    if (s.driving_joint_turns[k] >= kSpinningTurns)
      why.push_back(fmt::format("driving joint {} turned {:.3g} times",
                                c.driving[static_cast<std::size_t>(k)], s.driving_joint_turns[k]));
  if (s.singular_steps > 0)
    why.push_back(fmt::format("the torque law was singular at {} steps", s.singular_steps));
  if (!c.choice.empty()) {
    const std::string own = fmt::format("{} = ({})", c.choice_name, fmt::join(c.choice, ", "));
    const std::string best =
        fmt::format("{} = ({})", c.choice_name, fmt::join(c.recommended, ", "));
    if (c.choice_stats.weak())
      why.push_back(
          fmt::format("{} weakly coupled (5th percentile {:.3g}); {}", own, c.choice_stats.p5,
                      c.recommended_differs ? fmt::format("`underact check` ranks {} first", best)
                                            : std::string("see `underact check`")));
    else if (c.recommended_differs)
      why.push_back(fmt::format("`underact check` ranks {} above {}", best, own));
  }
  if (why.empty()) {
    double final_error = 0.0;
    const Eigen::VectorXd& e = c.joint_space ? s.final_error_deg : s.final_task_error_m;
    for (Eigen::Index i = 0; i < e.size(); ++i)
      if (std::isfinite(e[i])) final_error = std::max(final_error, std::abs(e[i]));
    why.push_back(c.joint_space ? fmt::format("not settled: final |q~| {:.3g} deg", final_error)
                                : fmt::format("not settled: final |x~_a| {:.3g}", final_error));
  }
  return fmt::format("{}", fmt::join(why, "; "));
}

void RunMetrics::reset(const Partition& part, std::optional<control::BrakeThresholds> window) {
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
