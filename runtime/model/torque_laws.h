// The partitioned torque laws of the paper, numerically from M and b (the reference the generated
// kernels are tested against, and the backend of robots that are not compiled in).
//
// Each law writes the r actuated torques tau_a (spec order) and returns 0, or 1 where the matrix
// it must invert is singular (then tau_a is all zero), like the generated C ABI (docs/abi.md).
#pragma once

#include <Eigen/Core>

#include "runtime/model/numeric_model.h"
#include "runtime/model/partition.h"

namespace underact::model {

/// Scratch space of the torque laws for one partition. Sized once.
/// The numeric laws' scratch space (sized once for a partition; the laws allocate nothing).
struct TorqueLawData {
  explicit TorqueLawData(const Partition& part);
  NumericData model;          ///< the numeric model's own workspace
  Eigen::MatrixXd M;          ///< n x n: the mass matrix at q
  Eigen::MatrixXd J;          ///< 3 x n: the tip Jacobian of eq. (7)
  Eigen::MatrixXd K;          ///< n x n: K = J_n^-1 of eq. (8)
  Eigen::MatrixXd Jn;         ///< n x n: the first n rows of J, factorised in place to give K
  Eigen::VectorXd b;          ///< n: the bias b(q, qd)
  Eigen::VectorXd qd_locked;  ///< n: qd with the passive joints' velocities zeroed (eq. 21)
  Eigen::VectorXd a;          ///< 3: Jdot qd
  Eigen::VectorXd rhs;        ///< n: K_a xa_dd - K Jdot qd of eq. (12)
  Eigen::VectorXd xdd;   ///< n: the joint accelerations K (xdd - Jdot qd), x_p's solved (eq. 12)
  Eigen::MatrixXd A;     ///< p x p: the matrix eq. (17) or (12) inverts (M_pd, or M_p K_p)
  Eigen::MatrixXd B;     ///< p x (r + 1): right-hand sides of that system, solved in place
  Eigen::MatrixXd A_aa;  ///< r x r: M_aa of eq. (21)
};

enum TorqueStatus : int { kTorqueOk = 0, kTorqueSingular = 1 };

/// eq. (20): tau_a = (M_ac - M_ad M_pd^-1 M_pc) qc_dd - M_ad M_pd^-1 b_p + b_a.
/// qc_dd: r accelerations in the order of part.controlled. Singular: M_pd.
int joint_torque(const Params& p, const Partition& part, TorqueLawData& d, const VecRef& q,
                 const VecRef& qd, const VecRef& qc_dd, Eigen::Ref<Eigen::VectorXd> tau_a);

/// eq. (21): tau_a = M_aa qa_dd + b_a with the passive joints locked (their velocities taken as
/// zero). qa_dd: r accelerations in the order of part.actuated. Never singular.
int braked_torque(const Params& p, const Partition& part, TorqueLawData& d, const VecRef& q,
                  const VecRef& qd, const VecRef& qa_dd, Eigen::Ref<Eigen::VectorXd> tau_a);

/// eq. (12): tau_a = [M_a - M_a K_p (M_p K_p)^-1 M_p](K_a xa_dd - K Jdot qd)
///                   - M_a K_p (M_p K_p)^-1 b_p + b_a,
/// with K = J^-1 for the first n task coordinates (eq. 8) and x = (x_a, x_p) (eq. 9).
/// xa_dd: r accelerations in the order of part.cartesian. Singular: J or M_p K_p.
int cartesian_torque(const Params& p, const Partition& part, TorqueLawData& d, const VecRef& q,
                     const VecRef& qd, const VecRef& xa_dd, Eigen::Ref<Eigen::VectorXd> tau_a);

/// The laws alone, from the M, b (and for eq. (12) J, Jdot qd) already in `d` (d.M, d.b, d.J,
/// d.a): for M and b from another source, e.g. a peer library in bench/. b must be taken at the
/// locked velocities for eq. (21).
int joint_torque_law(const Partition& part, TorqueLawData& d, const VecRef& qc_dd,
                     Eigen::Ref<Eigen::VectorXd> tau_a);
int braked_torque_law(const Partition& part, TorqueLawData& d, const VecRef& qa_dd,
                      Eigen::Ref<Eigen::VectorXd> tau_a);
int cartesian_torque_law(const Partition& part, TorqueLawData& d, const VecRef& xa_dd,
                         Eigen::Ref<Eigen::VectorXd> tau_a);
/// eq. (12) solved in joint space, the form spatial arms use (J is 6 x n, not square, so K =
/// J^-1 of eq. (8) does not exist): the passive rows of eq. (6) give qp_dd in terms of qa_dd,
/// the rows x_a of J qdd + Jdot qd = xdd then give qa_dd, and eq. (10) tau_a. The same torque
/// as the K form wherever both are regular (tests/runtime/model/torque_laws_test.cc), for any
/// n. Singular: M_pp, or the Jacobian J_aa - J_ap M_pp^-1 M_pa of x_a in the actuated joints.
int cartesian_torque_law_joint_space(const Partition& part, TorqueLawData& d, const VecRef& xa_dd,
                                     Eigen::Ref<Eigen::VectorXd> tau_a);

}  // namespace underact::model
