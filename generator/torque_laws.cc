#include "generator/torque_laws.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "generator/functions.h"
#include "generator/symbols.h"

namespace underact::gen {

namespace {

// Minors det(A[rows, cols]) for equal-sized row and column sets (bit masks), expanded along the
// first row of the set and memoised, so that det and the whole adjugate share every minor.
class Minors {
 public:
  Minors(Builder& B, const ExMatrix& A, std::string hint) : B_(B), A_(A), hint_(std::move(hint)) {}

  ex operator()(unsigned rows, unsigned cols) {
    if (rows == 0) return 1;
    const auto key = std::make_pair(rows, cols);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    const int r0 = __builtin_ctz(rows);
    ex sum = 0;
    int sign = 1;
    for (int c = 0; c < A_.cols; ++c) {
      if (!(cols & (1u << c))) continue;
      const ex a = A_(r0, c);
      if (!a.is_zero()) sum += sign * a * (*this)(rows & ~(1u << r0), cols & ~(1u << c));
      sign = -sign;
    }
    const ex value = B_.let(fmt::format("{}det", hint_), sum);
    memo_.emplace(key, value);
    return value;
  }

 private:
  Builder& B_;
  const ExMatrix& A_;
  std::string hint_;
  std::map<std::pair<unsigned, unsigned>, ex> memo_;
};

std::vector<ex> entries_upper(const ExMatrix& M) {
  std::vector<ex> e;
  for (int i = 0; i < M.rows; ++i)
    for (int j = i; j < M.cols; ++j) e.push_back(M(i, j));
  return e;
}

ex tolerance() { return exact_number(kSingularTolerance); }

}  // namespace

DetAdj determinant_and_adjugate(Builder& B, const ExMatrix& A, const std::string& hint) {
  const int k = A.rows;
  const unsigned all = (1u << k) - 1;
  Minors minor(B, A, hint);
  DetAdj r{minor(all, all), ExMatrix(k, k)};
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)  // adj(A)_ji = (-1)^(i+j) det(A without row i, column j)
      r.adj(j, i) = ((i + j) % 2 ? -1 : 1) * minor(all & ~(1u << i), all & ~(1u << j));
  return r;
}

ExMatrix guarded_solve(Builder& B, const ExMatrix& A, const ExMatrix& Rhs, const ex& scale,
                       const std::string& hint) {
  const int k = A.rows, m = Rhs.cols;
  ExMatrix X(k, m);
  if (k == 0) return X;
  const DetAdj da = determinant_and_adjugate(B, A, hint);
  B.guard(da.det, tolerance() * GiNaC::pow(scale, k));
  const ex inv = B.let(hint + "inv", 1 / da.det);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < m; ++j) {
      ex s = 0;
      for (int l = 0; l < k; ++l) s += da.adj(i, l) * Rhs(l, j);
      X(i, j) = B.let(fmt::format("{}x{}_{}", hint, i, j), inv * s);
    }
  return X;
}

std::vector<ex> forward_dynamics_law(Builder& B, const ExMatrix& M, const std::vector<ex>& b,
                                     const std::vector<ex>& tau) {
  const int n = M.rows;
  ExMatrix L(n, n);
  std::vector<ex> D(n), Dinv(n);
  for (int j = 0; j < n; ++j) {
    ex d = M(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k) * D[k];
    D[j] = B.let("ldl_d", d);
    Dinv[j] = B.let("ldl_dinv", 1 / D[j]);
    for (int i = j + 1; i < n; ++i) {
      ex s = M(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k) * D[k];
      L(i, j) = B.let("ldl_l", s * Dinv[j]);
    }
  }
  std::vector<ex> y(n), x(n);
  for (int i = 0; i < n; ++i) {  // L y = tau - b
    ex s = tau[i] - b[i];
    for (int k = 0; k < i; ++k) s -= L(i, k) * y[k];
    y[i] = B.let("ldl_y", s);
  }
  for (int i = n - 1; i >= 0; --i) {  // D L^T x = y
    ex s = y[i] * Dinv[i];
    for (int k = i + 1; k < n; ++k) s -= L(k, i) * x[k];
    x[i] = B.let("ldl_x", s);
  }
  return x;
}

std::vector<ex> joint_torque_law(Builder& B, const spec::RobotSpec& spec, const ExMatrix& M,
                                 const std::vector<ex>& b, const std::vector<ex>& qc_dd) {
  const auto act = spec.actuated_joints(), pas = spec.passive_joints();
  const auto& ctl = spec.controlled;
  const auto drv = spec.driving_joints();
  const int r = static_cast<int>(act.size()), p = static_cast<int>(pas.size());
  // eq. (17): M_pd qd_dd = -(M_pc qc_dd + b_p).
  ExMatrix Mpd(p, p), rhs(p, 1);
  for (int i = 0; i < p; ++i) {
    ex s = b[pas[i]];
    for (int k = 0; k < r; ++k) s += M(pas[i], ctl[k]) * qc_dd[k];
    rhs(i, 0) = B.let("rhs", -s);
    for (int j = 0; j < p; ++j) Mpd(i, j) = M(pas[i], drv[j]);
  }
  const ExMatrix qd_dd = guarded_solve(B, Mpd, rhs, max_abs(entries_upper(M)), "mpd");
  // eq. (20), from the first line of eq. (5).
  std::vector<ex> tau(r);
  for (int i = 0; i < r; ++i) {
    ex s = b[act[i]];
    for (int k = 0; k < r; ++k) s += M(act[i], ctl[k]) * qc_dd[k];
    for (int j = 0; j < p; ++j) s += M(act[i], drv[j]) * qd_dd(j, 0);
    tau[i] = s;
  }
  return tau;
}

std::vector<ex> braked_torque_law(const spec::RobotSpec& spec, const ExMatrix& M,
                                  const std::vector<ex>& b_locked, const std::vector<ex>& qa_dd) {
  const auto act = spec.actuated_joints();
  const int r = static_cast<int>(act.size());
  std::vector<ex> tau(r);
  for (int i = 0; i < r; ++i) {  // eq. (21)
    ex s = b_locked[act[i]];
    for (int k = 0; k < r; ++k) s += M(act[i], act[k]) * qa_dd[k];
    tau[i] = s;
  }
  return tau;
}

std::vector<ex> cartesian_torque_law(Builder& B, const spec::RobotSpec& spec, const ExMatrix& M,
                                     const std::vector<ex>& b, const ExMatrix& J,
                                     const std::vector<ex>& Jdot_qd,
                                     const std::vector<ex>& xa_dd) {
  const int n = spec.dof();
  const auto act = spec.actuated_joints(), pas = spec.passive_joints();
  const int r = static_cast<int>(act.size()), p = static_cast<int>(pas.size());
  const auto& xa = spec.cartesian;
  std::vector<int> xp;  // x_p of eq. (9): the first n task coordinates not in x_a
  for (int c = 0; c < n; ++c)
    if (std::find(xa.begin(), xa.end(), c) == xa.end()) xp.push_back(c);

  // K = J^-1 over the first n task coordinates, eq. (8).
  ExMatrix Jn(n, n), I(n, n);
  std::vector<ex> jn_entries;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Jn(i, j) = B.let("jn", J(i, j));
      jn_entries.push_back(Jn(i, j));
      I(i, j) = i == j ? 1 : 0;
    }
  const ExMatrix K = guarded_solve(B, Jn, I, max_abs(jn_entries), "jac");

  // rhs = K_a xa_dd - K Jdot qd: qdd of eq. (9) without the K_p xp_dd term.
  std::vector<ex> rhs(n);
  for (int i = 0; i < n; ++i) {
    ex s = 0;
    for (int k = 0; k < r; ++k) s += K(i, xa[k]) * xa_dd[k];
    for (int c = 0; c < n; ++c) s -= K(i, c) * Jdot_qd[c];
    rhs[i] = B.let("qddr", s);
  }
  // eq. (11) with tau_p = 0: (M_p K_p) xp_dd = -(M_p rhs + b_p).
  ExMatrix MpKp(p, p), right(p, 1);
  std::vector<ex> kp_entries;
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < n; ++i) kp_entries.push_back(K(i, xp[j]));
  for (int i = 0; i < p; ++i) {
    for (int j = 0; j < p; ++j) {
      ex s = 0;
      for (int k = 0; k < n; ++k) s += M(pas[i], k) * K(k, xp[j]);
      MpKp(i, j) = B.let("mpkp", s);
    }
    ex s = b[pas[i]];
    for (int k = 0; k < n; ++k) s += M(pas[i], k) * rhs[k];
    right(i, 0) = B.let("rhs", -s);
  }
  const ex scale = B.let("mscale", max_abs(entries_upper(M))) * B.let("kscale", max_abs(kp_entries));
  const ExMatrix xp_dd = guarded_solve(B, MpKp, right, scale, "mpkp");
  // eq. (10) with qdd = rhs + K_p xp_dd: this is eq. (12) regrouped.
  std::vector<ex> qdd(n);
  for (int i = 0; i < n; ++i) {
    ex s = rhs[i];
    for (int j = 0; j < p; ++j) s += K(i, xp[j]) * xp_dd(j, 0);
    qdd[i] = B.let("qdd", s);
  }
  std::vector<ex> tau(r);
  for (int i = 0; i < r; ++i) {
    ex s = b[act[i]];
    for (int k = 0; k < n; ++k) s += M(act[i], k) * qdd[k];
    tau[i] = s;
  }
  return tau;
}

}  // namespace underact::gen
