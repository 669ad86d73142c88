#include "runtime/model/coupling.h"

#include <Eigen/LU>
#include <algorithm>

#include "runtime/model/kernel_registry.h"
#include "runtime/model/numeric_model.h"

namespace underact::model {

std::vector<std::array<double, 2>> joint_ranges(const description::RobotSpec& spec) {
  std::vector<std::array<double, 2>> r;
  for (const auto& j : spec.joints) r.push_back(j.range());
  return r;
}

coupling::CouplingStats joint_coupling(const description::RobotSpec& spec, const Params& params,
                                       const std::vector<int>& driving, const CouplingOptions& o) {
  const int n = spec.dof();
  NumericData d(n);
  Eigen::MatrixXd M(n, n);
  const std::vector<int> passive = spec.passive_joints();
  return coupling::sample_coupling(joint_ranges(spec), o.samples, o.seed,
                                   [&](const Eigen::VectorXd& q) {
                                     mass_matrix(params, d, q, M);
                                     return coupling::joint_coupling_index(M, passive, driving);
                                   });
}

Eigen::VectorXd driving_torque_limits(const description::RobotSpec& spec,
                                      const std::vector<int>& driving) {
  Eigen::VectorXd limit(static_cast<Eigen::Index>(driving.size()));
  for (std::size_t k = 0; k < driving.size(); ++k)
    limit[static_cast<Eigen::Index>(k)] =
        spec.joints[driving[k]].torque_limit.value_or(description::kMaxTorque);
  return limit;
}

coupling::AuthorityStats joint_authority(const description::RobotSpec& spec, const Params& params,
                                         const std::vector<int>& driving,
                                         const CouplingOptions& o) {
  const int n = spec.dof();
  NumericData d(n);
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd g(n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n),
                        limit = driving_torque_limits(spec, driving);
  const std::vector<int> passive = spec.passive_joints();
  // The same configurations as joint_coupling: the sampler is seeded alike.
  coupling::ConfigurationSampler sampler(joint_ranges(spec), o.seed);
  Eigen::VectorXd q(n);
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(o.samples));
  for (int k = 0; k < o.samples; ++k) {
    sampler.next(q);
    mass_matrix(params, d, q, M);
    bias(params, d, q, zero, g);  // b at q̇ = 0: gravity alone
    values.push_back(coupling::torque_authority(M, g, passive, driving, limit));
  }
  return coupling::summarize_authority(std::move(values));
}

coupling::CouplingStats cartesian_coupling(const description::RobotSpec& spec, const Params& params,
                                           const std::vector<int>& x_a, const CouplingOptions& o) {
  const int n = spec.dof();
  NumericData d(n);
  Eigen::MatrixXd M(n, n), J(task_rows(spec.spatial), n);
  const std::vector<int> passive = spec.passive_joints();
  std::vector<int> x_p;  // eq. (9): the other task coordinates of the first n
  for (int c = 0; c < n; ++c)
    if (std::find(x_a.begin(), x_a.end(), c) == x_a.end()) x_p.push_back(c);
  Eigen::MatrixXd Kp(n, static_cast<Eigen::Index>(x_p.size()));
  return coupling::sample_coupling(
      joint_ranges(spec), o.samples, o.seed, [&](const Eigen::VectorXd& q) {
        mass_matrix(params, d, q, M);
        jacobian(params, d, q, J);
        const Eigen::FullPivLU<Eigen::MatrixXd> lu(J.topRows(n));  // J_n, eq. (8)
        if (!lu.isInvertible()) return 0.0;
        const Eigen::MatrixXd K = lu.inverse();
        for (std::size_t k = 0; k < x_p.size(); ++k)
          Kp.col(static_cast<Eigen::Index>(k)) = K.col(x_p[k]);
        return coupling::coupling_index(M, passive, Kp);  // M_p K_p of eq. (12)
      });
}

std::vector<std::string> choice_names(const description::RobotSpec& spec,
                                      const std::vector<int>& choice, bool cartesian) {
  std::vector<std::string> v;
  for (int i : choice)
    v.emplace_back(cartesian ? description::task_coordinate_name(i, spec.spatial)
                             : spec.joints[i].name);
  return v;
}

bool same_choice(std::vector<int> a, std::vector<int> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

bool joint_ranks_above(const CouplingReport& rep, int a, int b) {
  const CouplingChoice &x = rep.joint[a], &y = rep.joint[b];
  return coupling::ranks_above(x.stats, x.authority, y.stats, y.authority);
}

CouplingReport check_coupling(const description::RobotSpec& spec, const Params& params,
                              const CouplingOptions& o) {
  CouplingReport rep;
  std::vector<coupling::CouplingStats> stats;
  std::vector<coupling::AuthorityStats> authority;
  for (const coupling::Choice& c :
       coupling::admissible_choices(spec.actuated_joints(), spec.passive_joints())) {
    rep.joint.push_back({c.controlled, c.driving, joint_coupling(spec, params, c.driving, o),
                         joint_authority(spec, params, c.driving, o)});
    stats.push_back(rep.joint.back().stats);
    authority.push_back(rep.joint.back().authority);
  }
  rep.joint_rank = coupling::rank(stats, authority);
  const int n = spec.dof(), r = spec.actuated_count();
  if (n > 3 || r == n) return rep;
  // Every r of the first n task coordinates (eq. 9).
  std::vector<int> coords(n);
  for (int c = 0; c < n; ++c) coords[c] = c;
  stats.clear();
  for (const std::vector<int>& x_a : coupling::subsets(coords, r)) {
    rep.cartesian.push_back({x_a, {}, cartesian_coupling(spec, params, x_a, o), {}});
    stats.push_back(rep.cartesian.back().stats);
  }
  rep.cartesian_rank = coupling::rank(stats);
  return rep;
}

}  // namespace underact::model
