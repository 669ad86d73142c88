// The partitioned torque laws of the paper, numerically from M and b (the reference the generated
// kernels are tested against, and the backend of robots that are not compiled in).
//
// Each law writes the r actuated torques tau_a (spec order) and returns 0, or 1 where the matrix
// it must invert is singular (then tau_a is all zero), like the generated C ABI (design §4).
#pragma once

#include <Eigen/Core>

#include "runtime/model/numeric_model.h"
#include "runtime/model/partition.h"

namespace underact {

/// Scratch space of the torque laws for one partition. Sized once.
struct TorqueLawData {
  TorqueLawData(const Partition& part);
  NumericData model;
  Eigen::MatrixXd M, J, K, Jn;
  Eigen::VectorXd b, qd_locked, a, rhs, xdd;
  Eigen::MatrixXd A, B;   // p x p system and its right-hand sides
  Eigen::MatrixXd A_aa;   // r x r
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

}  // namespace underact
