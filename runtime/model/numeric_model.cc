#include "runtime/model/numeric_model.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace underact::model {

NumericData::NumericData(int n_)
    : n(n_),
      theta(n_),
      joint(2, n_ + 1),
      com(2, n_),
      omega(n_),
      alpha(n_),
      a_joint(2, n_ + 1),
      a_com(2, n_),
      force(2, n_ + 1),
      moment(n_ + 1),
      composite(static_cast<std::size_t>(n_)),
      zero(Eigen::VectorXd::Zero(n_)),
      x_q(n_),
      x_qd(n_),
      tau_up(n_),
      tau_down(n_),
      qdd(n_),
      b(n_),
      M(n_, n_),
      product(n_, n_),
      llt(n_),
      spatial(n_) {}

namespace {
inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
inline Eigen::Vector2d unit(double angle) { return {std::cos(angle), std::sin(angle)}; }
inline Eigen::Vector2d perp(const Eigen::Vector2d& u) { return {-u.y(), u.x()}; }
}  // namespace

void forward_kinematics(const Params& p, NumericData& d, const VecRef& q) {
  if (p.spatial()) return forward_kinematics(p, d.spatial, q);
  double theta = 0.0;
  d.joint.col(0).setZero();
  for (int i = 0; i < d.n; ++i) {
    theta += p.axis[i] * q[i] + p.zero_offset[i];  // docs/spec.md, "Frames"
    d.theta[i] = theta;
    const Eigen::Vector2d u = unit(theta), v = perp(u);  // link i's x and y axes
    d.com.col(i) = d.joint.col(i) + p.com[i] * u + p.com_across[i] * v;
    d.joint.col(i + 1) = d.joint.col(i) + p.length[i] * u + p.length_across[i] * v;
  }
}

void inverse_dynamics(const Params& p, NumericData& d, const VecRef& q, const VecRef& qd,
                      const VecRef& qdd, Eigen::Ref<Eigen::VectorXd> tau) {
  if (p.spatial()) return inverse_dynamics(p, d.spatial, q, qd, qdd, tau);
  const int n = d.n;
  forward_kinematics(p, d, q);
  // Forward pass: velocities and accelerations. The base accelerates at -g, which puts gravity
  // into every link's inertial force (the usual Newton–Euler device).
  double omega = 0.0, alpha = 0.0;
  d.a_joint.col(0) = -p.gravity;
  for (int i = 0; i < n; ++i) {
    omega += p.axis[i] * qd[i];
    alpha += p.axis[i] * qdd[i];
    d.omega[i] = omega;
    d.alpha[i] = alpha;
    // A vector r fixed in link i: d²r/dt² = alpha ẑ × r - omega² r.
    auto rate = [&](const Eigen::Vector2d& r) -> Eigen::Vector2d {
      return alpha * perp(r) - omega * omega * r;
    };
    d.a_com.col(i) = d.a_joint.col(i) + rate(d.com.col(i) - d.joint.col(i));
    d.a_joint.col(i + 1) = d.a_joint.col(i) + rate(d.joint.col(i + 1) - d.joint.col(i));
  }
  // Backward pass: the force and moment that link i-1 exerts on link i at joint i.
  d.force.col(n).setZero();
  d.moment[n] = 0.0;
  // tau_i is the moment about joint i's axis, a_i times the one about +z.
  for (int i = n - 1; i >= 0; --i) {
    const Eigen::Vector2d f_inertial = p.mass[i] * d.a_com.col(i);
    d.force.col(i) = f_inertial + d.force.col(i + 1);
    d.moment[i] = p.inertia[i] * d.alpha[i] + cross(d.com.col(i) - d.joint.col(i), f_inertial) +
                  cross(d.joint.col(i + 1) - d.joint.col(i), d.force.col(i + 1)) + d.moment[i + 1];
    tau[i] = p.axis[i] * d.moment[i];
  }
}

void bias(const Params& p, NumericData& d, const VecRef& q, const VecRef& qd,
          Eigen::Ref<Eigen::VectorXd> b) {
  inverse_dynamics(p, d, q, qd, d.zero, b);
}

void mass_matrix(const Params& p, NumericData& d, const VecRef& q, Eigen::Ref<Eigen::MatrixXd> M) {
  if (p.spatial()) return mass_matrix(p, d.spatial, q, M);
  const int n = d.n;
  forward_kinematics(p, d, q);
  // Planar spatial inertia of link k at the base origin, in coordinates (omega, vx, vy):
  //   [[I + m|c|², -m c_y, m c_x], [-m c_y, m, 0], [m c_x, 0, m]],
  // accumulated from the tip inwards into composite inertias of links i..n.
  Eigen::Matrix3d acc = Eigen::Matrix3d::Zero();
  for (int k = n - 1; k >= 0; --k) {
    const double m = p.mass[k];
    const double cx = d.com(0, k), cy = d.com(1, k);
    Eigen::Matrix3d I;
    I << p.inertia[k] + m * (cx * cx + cy * cy), -m * cy, m * cx,  //
        -m * cy, m, 0.0,                                           //
        m * cx, 0.0, m;
    acc += I;
    d.composite[static_cast<std::size_t>(k)] = acc;
  }
  // Motion subspace of joint i (a unit rate of q_i, a rotation a_i about joint i's axis), seen
  // at the origin: S_i = a_i (1, p_iy, -p_ix). M_ij = S_i^T Ic_max(i,j) S_j.
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d Si = p.axis[i] * Eigen::Vector3d(1.0, d.joint(1, i), -d.joint(0, i));
    for (int j = i; j < n; ++j) {
      const Eigen::Vector3d Sj = p.axis[j] * Eigen::Vector3d(1.0, d.joint(1, j), -d.joint(0, j));
      const double v = Si.dot(d.composite[static_cast<std::size_t>(j)] * Sj);
      M(i, j) = v;
      M(j, i) = v;
    }
  }
}

void tip(const Params& p, NumericData& d, const VecRef& q, Eigen::Ref<Eigen::VectorXd> x) {
  if (p.spatial()) return tip(p, d.spatial, q, x);
  forward_kinematics(p, d, q);
  x[0] = d.joint(0, d.n);
  x[1] = d.joint(1, d.n);
  x[2] = d.theta[d.n - 1];
}

void tip_rotation(const Params& p, NumericData& d, const VecRef& q, Eigen::Ref<Eigen::MatrixXd> R) {
  if (!p.spatial()) throw std::logic_error("tip_rotation: a planar arm does not have it");
  Eigen::Matrix3d r;
  tip_rotation(p, d.spatial, q, r);
  R = r;
}

void jacobian(const Params& p, NumericData& d, const VecRef& q, Eigen::Ref<Eigen::MatrixXd> J) {
  if (p.spatial()) return jacobian(p, d.spatial, q, J);
  forward_kinematics(p, d, q);
  const Eigen::Vector2d t = d.joint.col(d.n);
  for (int j = 0; j < d.n; ++j) {
    // q_j turns the tip about joint j: along a_j ẑ × (tip - p_j); phi turns by a_j.
    J(0, j) = -p.axis[j] * (t.y() - d.joint(1, j));
    J(1, j) = p.axis[j] * (t.x() - d.joint(0, j));
    J(2, j) = p.axis[j];
  }
}

void jacobian_dot_qd(const Params& p, NumericData& d, const VecRef& q, const VecRef& qd,
                     Eigen::Ref<Eigen::VectorXd> a) {
  if (p.spatial()) return jacobian_dot_qd(p, d.spatial, q, qd, a);
  forward_kinematics(p, d, q);
  Eigen::Vector2d acc = Eigen::Vector2d::Zero();
  double omega = 0.0;
  for (int i = 0; i < d.n; ++i) {
    omega += p.axis[i] * qd[i];
    acc -= omega * omega * (d.joint.col(i + 1) - d.joint.col(i));  // centripetal part
  }
  a[0] = acc.x();
  a[1] = acc.y();
  a[2] = 0.0;
}

Eigen::VectorXd forward_dynamics(const Params& p, NumericData& d, const VecRef& q, const VecRef& qd,
                                 const VecRef& tau) {
  if (p.spatial()) {
    Eigen::VectorXd qdd(d.n);
    forward_dynamics(p, d.spatial, q, qd, tau, qdd);
    return qdd;
  }
  Eigen::MatrixXd M(d.n, d.n);
  Eigen::VectorXd b(d.n);
  mass_matrix(p, d, q, M);
  bias(p, d, q, qd, b);
  return M.llt().solve(tau - b);
}

void inverse_dynamics_derivatives(const Params& p, NumericData& d, const VecRef& q,
                                  const VecRef& qd, const VecRef& qdd,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dqd) {
  d.x_q = q;
  d.x_qd = qd;
  central_differences(
      d.x_q,
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& tau) {
        inverse_dynamics(p, d, x, qd, qdd, tau);
      },
      dtau_dq, d.tau_up, d.tau_down);
  central_differences(
      d.x_qd,
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& tau) {
        inverse_dynamics(p, d, q, x, qdd, tau);
      },
      dtau_dqd, d.tau_up, d.tau_down, 1.0);
}

void forward_dynamics_derivatives(const Params& p, NumericData& d, const VecRef& q,
                                  const VecRef& qd, const VecRef& tau,
                                  Eigen::Ref<Eigen::MatrixXd> dqdd_dq,
                                  Eigen::Ref<Eigen::MatrixXd> dqdd_dqd,
                                  Eigen::Ref<Eigen::MatrixXd> Minv) {
  mass_matrix(p, d, q, d.M);
  bias(p, d, q, qd, d.b);
  d.llt.compute(d.M);  // M is positive definite
  d.qdd = tau - d.b;
  d.llt.solveInPlace(d.qdd);
  Minv.setIdentity();
  d.llt.solveInPlace(Minv);
  inverse_dynamics_derivatives(p, d, q, qd, d.qdd, dqdd_dq, dqdd_dqd);
  // M qdd(x) + b(x) = tau in x: d qdd / dx = -M^-1 d tau / dx at that qdd.
  auto times_minus_minv = [&](Eigen::Ref<Eigen::MatrixXd> D) {
    d.product.noalias() = -Minv.lazyProduct(D);
    D = d.product;
  };
  times_minus_minv(dqdd_dq);
  times_minus_minv(dqdd_dqd);
}

double total_energy(const Params& p, NumericData& d, const VecRef& q, const VecRef& qd) {
  if (p.spatial()) return total_energy(p, d.spatial, q, qd);
  Eigen::MatrixXd M(d.n, d.n);
  mass_matrix(p, d, q, M);
  double potential = 0.0;
  for (int i = 0; i < d.n; ++i) potential -= p.mass[i] * p.gravity.dot(d.com.col(i));
  return 0.5 * qd.dot(M * qd) + potential;
}

Eigen::Matrix3Xd joint_positions(const Params& p, const Eigen::VectorXd& q) {
  const int n = p.dof();
  NumericData d(n);
  forward_kinematics(p, d, q);
  Eigen::Matrix3Xd points = Eigen::Matrix3Xd::Zero(3, n + 2);  // column 0: the base's origin
  if (p.spatial()) {
    for (int i = 0; i < n; ++i)
      points.col(i + 1) = d.spatial.pose[static_cast<std::size_t>(i)].translation();
    points.col(n + 1) = d.spatial.tip_pose.translation();
  } else {
    points.topRightCorner(2, n + 1) = d.joint;  // joints 1..n, then the tip
  }
  return points;
}

}  // namespace underact::model
