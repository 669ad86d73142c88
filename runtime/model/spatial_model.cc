#include "runtime/model/spatial_model.h"

namespace underact::model {

SpatialData::SpatialData(int n_)
    : n(n_),
      pose(static_cast<std::size_t>(n_), Eigen::Isometry3d::Identity()),
      tip_pose(Eigen::Isometry3d::Identity()),
      S(6, n_),
      v(6, n_),
      a(6, n_),
      f(6, n_),
      inertia(static_cast<std::size_t>(n_)),
      composite(static_cast<std::size_t>(n_)),
      zero(Eigen::VectorXd::Zero(n_)),
      M(n_, n_),
      b(n_),
      llt(n_) {}

namespace {

using Eigen::Vector3d;

// The spatial cross products (Featherstone's crm and crf) in the (linear, angular) order:
// d/dt of a motion vector m fixed in a body moving at v is v x m, of a force f is v x* f.
inline Vector6d cross_motion(const Vector6d& v, const Vector6d& m) {
  Vector6d r;
  r.head<3>() = v.tail<3>().cross(m.head<3>()) + v.head<3>().cross(m.tail<3>());
  r.tail<3>() = v.tail<3>().cross(m.tail<3>());
  return r;
}
inline Vector6d cross_force(const Vector6d& v, const Vector6d& f) {
  Vector6d r;
  r.head<3>() = v.tail<3>().cross(f.head<3>());
  r.tail<3>() = v.tail<3>().cross(f.tail<3>()) + v.head<3>().cross(f.head<3>());
  return r;
}

inline Eigen::Matrix3d skew(const Vector3d& c) {
  Eigen::Matrix3d s;
  s << 0.0, -c.z(), c.y(),  //
      c.z(), 0.0, -c.x(),   //
      -c.y(), c.x(), 0.0;
  return s;
}

// Link i's spatial inertia about the base origin, from its mass m, its COM c and its rotational
// inertia about the COM, both in the base frame: the momentum of a motion (v, omega) is
// (m (v + omega x c), c x m (v + omega x c) + Ic omega).
Matrix6d spatial_inertia(double m, const Vector3d& c, const Eigen::Matrix3d& Ic) {
  const Eigen::Matrix3d C = skew(c);
  Matrix6d I;
  I.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  I.topRightCorner<3, 3>() = -m * C;
  I.bottomLeftCorner<3, 3>() = m * C;
  I.bottomRightCorner<3, 3>() = Ic - m * C * C;
  return I;
}

// Link i's COM in the base frame (forward_kinematics done).
inline Vector3d com_in_base(const Params& p, const SpatialData& d, int i) {
  return d.pose[static_cast<std::size_t>(i)] * Vector3d(p.com3.col(i));
}

// Fills d.inertia from the link frames of forward_kinematics.
void link_inertias(const Params& p, SpatialData& d) {
  for (int i = 0; i < d.n; ++i) {
    const auto k = p.inertia3.col(i);  // ixx ixy ixz iyy iyz izz, in link i's axes
    Eigen::Matrix3d local;
    local << k[0], k[1], k[2],  //
        k[1], k[3], k[4],       //
        k[2], k[4], k[5];
    const Eigen::Matrix3d& R = d.pose[static_cast<std::size_t>(i)].linear();
    d.inertia[static_cast<std::size_t>(i)] =
        spatial_inertia(p.mass[i], com_in_base(p, d, i), R * local * R.transpose());
  }
}

// Velocities and accelerations from the base out (forward_kinematics done): a_i = a_(i-1) +
// S_i qdd_i + (v_i x S_i) qd_i, S_i fixed in link i-1 and in link i, with the base accelerating
// at a0.
void forward_pass(SpatialData& d, const VecRef& qd, const VecRef& qdd, const Vector6d& a0) {
  Vector6d v = Vector6d::Zero(), a = a0;
  for (int i = 0; i < d.n; ++i) {
    const Vector6d S = d.S.col(i);
    v += S * qd[i];
    a += S * qdd[i] + cross_motion(v, S) * qd[i];
    d.v.col(i) = v;
    d.a.col(i) = a;
  }
}

}  // namespace

void forward_kinematics(const Params& p, SpatialData& d, const VecRef& q) {
  const SpatialGeometry& g = *p.geometry;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  for (int i = 0; i < d.n; ++i) {
    frame = frame * g.origin[static_cast<std::size_t>(i)];  // joint i's frame at q_i = 0
    const Vector3d axis = frame.linear() * g.axis.col(i);   // in the base frame
    if (g.type[static_cast<std::size_t>(i)] == description::JointType::revolute) {
      frame.linear() = frame.linear() * Eigen::AngleAxisd(q[i], g.axis.col(i)).toRotationMatrix();
      // A turn about the line through the frame's origin: the base origin moves at p x axis.
      d.S.col(i) << frame.translation().cross(axis), axis;
    } else {
      frame.translation() += q[i] * axis;
      d.S.col(i) << axis, Vector3d::Zero();
    }
    d.pose[static_cast<std::size_t>(i)] = frame;
  }
  d.tip_pose = frame * g.tip;
}

void inverse_dynamics(const Params& p, SpatialData& d, const VecRef& q, const VecRef& qd,
                      const VecRef& qdd, Eigen::Ref<Eigen::VectorXd> tau) {
  forward_kinematics(p, d, q);
  link_inertias(p, d);
  // The base accelerates at -g, which puts gravity into every link's inertial force.
  Vector6d a0;
  a0 << -p.gravity3, Vector3d::Zero();
  forward_pass(d, qd, qdd, a0);
  // Backward pass: f_i = I_i a_i + v_i x* I_i v_i plus what link i passes on to link i+1.
  for (int i = d.n - 1; i >= 0; --i) {
    const Matrix6d& I = d.inertia[static_cast<std::size_t>(i)];
    const Vector6d v = d.v.col(i);
    d.f.col(i) = I * d.a.col(i) + cross_force(v, I * v);
    if (i + 1 < d.n) d.f.col(i) += d.f.col(i + 1);
    tau[i] = d.S.col(i).dot(d.f.col(i));  // eq. (1): the f_i that joint i transmits, along S_i
  }
}

void bias(const Params& p, SpatialData& d, const VecRef& q, const VecRef& qd,
          Eigen::Ref<Eigen::VectorXd> b) {
  inverse_dynamics(p, d, q, qd, d.zero, b);
}

void mass_matrix(const Params& p, SpatialData& d, const VecRef& q, Eigen::Ref<Eigen::MatrixXd> M) {
  forward_kinematics(p, d, q);
  link_inertias(p, d);
  // Composite inertias of links i..n from the tip inwards; M_ij = S_i^T Ic_max(i,j) S_j, eq. (1).
  for (int k = d.n - 1; k >= 0; --k) {
    const auto u = static_cast<std::size_t>(k);
    d.composite[u] = d.inertia[u];
    if (k + 1 < d.n) d.composite[u] += d.composite[u + 1];
  }
  for (int j = 0; j < d.n; ++j) {
    const Vector6d F = d.composite[static_cast<std::size_t>(j)] * d.S.col(j);
    for (int i = 0; i <= j; ++i) {
      const double m = d.S.col(i).dot(F);
      M(i, j) = m;
      M(j, i) = m;
    }
  }
}

void forward_dynamics(const Params& p, SpatialData& d, const VecRef& q, const VecRef& qd,
                      const VecRef& tau, Eigen::Ref<Eigen::VectorXd> qdd) {
  mass_matrix(p, d, q, d.M);
  bias(p, d, q, qd, d.b);
  qdd = tau - d.b;     // eq. (1) solved for qdd
  d.llt.compute(d.M);  // same size as the workspace's factor: no allocation
  d.llt.solveInPlace(qdd);
}

void tip(const Params& p, SpatialData& d, const VecRef& q, Eigen::Ref<Eigen::VectorXd> x) {
  forward_kinematics(p, d, q);
  x = d.tip_pose.translation();
}

void tip_rotation(const Params& p, SpatialData& d, const VecRef& q, Eigen::Ref<Eigen::Matrix3d> R) {
  forward_kinematics(p, d, q);
  R = d.tip_pose.linear();
}

void jacobian(const Params& p, SpatialData& d, const VecRef& q, Eigen::Ref<Eigen::MatrixXd> J) {
  forward_kinematics(p, d, q);
  const Vector3d t = d.tip_pose.translation();
  for (int j = 0; j < d.n; ++j) {
    // eq. (7): a motion (v, omega) about the base origin moves the point t at v + omega x t.
    const Vector6d S = d.S.col(j);
    J.col(j) << S.head<3>() + S.tail<3>().cross(t), S.tail<3>();
  }
}

void jacobian_dot_qd(const Params& p, SpatialData& d, const VecRef& q, const VecRef& qd,
                     Eigen::Ref<Eigen::VectorXd> a) {
  forward_kinematics(p, d, q);
  forward_pass(d, qd, d.zero, Vector6d::Zero());
  const Vector6d v = d.v.col(d.n - 1), acc = d.a.col(d.n - 1);
  const Vector3d t = d.tip_pose.translation(), omega = v.tail<3>();
  // eq. (8)'s Jdot qd. The spatial acceleration is the rate of the velocity field at a fixed
  // point; link n's point at t moves at v_t = v + omega x t, so its classical acceleration adds
  // omega x v_t.
  const Vector3d v_t = v.head<3>() + omega.cross(t);
  a.head<3>() = acc.head<3>() + acc.tail<3>().cross(t) + omega.cross(v_t);
  a.tail<3>() = acc.tail<3>();
}

double total_energy(const Params& p, SpatialData& d, const VecRef& q, const VecRef& qd) {
  forward_kinematics(p, d, q);
  link_inertias(p, d);
  forward_pass(d, qd, d.zero, Vector6d::Zero());
  double energy = 0.0;
  for (int i = 0; i < d.n; ++i) {
    const Vector6d v = d.v.col(i);
    energy += 0.5 * v.dot(d.inertia[static_cast<std::size_t>(i)] * v);
    energy -= p.mass[i] * p.gravity3.dot(com_in_base(p, d, i));
  }
  return energy;
}

}  // namespace underact::model
