// Numeric reference model of a planar serial arm (any n), by recursive algorithms (a spatial
// arm's parameters are handed to spatial_model.h's counterparts):
// Newton–Euler for inverse dynamics and the bias b(q, qd), composite rigid bodies for M(q).
// It is independent of the Lagrangian derivation of the generator, so the two witness each
// other in the tests.
//
// Conventions (docs/spec.md, "Frames"): absolute link angles theta_i = theta_(i-1) + a_i q_i + o_i
// (the paper's geometry: a_i = 1, o_i = 0, so q1 is link 1's angle from the base x axis and q_i
// link i's relative to link i-1); the next joint and the COM at R(theta_i) (along, across) from
// joint i; tau_i the generalised force conjugate to q_i. All vectors are in the base frame. Task
// coordinates are the tip's (x, y, phi) with phi = theta_n.
//
// Every function takes the parameters (constant) and a workspace (scratch), Pinocchio style, and
// allocates nothing once the workspace is built.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "runtime/model/params.h"
#include "runtime/model/spatial_model.h"

namespace underact::model {

/// Scratch space for the numeric model of an n-joint arm. Sized once, reused by every call.
struct NumericData {
  explicit NumericData(int n);
  int n;
  Eigen::VectorXd theta;     ///< absolute link angles (dim n)
  Eigen::Matrix2Xd joint;    ///< joint positions; column n is the tip (2 x n+1)
  Eigen::Matrix2Xd com;      ///< COM positions (2 x n)
  Eigen::VectorXd omega;     ///< absolute angular velocities (dim n)
  Eigen::VectorXd alpha;     ///< absolute angular accelerations (dim n)
  Eigen::Matrix2Xd a_joint;  ///< joint accelerations, column n the tip (2 x n+1)
  Eigen::Matrix2Xd a_com;    ///< COM accelerations (2 x n)
  Eigen::Matrix2Xd force;    ///< force of link i-1 on link i at joint i (2 x n+1)
  Eigen::VectorXd moment;    ///< moment of link i-1 on link i (dim n+1)
  std::vector<Eigen::Matrix3d>
      composite;         ///< composite spatial inertia of links i..n, at the origin
  Eigen::VectorXd zero;  ///< n zeros (qdd of the bias), never written
  // The derivatives' scratch (inverse_dynamics_derivatives, forward_dynamics_derivatives).
  Eigen::VectorXd x_q, x_qd;         ///< the perturbed q and qd (dim n)
  Eigen::VectorXd tau_up, tau_down;  ///< tau at x_j + h and x_j - h, then +- 2h (dim n)
  Eigen::VectorXd qdd, b;            ///< the forward dynamics' qdd and b (dim n)
  Eigen::MatrixXd M, product;        ///< its M, and -M^-1 d tau / dx before it is copied out
  Eigen::LLT<Eigen::MatrixXd> llt;   ///< M's Cholesky factor
  /// A spatial arm's workspace: every function below hands a spatial arm's parameters
  /// (Params::spatial()) to spatial_model.h's counterpart with it.
  SpatialData spatial;
};

using VecRef = Eigen::Ref<const Eigen::VectorXd>;

/// Link angles and joint / COM positions: fills theta, joint, com.
void forward_kinematics(const Params& p, NumericData& d, const VecRef& q);

/// tau = M(q) qdd + b(q, qd), eq. (1), by recursive Newton–Euler. tau: dim n.
void inverse_dynamics(const Params& p, NumericData& d, const VecRef& q, const VecRef& qd,
                      const VecRef& qdd, Eigen::Ref<Eigen::VectorXd> tau);

/// b(q, qd): Coriolis, centrifugal and gravity torques, eq. (1) (inverse dynamics at qdd = 0).
void bias(const Params& p, NumericData& d, const VecRef& q, const VecRef& qd,
          Eigen::Ref<Eigen::VectorXd> b);

/// M(q), eq. (1), by the composite rigid body algorithm. M: n x n.
void mass_matrix(const Params& p, NumericData& d, const VecRef& q, Eigen::Ref<Eigen::MatrixXd> M);

/// The tip's task coordinates (x, y, phi). x: dim 3.
void tip(const Params& p, NumericData& d, const VecRef& q, Eigen::Ref<Eigen::VectorXd> x);

/// The tip frame's rotation in the base frame (3 x 3): spatial arms only (std::logic_error).
void tip_rotation(const Params& p, NumericData& d, const VecRef& q, Eigen::Ref<Eigen::MatrixXd> R);

/// J(q) with xd = J qd, eq. (7), for the task vector (x, y, phi). J: 3 x n (spatial: 6 x n,
/// spatial_model.h).
void jacobian(const Params& p, NumericData& d, const VecRef& q, Eigen::Ref<Eigen::MatrixXd> J);

/// Jdot(q, qd) qd: the tip's acceleration at qdd = 0 (used in eq. (8)). a: dim 3.
void jacobian_dot_qd(const Params& p, NumericData& d, const VecRef& q, const VecRef& qd,
                     Eigen::Ref<Eigen::VectorXd> a);

/// Forward dynamics qdd = M^-1 (tau - b), by a Cholesky solve (allocates; not for control loops).
Eigen::VectorXd forward_dynamics(const Params& p, NumericData& d, const VecRef& q, const VecRef& qd,
                                 const VecRef& tau);

/// The numeric derivatives' step, relative to max(1, |x_j|), rounded down to a power of two (so
/// that x_j +- h and x_j +- 2h are exact): about the fifth root of the double's epsilon, where
/// the five-point central difference's truncation error (h^4 / 30 times the fifth derivative)
/// and its rounding error (about 1.5 eps |f| / h) balance, both near 1e-13 of f's scale. (The
/// three-point difference's best, near 1e-11, times the condition of M, which reaches 1e5 on
/// the iiwa7, was too coarse for d qdd / dx = -M^-1 d tau / dx.)
inline constexpr double kDerivativeStep = 1e-3;

/// The step at x: 2^floor(log2(relative max(1, |x|))).
inline double derivative_step(double x, double relative = kDerivativeStep) {
  return std::ldexp(1.0, std::ilogb(relative * std::max(1.0, std::abs(x))));
}

/// D = d f / d x at x, column j by the five-point central difference
/// (8 (f(x + h e_j) - f(x - h e_j)) - (f(x + 2h e_j) - f(x - 2h e_j))) / (12 h), h =
/// derivative_step(x_j, relative): exact, up to rounding, for f polynomial of degree 4 or less
/// in x at any step. f(x, out) writes f at x into out; `up` and `down` are scratch of f's
/// dimension; x is perturbed in place and restored. Allocates nothing itself.
template <class F>
void central_differences(Eigen::VectorXd& x, F&& f, Eigen::Ref<Eigen::MatrixXd> D,
                         Eigen::VectorXd& up, Eigen::VectorXd& down,
                         double relative = kDerivativeStep) {
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double x0 = x[j], h = derivative_step(x0, relative);
    x[j] = x0 + h;
    f(x, up);
    x[j] = x0 - h;
    f(x, down);
    D.col(j) = 8.0 * (up - down);
    x[j] = x0 + 2.0 * h;
    f(x, up);
    x[j] = x0 - 2.0 * h;
    f(x, down);
    x[j] = x0;
    D.col(j) = (D.col(j) - (up - down)) / (12.0 * h);
  }
}

/// d tau / dq and d tau / dqd of tau = M(q) qdd + b(q, qd), eq. (1), at fixed qdd, by central
/// differences of inverse_dynamics (central_differences): n x n each, entry (i, j) = d tau_i /
/// d x_j. In qd with the step max(1, |qd_j|) rounded to a power of two: tau is quadratic in qd
/// (b = C(q, qd) qd + g(q)), so the difference is exact at any step, and a large one divides
/// its rounding error by 1000. Planar or spatial (the parameters say which). Allocates nothing.
void inverse_dynamics_derivatives(const Params& p, NumericData& d, const VecRef& q,
                                  const VecRef& qd, const VecRef& qdd,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dq,
                                  Eigen::Ref<Eigen::MatrixXd> dtau_dqd);

/// The derivatives of the forward dynamics qdd = M^-1 (tau - b), eq. (1) solved, at fixed tau:
/// dqdd_dq = -M^-1 d tau / dq and dqdd_dqd = -M^-1 d tau / dqd with the inverse dynamics'
/// derivatives (above) taken at that qdd, and Minv = M^-1 = d qdd / d tau. Allocates nothing.
void forward_dynamics_derivatives(const Params& p, NumericData& d, const VecRef& q,
                                  const VecRef& qd, const VecRef& tau,
                                  Eigen::Ref<Eigen::MatrixXd> dqdd_dq,
                                  Eigen::Ref<Eigen::MatrixXd> dqdd_dqd,
                                  Eigen::Ref<Eigen::MatrixXd> Minv);

/// Kinetic plus potential energy (the potential is zero at the base's height).
double total_energy(const Params& p, NumericData& d, const VecRef& q, const VecRef& qd);

/// Where the arm is, for drawing it: the base's origin (column 0), joint i's origin (column i,
/// i = 1..n: where link i starts; a prismatic joint's after its slide) and the tip (column
/// n + 1), in the base frame (3 x n+2). A planar arm's points have z = 0 and its joint 1 is at
/// the base. Builds a workspace and calls forward_kinematics: allocates, not for control loops.
Eigen::Matrix3Xd joint_positions(const Params& p, const Eigen::VectorXd& q);

}  // namespace underact::model
