#include "runtime/model/linearization.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "runtime/model/numeric_model.h"

namespace underact::model {

LinearModel linearize(ArmModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& tau_a, const std::vector<int>& braked) {
  const Partition& part = model.partition();
  const int n = part.n;
  if (q.size() != n || qd.size() != n)
    throw std::invalid_argument("linearize: q and qd need " + std::to_string(n) + " entries");
  if (tau_a.size() != part.r())
    throw std::invalid_argument("linearize: tau_a needs " + std::to_string(part.r()) +
                                " entries (the actuated joints)");
  std::vector<char> locked(static_cast<std::size_t>(n), 0);
  for (int j : braked) {
    if (std::find(part.passive.begin(), part.passive.end(), j) == part.passive.end())
      throw std::invalid_argument("linearize: joint " + std::to_string(j + 1) +
                                  " is not passive: only a passive joint has a brake");
    locked[static_cast<std::size_t>(j)] = 1;
  }
  LinearModel lin;
  for (int j = 0; j < n; ++j)
    if (!locked[static_cast<std::size_t>(j)]) lin.joints.push_back(j);
  lin.inputs = part.actuated;
  const int m = static_cast<int>(lin.joints.size());

  // A braked joint is at rest: q_b fixed, qd_b = qdd_b = 0; its brake takes its row of eq. (1).
  Eigen::VectorXd qd_eff = qd, tau = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j)
    if (locked[static_cast<std::size_t>(j)]) qd_eff(j) = 0;
  for (int i = 0; i < part.r(); ++i) tau(part.actuated[static_cast<std::size_t>(i)]) = tau_a(i);
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd b(n);
  model.mass_matrix(q, M);
  model.bias(q, qd_eff, b);
  // eq. (1) for the free joints: M_FF qdd_F = tau_F - b_F.
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(M(lin.joints, lin.joints));
  lin.qdd = ldlt.solve(tau(lin.joints) - b(lin.joints));
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < m; ++i) qdd(lin.joints[i]) = lin.qdd(i);

  // The inverse dynamics' derivatives at that qdd (entry (i, j) = d tau_i / d x_j), then
  // d qdd_F / d x_F = -M_FF^-1 d tau_F / d x_F: eq. (1) differentiated at fixed tau.
  Eigen::MatrixXd dq(n, n), dqd(n, n);
  if (model.has_derivatives()) {
    model.inverse_dynamics_derivatives(q, qd_eff, qdd, dq, dqd);
    lin.derivatives = "kernels";
  } else {  // kernels generated without them: differences of the model's own M qdd + b
    Eigen::MatrixXd Mx(n, n);
    Eigen::VectorXd bx(n), up(n), down(n), qx = q, vx = qd_eff;
    auto tau_at = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv, Eigen::VectorXd& t) {
      model.mass_matrix(qq, Mx);
      model.bias(qq, vv, bx);
      t.noalias() = Mx * qdd;
      t += bx;
    };
    central_differences(
        qx, [&](const Eigen::VectorXd& x, Eigen::VectorXd& t) { tau_at(x, vx, t); }, dq, up, down);
    central_differences(
        vx, [&](const Eigen::VectorXd& x, Eigen::VectorXd& t) { tau_at(qx, x, t); }, dqd, up, down);
    lin.derivatives = "central differences";
  }

  lin.A = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  lin.A.topRightCorner(m, m).setIdentity();
  lin.A.bottomLeftCorner(m, m) = -ldlt.solve(dq(lin.joints, lin.joints));
  lin.A.bottomRightCorner(m, m) = -ldlt.solve(dqd(lin.joints, lin.joints));
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(m, part.r());  // tau_F = E tau_a
  for (int k = 0; k < part.r(); ++k) {
    const auto at = std::find(lin.joints.begin(), lin.joints.end(), part.actuated[k]);
    E(static_cast<int>(at - lin.joints.begin()), k) = 1;
  }
  lin.B = Eigen::MatrixXd::Zero(2 * m, part.r());
  lin.B.bottomRows(m) = ldlt.solve(E);
  return lin;
}

LinearModel discretize(const LinearModel& c, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("discretize: the period must be positive");
  if (c.dt != 0) throw std::invalid_argument("discretize: the model is already discrete");
  const auto N = c.A.rows(), r = c.B.cols();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(N + r, N + r);
  aug.topLeftCorner(N, N) = c.A * dt;
  aug.topRightCorner(N, r) = c.B * dt;
  const Eigen::MatrixXd e = aug.exp();  // scaling and squaring with a Pade approximant
  LinearModel d = c;
  d.A = e.topLeftCorner(N, N);
  d.B = e.topRightCorner(N, r);
  d.dt = dt;
  return d;
}

Controllability controllability(const LinearModel& lin) {
  const auto N = lin.A.rows(), r = lin.B.cols();
  Controllability c;
  c.size = static_cast<int>(N);
  if (N == 0 || r == 0) return c;
  Eigen::MatrixXd C(N, N * r);
  Eigen::MatrixXd block = lin.B;
  for (Eigen::Index k = 0; k < N; ++k) {
    C.middleCols(k * r, r) = block;
    block = lin.A * block;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(C);
  const Eigen::VectorXd& s = svd.singularValues();
  c.largest = s(0);
  c.smallest = s.size() >= N ? s(N - 1) : 0.0;
  c.threshold = c.largest * static_cast<double>(N) * std::numeric_limits<double>::epsilon();
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > c.threshold) ++c.rank;
  return c;
}

}  // namespace underact::model
