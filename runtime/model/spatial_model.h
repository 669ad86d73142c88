// Numeric reference model of a spatial serial arm (any n, revolute and prismatic joints about
// any axis), by Featherstone's recursive algorithms: Newton–Euler for inverse dynamics and the
// bias b(q, qd), composite rigid bodies for M(q). The spatial counterpart of numeric_model.h,
// and like it independent of the generator's derivation, so that the two witness each other.
//
// Conventions (docs/spatial.md): link i's frame is joint i's frame, URDF's; its pose in the base
// frame is T_i = T_(i-1) O_i X_i(q_i), O_i the joint's origin (T_(-1) the base frame), X_i(q_i)
// a turn of q_i about the joint's unit axis (revolute) or a slide of q_i along it (prismatic),
// the axis in link i's frame. tau_i is the generalised force conjugate to q_i (N·m or N). Every
// vector is in the base frame; a 6-vector stacks a linear part over an angular part (velocity v
// over angular velocity omega, force f over moment n), MuJoCo's and Pinocchio's order. Gravity is
// Params::gravity3.
//
// Every function takes the parameters (constant, p.spatial() true) and a workspace (scratch),
// Pinocchio style, and allocates nothing once the workspace is built.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "runtime/model/params.h"

namespace underact::model {

using VecRef = Eigen::Ref<const Eigen::VectorXd>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Scratch space for the spatial model of an n-joint arm. Sized once, reused by every call. The
/// spatial quantities are in the base frame about its origin, (linear, angular).
struct SpatialData {
  explicit SpatialData(int n);
  int n;
  std::vector<Eigen::Isometry3d> pose;         ///< link i's frame in the base frame (n)
  Eigen::Isometry3d tip_pose;                  ///< the tip frame in the base frame
  Eigen::Matrix<double, 6, Eigen::Dynamic> S;  ///< joint i's motion for a unit qd_i (6 x n)
  Eigen::Matrix<double, 6, Eigen::Dynamic> v;  ///< link i's spatial velocity (6 x n)
  Eigen::Matrix<double, 6, Eigen::Dynamic> a;  ///< link i's spatial acceleration (6 x n)
  Eigen::Matrix<double, 6, Eigen::Dynamic> f;  ///< force of link i-1 on link i (6 x n)
  std::vector<Matrix6d> inertia;               ///< link i's spatial inertia (n)
  std::vector<Matrix6d> composite;             ///< composite spatial inertia of links i..n (n)
  Eigen::VectorXd zero;                        ///< n zeros (qdd of the bias), never written
  Eigen::MatrixXd M;                           ///< forward_dynamics' mass matrix (n x n)
  Eigen::VectorXd b;                           ///< forward_dynamics' bias (dim n)
  Eigen::LLT<Eigen::MatrixXd> llt;             ///< forward_dynamics' factor of M
};

/// Each link's frame and the tip frame in the base frame, and the joints' motion subspaces:
/// fills pose, tip_pose, S.
void forward_kinematics(const Params& p, SpatialData& d, const VecRef& q);

/// tau = M(q) qdd + b(q, qd), eq. (1), by recursive Newton–Euler. tau: dim n.
void inverse_dynamics(const Params& p, SpatialData& d, const VecRef& q, const VecRef& qd,
                      const VecRef& qdd, Eigen::Ref<Eigen::VectorXd> tau);

/// b(q, qd): Coriolis, centrifugal and gravity forces, eq. (1) (inverse dynamics at qdd = 0).
void bias(const Params& p, SpatialData& d, const VecRef& q, const VecRef& qd,
          Eigen::Ref<Eigen::VectorXd> b);

/// M(q), eq. (1), by the composite rigid body algorithm. M: n x n.
void mass_matrix(const Params& p, SpatialData& d, const VecRef& q, Eigen::Ref<Eigen::MatrixXd> M);

/// qdd = M^-1 (tau - b), eq. (1) solved, by a Cholesky factor of M held in the workspace.
/// tau, qdd: dim n.
void forward_dynamics(const Params& p, SpatialData& d, const VecRef& q, const VecRef& qd,
                      const VecRef& tau, Eigen::Ref<Eigen::VectorXd> qdd);

/// The tip frame's origin in the base frame. x: dim 3.
void tip(const Params& p, SpatialData& d, const VecRef& q, Eigen::Ref<Eigen::VectorXd> x);

/// The tip frame's orientation in the base frame (its axes as columns). R: 3 x 3.
void tip_rotation(const Params& p, SpatialData& d, const VecRef& q, Eigen::Ref<Eigen::Matrix3d> R);

/// J(q) of eq. (7): the geometric Jacobian of the tip frame's origin, rows 0–2 its linear
/// velocity, rows 3–5 the tip's angular velocity, in the base frame (MuJoCo's mj_jacSite jacp
/// over jacr). The first three rows are those of the task vector (x, y, z). J: 6 x n.
void jacobian(const Params& p, SpatialData& d, const VecRef& q, Eigen::Ref<Eigen::MatrixXd> J);

/// Jdot(q, qd) qd of eq. (8): the tip origin's classical acceleration over the tip's angular
/// acceleration at qdd = 0, without gravity, in the base frame. a: dim 6.
void jacobian_dot_qd(const Params& p, SpatialData& d, const VecRef& q, const VecRef& qd,
                     Eigen::Ref<Eigen::VectorXd> a);

/// Kinetic plus potential energy (the potential is zero at the base frame's origin).
double total_energy(const Params& p, SpatialData& d, const VecRef& q, const VecRef& qd);

}  // namespace underact::model
