#include "runtime/model/torque_laws.h"

#include "runtime/model/kernel_registry.h"
#include "runtime/model/small_solve.h"

namespace underact::model {

TorqueLawData::TorqueLawData(const Partition& part)
    : model(part.n),
      M(part.n, part.n),
      J(task_rows(part.spatial), part.n),
      K(part.n, part.n),
      Jn(part.n, part.n),
      b(part.n),
      qd_locked(part.n),
      a(task_rows(part.spatial)),
      rhs(part.n),
      xdd(part.n),
      A(part.p(), part.p()),
      B(part.p(), part.r() + 1),
      A_aa(part.r(), part.r()) {}

namespace {
double max_abs(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  return m.size() ? m.cwiseAbs().maxCoeff() : 0.0;
}

/// The actuated rows of eq. (6), eq. (10): tau_a = M_a qdd + b_a, qdd in d.xdd.
void actuated_rows(const Partition& part, const TorqueLawData& d,
                   Eigen::Ref<Eigen::VectorXd> tau_a) {
  for (int i = 0; i < part.r(); ++i) {
    const int row = part.actuated[i];
    double s = d.b[row];
    for (int k = 0; k < part.n; ++k) s += d.M(row, k) * d.xdd[k];
    tau_a[i] = s;
  }
}
}  // namespace

int joint_torque(const Params& prm, const Partition& part, TorqueLawData& d, const VecRef& q,
                 const VecRef& qd, const VecRef& qc_dd, Eigen::Ref<Eigen::VectorXd> tau_a) {
  mass_matrix(prm, d.model, q, d.M);
  bias(prm, d.model, q, qd, d.b);
  return joint_torque_law(part, d, qc_dd, tau_a);
}

int joint_torque_law(const Partition& part, TorqueLawData& d, const VecRef& qc_dd,
                     Eigen::Ref<Eigen::VectorXd> tau_a) {
  const int r = part.r(), p = part.p();
  // Second line of eq. (5): M_pd qdrive_dd = -(M_pc qc_dd + b_p), eq. (17). Solve for qdrive_dd.
  for (int i = 0; i < p; ++i) {
    const int row = part.passive[i];
    double s = d.b[row];
    for (int k = 0; k < r; ++k) s += d.M(row, part.controlled[k]) * qc_dd[k];
    d.B(i, 0) = -s;
    for (int j = 0; j < p; ++j) d.A(i, j) = d.M(row, part.driving[j]);
  }
  auto rhs = d.B.leftCols(1);
  if (p > 0 && !solve_in_place(d.A, rhs, max_abs(d.M))) {
    tau_a.setZero();
    return kTorqueSingular;
  }
  // First line of eq. (5) with qdrive_dd from (17): this is eq. (20).
  for (int i = 0; i < r; ++i) {
    const int row = part.actuated[i];
    double s = d.b[row];
    for (int k = 0; k < r; ++k) s += d.M(row, part.controlled[k]) * qc_dd[k];
    for (int j = 0; j < p; ++j) s += d.M(row, part.driving[j]) * d.B(j, 0);
    tau_a[i] = s;
  }
  return kTorqueOk;
}

int braked_torque(const Params& prm, const Partition& part, TorqueLawData& d, const VecRef& q,
                  const VecRef& qd, const VecRef& qa_dd, Eigen::Ref<Eigen::VectorXd> tau_a) {
  d.qd_locked = qd;
  for (int j : part.passive) d.qd_locked[j] = 0.0;
  mass_matrix(prm, d.model, q, d.M);
  bias(prm, d.model, q, d.qd_locked, d.b);
  return braked_torque_law(part, d, qa_dd, tau_a);
}

int braked_torque_law(const Partition& part, TorqueLawData& d, const VecRef& qa_dd,
                      Eigen::Ref<Eigen::VectorXd> tau_a) {
  const int r = part.r();
  for (int i = 0; i < r; ++i) {  // eq. (21)
    const int row = part.actuated[i];
    double s = d.b[row];
    for (int k = 0; k < r; ++k) s += d.M(row, part.actuated[k]) * qa_dd[k];
    tau_a[i] = s;
  }
  return kTorqueOk;
}

int cartesian_torque(const Params& prm, const Partition& part, TorqueLawData& d, const VecRef& q,
                     const VecRef& qd, const VecRef& xa_dd, Eigen::Ref<Eigen::VectorXd> tau_a) {
  mass_matrix(prm, d.model, q, d.M);
  bias(prm, d.model, q, qd, d.b);
  jacobian(prm, d.model, q, d.J);
  jacobian_dot_qd(prm, d.model, q, qd, d.a);
  return cartesian_torque_law(part, d, xa_dd, tau_a);
}

int cartesian_torque_law(const Partition& part, TorqueLawData& d, const VecRef& xa_dd,
                         Eigen::Ref<Eigen::VectorXd> tau_a) {
  if (part.spatial) return cartesian_torque_law_joint_space(part, d, xa_dd, tau_a);
  const int n = part.n, r = part.r(), p = part.p();
  // K = J^-1 over the first n task coordinates, eq. (8).
  d.Jn = d.J.topRows(n);
  d.K.setIdentity();
  if (!solve_in_place(d.Jn, d.K, max_abs(d.J.topRows(n)))) {
    tau_a.setZero();
    return kTorqueSingular;
  }
  // eq. (9)-(11) with the unknown xp_dd eliminated: in joint space,
  //   qdd = K_a xa_dd + K_p xp_dd - K Jdot qd,  and  M_p qdd + b_p = 0 gives xp_dd.
  // rhs = K_a xa_dd - K Jdot qd.
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = 0; k < r; ++k) s += d.K(i, part.cartesian[k]) * xa_dd[k];
    for (int c = 0; c < n; ++c) s -= d.K(i, c) * d.a[c];
    d.rhs[i] = s;
  }
  // A = M_p K_p (p x p); B = -(M_p rhs + b_p). Scale: |M_p| |K_p|, the size of A's entries.
  double kp_scale = 0.0;
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < n; ++i)
      kp_scale = std::max(kp_scale, std::abs(d.K(i, part.cartesian_passive[j])));
  for (int i = 0; i < p; ++i) {
    const int row = part.passive[i];
    for (int j = 0; j < p; ++j) {
      double s = 0.0;
      for (int k = 0; k < n; ++k) s += d.M(row, k) * d.K(k, part.cartesian_passive[j]);
      d.A(i, j) = s;
    }
    double s = d.b[row];
    for (int k = 0; k < n; ++k) s += d.M(row, k) * d.rhs[k];
    d.B(i, 0) = -s;
  }
  auto xp_dd = d.B.leftCols(1);
  if (p > 0 && !solve_in_place(d.A, xp_dd, max_abs(d.M) * kp_scale)) {
    tau_a.setZero();
    return kTorqueSingular;
  }
  // qdd = rhs + K_p xp_dd; tau_a = M_a qdd + b_a: eq. (12) regrouped.
  d.xdd = d.rhs;
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < n; ++i) d.xdd[i] += d.K(i, part.cartesian_passive[j]) * d.B(j, 0);
  actuated_rows(part, d, tau_a);
  return kTorqueOk;
}

int cartesian_torque_law_joint_space(const Partition& part, TorqueLawData& d, const VecRef& xa_dd,
                                     Eigen::Ref<Eigen::VectorXd> tau_a) {
  const int r = part.r(), p = part.p();
  // The passive rows of eq. (6) with tau_p = 0 (eq. (11)): M_pa qa_dd + M_pp qp_dd + b_p = 0,
  // so qp_dd = -(M_pp^-1 M_pa qa_dd + M_pp^-1 b_p). B = M_pp^-1 [M_pa | b_p].
  for (int i = 0; i < p; ++i) {
    const int row = part.passive[i];
    for (int j = 0; j < p; ++j) d.A(i, j) = d.M(row, part.passive[j]);
    for (int k = 0; k < r; ++k) d.B(i, k) = d.M(row, part.actuated[k]);
    d.B(i, r) = d.b[row];
  }
  if (p > 0 && !solve_in_place(d.A, d.B, max_abs(d.M))) {
    tau_a.setZero();
    return kTorqueSingular;
  }
  // The rows x_a of eq. (7) differentiated: J_a qdd + (Jdot qd)_a = xa_dd. With qp_dd above,
  // (J_aa - J_ap B_a) qa_dd = xa_dd - (Jdot qd)_a + J_ap B_b: J_aa - J_ap B_a is the Jacobian
  // of x_a in the actuated joints with the passive ones following the dynamics.
  double j_scale = 0.0;
  for (int i = 0; i < r; ++i) {
    const int c = part.cartesian[i];
    double s = xa_dd[i] - d.a[c];
    for (int j = 0; j < p; ++j) s += d.J(c, part.passive[j]) * d.B(j, r);
    d.rhs[i] = s;
    for (int k = 0; k < r; ++k) {
      double e = d.J(c, part.actuated[k]);
      j_scale = std::max(j_scale, std::abs(e));
      for (int j = 0; j < p; ++j) e -= d.J(c, part.passive[j]) * d.B(j, k);
      d.A_aa(i, k) = e;
    }
  }
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < r; ++i)
      j_scale = std::max(j_scale, std::abs(d.J(part.cartesian[i], part.passive[j])));
  auto qa_dd = d.rhs.head(r);
  if (!solve_in_place(d.A_aa, qa_dd, j_scale)) {
    tau_a.setZero();
    return kTorqueSingular;
  }
  // qdd in spec order: qa_dd, and qp_dd from the passive rows.
  for (int k = 0; k < r; ++k) d.xdd[part.actuated[k]] = qa_dd[k];
  for (int j = 0; j < p; ++j) {
    double s = -d.B(j, r);
    for (int k = 0; k < r; ++k) s -= d.B(j, k) * qa_dd[k];
    d.xdd[part.passive[j]] = s;
  }
  actuated_rows(part, d, tau_a);  // this is eq. (12)
  return kTorqueOk;
}

}  // namespace underact::model
