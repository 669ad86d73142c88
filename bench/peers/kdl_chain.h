// The planar or spatial chain in Orocos KDL, a reference peer for tests and benchmarks:
// M(q) and b(q, qd) of eq. (1) by KDL::ChainDynParam, and the forward dynamics by
// KDL::ChainFdSolver_RNE.
#pragma once

#include <Eigen/Core>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "runtime/model/params.h"

namespace underact::peers {

/// A KDL chain of n segments, each a RotZ joint at its root and its frame at the link's tip
/// (Frame(Vector(l_i, 0, 0))). KDL expresses a segment's inertia in its tip frame, so link i's
/// COM sits at (l_ci - l_i, 0, 0) there; the rotational inertia is about the COM, with Ixx and
/// Iyy (which planar motion never excites) set equal to Izz. A spatial arm (p.spatial()): per
/// joint a fixed segment to its origin and a segment of the joint (RotAxis or TransAxis about
/// its axis) whose tip frame is link i's, then a fixed segment to the tip frame; the chain's
/// end frame is the tip frame.
KDL::Chain kdl_chain(const model::Params& p);

/// M(q) and b(q, qd) by KDL's ChainDynParam: b = JntToCoriolis + JntToGravity. The KDL joint
/// arrays are allocated once, at construction.
class KdlDynamics {
 public:
  explicit KdlDynamics(const model::Params& p);
  // ChainDynParam keeps a reference to the chain: the pair must stay where it was built.
  KdlDynamics(const KdlDynamics&) = delete;
  KdlDynamics& operator=(const KdlDynamics&) = delete;

  int dof() const { return static_cast<int>(q_.rows()); }

  /// M(q), eq. (1), by JntToMass (Featherstone's composite rigid body algorithm). M: n x n.
  void mass_matrix(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> M);
  /// b(q, qd), eq. (1): Coriolis and centrifugal torques plus gravity torques. b: dim n.
  void bias(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
            Eigen::Ref<Eigen::VectorXd> b);

 private:
  KDL::Chain chain_;
  KDL::ChainDynParam dyn_;
  KDL::JntArray q_, qd_, coriolis_, gravity_;
  KDL::JntSpaceInertiaMatrix H_;
};

/// qdd = M^-1 (tau - b), eq. (1) solved, by KDL's ChainFdSolver_RNE (M by composite rigid
/// bodies, b by Newton-Euler, an LDL^T solve). Workspaces allocated once, at construction.
class KdlForwardDynamics {
 public:
  explicit KdlForwardDynamics(const model::Params& p);
  KdlForwardDynamics(const KdlForwardDynamics&) = delete;  // the solver refers to the chain
  KdlForwardDynamics& operator=(const KdlForwardDynamics&) = delete;

  /// q, qd, tau, qdd: dim n.
  void forward_dynamics(const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& qd,
                        const Eigen::Ref<const Eigen::VectorXd>& tau,
                        Eigen::Ref<Eigen::VectorXd> qdd);

 private:
  KDL::Chain chain_;
  KDL::ChainFdSolver_RNE fd_;
  KDL::JntArray q_, qd_, tau_, qdd_;
  KDL::Wrenches f_ext_;  // zero: no external forces
};

}  // namespace underact::peers
