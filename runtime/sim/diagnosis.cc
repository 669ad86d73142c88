#include "runtime/sim/diagnosis.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "runtime/model/coupling.h"

namespace underact::sim {

namespace {

/// Everything check_coupling reads, as bytes: the partition, the ranges, the torque limits and
/// the parameters.
std::string coupling_key(const description::RobotSpec& spec, const model::Params& p) {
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
    const double limit = j.torque_limit.value_or(-1.0);
    add(&limit, sizeof limit);
  }
  for (const Eigen::VectorXd* v : {&p.mass, &p.inertia, &p.length, &p.com, &p.axis, &p.zero_offset,
                                   &p.length_across, &p.com_across}) {
    const Eigen::Index n = v->size();
    add(&n, sizeof n);
    add(v->data(), static_cast<std::size_t>(n) * sizeof(double));
  }
  add(p.gravity.data(), 2 * sizeof(double));
  // A spatial arm's inertial parameters and geometry (the joints' frames, axes, kinds, the tip).
  add(p.com3.data(), static_cast<std::size_t>(p.com3.size()) * sizeof(double));
  add(p.inertia3.data(), static_cast<std::size_t>(p.inertia3.size()) * sizeof(double));
  add(p.gravity3.data(), 3 * sizeof(double));
  for (const description::JointSpec& j : spec.joints) {
    const description::SpatialJointSpec& s = j.spatial;
    add(&s.type, sizeof s.type);
    add(s.origin.xyz.data(), sizeof s.origin.xyz);
    add(s.origin.rotation.data(), sizeof s.origin.rotation);
    add(s.axis.data(), sizeof s.axis);
  }
  add(spec.tip.xyz.data(), sizeof spec.tip.xyz);
  add(spec.tip.rotation.data(), sizeof spec.tip.rotation);
  return key;
}

/// check_coupling of one arm, once per process: a sweep's cases of one arm that do not converge
/// (and a PID gain matching's trial runs) share it. The check is deterministic (seeded), so a
/// cached report is the one a fresh check would give. Bounded: cleared beyond 64 arms; a copy
/// is returned, so a clear by another thread never pulls it away.
model::CouplingReport cached_coupling(const description::RobotSpec& spec,
                                      const model::Params& params) {
  static std::mutex mutex;
  static std::map<std::string, model::CouplingReport, std::less<>> cache;
  std::string key = coupling_key(spec, params);
  {
    std::lock_guard lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  model::CouplingReport report =
      model::check_coupling(spec, params);  // outside the lock: milliseconds
  std::lock_guard lock(mutex);
  if (cache.size() >= 64) cache.clear();
  return cache.try_emplace(std::move(key), std::move(report)).first->second;
}
}  // namespace

DiagnosisContext balancing_context(const description::RobotSpec& spec) {
  DiagnosisContext c;
  const auto names = [&](const std::vector<int>& idx) { return model::choice_names(spec, idx); };
  c.actuated = names(spec.actuated_joints());
  c.passive = names(spec.passive_joints());
  c.driving = names(spec.driving_joints());
  for (const auto& j : spec.joints) c.names.push_back(j.name);
  c.balancing = true;
  return c;
}

DiagnosisContext diagnosis_context(const description::RobotSpec& spec, const model::Params& params,
                                   bool joint_space) {
  DiagnosisContext c = balancing_context(spec);
  c.balancing = false;
  c.joint_space = joint_space;
  if (spec.passive_count() == 0) return c;
  const model::CouplingReport rep = cached_coupling(spec, params);
  const std::vector<model::CouplingChoice>& all = joint_space ? rep.joint : rep.cartesian;
  const std::vector<int>& order = joint_space ? rep.joint_rank : rep.cartesian_rank;
  const std::vector<int>& own = joint_space ? spec.controlled : spec.cartesian;
  if (all.empty()) return c;
  c.choice_name = joint_space ? "q_c" : "x_a";
  c.choice = model::choice_names(spec, own, !joint_space);
  int own_k = -1;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (model::same_choice(all[k].controlled, own)) own_k = static_cast<int>(k);
  if (own_k >= 0) {
    c.choice_stats = all[own_k].stats;
    c.choice_authority = all[own_k].authority;
  }
  const model::CouplingChoice& best = all[order.front()];
  c.recommended = model::choice_names(spec, best.controlled, !joint_space);
  // Only a strictly better rank counts: a tie is no evidence against the run's choice. In joint
  // space the rank is the torque authority's, then the index's (coupling::rank); x_a's is the
  // index's.
  const bool above = joint_space && own_k >= 0 ? model::joint_ranks_above(rep, order.front(), own_k)
                                               : best.stats.p5 > c.choice_stats.p5;
  c.recommended_differs = !model::same_choice(best.controlled, own) && above;
  return c;
}

std::string diagnose(const RunSummary& s, const DiagnosisContext& c) {
  if (s.converged) return "";
  std::vector<std::string> why;
  if (const JointLimitHit& h = s.joint_limit; h.reached())
    why.push_back(
        fmt::format("joint {} passed its limit {:.4g} {} at t = {:.4g} s ({:.4g} {}): the "
                    "run stopped there",
                    h.joint, h.limit, h.prismatic ? "m" : "deg", h.time_s, h.position,
                    h.prismatic ? "m" : "deg"));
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
  // driving_joint_turns is of q_d; a balancing controller has none, but the same joints spin.
  for (Eigen::Index k = 0; k < s.driving_joint_turns.size(); ++k)
    if (s.driving_joint_turns[k] >= kSpinningTurns)
      why.push_back(fmt::format("{} joint {} turned {:.3g} times",
                                c.balancing ? "actuated" : "driving",
                                c.driving[static_cast<std::size_t>(k)], s.driving_joint_turns[k]));
  if (c.balancing)
    for (std::size_t k = 0; k < c.passive.size(); ++k) {
      const auto it = std::find(c.names.begin(), c.names.end(), c.passive[k]);
      const Eigen::Index i = it - c.names.begin();
      if (it != c.names.end() && i < s.final_error_deg.size() &&
          std::abs(s.final_error_deg[i]) >= kFallenDeg)
        why.push_back(
            fmt::format("passive joint {} fell: it ended {:.3g} deg from its "
                        "set-point (the arm left the region the controller holds)",
                        c.passive[k], s.final_error_deg[i]));
    }
  if (s.singular_steps > 0)
    why.push_back(fmt::format("the torque law was singular at {} steps", s.singular_steps));
  if (!c.choice.empty()) {
    const std::string own = fmt::format("{} = ({})", c.choice_name, fmt::join(c.choice, ", "));
    const std::string best =
        fmt::format("{} = ({})", c.choice_name, fmt::join(c.recommended, ", "));
    if (c.joint_space && !c.choice_authority.enough())
      why.push_back(fmt::format(
          "{}: the torque limits of q_d fall short of gravity (authority 5th percentile {:.3g} "
          "< 1)",
          own, c.choice_authority.p5));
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

}  // namespace underact::sim
