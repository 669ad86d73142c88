#include "bench/peers/kdl_chain.h"

#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <stdexcept>
#include <string>

namespace underact::peers {

namespace {

// A spatial arm (docs/spatial.md), one segment per joint as kdl_parser builds a chain from a
// URDF: the joint at its origin (a point of link i-1's frame) about its axis turned into link
// i-1's axes, the segment's tip frame the origin's, so that the segment's frame is link i's own
// (origin * Rot(axis, q) = Rot(R0 axis, q) about the origin's point, then the origin) and its
// inertia the spec's (RigidBodyInertia about the COM, in the link frame's axes). A prismatic
// joint's KDL pose is the slide alone, the origin again in the tip frame. Last, a fixed segment
// to the tip frame where it is not link n's frame itself.
KDL::Chain kdl_spatial_chain(const model::Params& p) {
  const model::SpatialGeometry& g = *p.geometry;
  auto frame = [](const Eigen::Isometry3d& x) {
    const Eigen::Matrix3d& R = x.linear();
    return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                    R(2, 1), R(2, 2)),
                      KDL::Vector(x.translation().x(), x.translation().y(), x.translation().z()));
  };
  KDL::Chain chain;
  for (int i = 0; i < p.dof(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    const std::string name = std::to_string(i + 1);
    const KDL::Frame origin = frame(g.origin[u]);
    const auto k = p.inertia3.col(i);  // ixx ixy ixz iyy iyz izz; KDL's order: xx yy zz xy xz yz
    const KDL::RigidBodyInertia inertia(p.mass[i],
                                        KDL::Vector(p.com3(0, i), p.com3(1, i), p.com3(2, i)),
                                        KDL::RotationalInertia(k[0], k[3], k[5], k[1], k[2], k[4]));
    const KDL::Vector axis = origin.M * KDL::Vector(g.axis(0, i), g.axis(1, i), g.axis(2, i));
    const bool prismatic = g.type[u] == description::JointType::prismatic;
    const KDL::Joint joint("q" + name, prismatic ? KDL::Vector::Zero() : origin.p, axis,
                           prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis);
    chain.addSegment(KDL::Segment("link" + name, joint, origin, inertia));
  }
  if (!g.tip.matrix().isIdentity(0.0))
    chain.addSegment(KDL::Segment("tip", KDL::Joint(KDL::Joint::None), frame(g.tip)));
  return chain;
}

// The gravity vector itself: the solvers accelerate the base by -grav.
KDL::Vector kdl_gravity(const model::Params& p) {
  return p.spatial() ? KDL::Vector(p.gravity3.x(), p.gravity3.y(), p.gravity3.z())
                     : KDL::Vector(p.gravity.x(), p.gravity.y(), 0.0);
}

}  // namespace

KDL::Chain kdl_chain(const model::Params& p) {
  if (p.spatial()) return kdl_spatial_chain(p);
  if ((p.axis.array() != 1.0).any() || !p.zero_offset.isZero(0.0) || !p.length_across.isZero(0.0) ||
      !p.com_across.isZero(0.0))
    throw std::invalid_argument(
        "the KDL peer models the paper's geometry only (axes +1, no offsets)");
  KDL::Chain chain;
  for (int i = 0; i < p.dof(); ++i) {
    const double I = p.inertia[i];
    // RigidBodyInertia(m, oc, Ic) takes the COM offset oc from the reference point and the
    // rotational inertia about the COM (kdl/rigidbodyinertia.hpp). The reference frame is the
    // segment's tip: ChainIdSolver_RNE and ChainDynParam::JntToMass apply getInertia() to
    // twists expressed in the frame of Segment::pose(q) = joint.pose(q) * f_tip
    // (orocos_kinematics_dynamics, orocos_kdl/src/chainidsolver_recursive_newton_euler.cpp
    // and chaindynparam.cpp).
    const KDL::RigidBodyInertia inertia(p.mass[i], KDL::Vector(p.com[i] - p.length[i], 0.0, 0.0),
                                        KDL::RotationalInertia(I, I, I, 0.0, 0.0, 0.0));
    chain.addSegment(KDL::Segment("link" + std::to_string(i + 1), KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame(KDL::Vector(p.length[i], 0.0, 0.0)), inertia));
  }
  return chain;
}

KdlDynamics::KdlDynamics(const model::Params& p)
    : chain_(kdl_chain(p)),
      dyn_(chain_, kdl_gravity(p)),
      q_(p.dof()),
      qd_(p.dof()),
      coriolis_(p.dof()),
      gravity_(p.dof()),
      H_(p.dof()) {}

void KdlDynamics::mass_matrix(const Eigen::Ref<const Eigen::VectorXd>& q,
                              Eigen::Ref<Eigen::MatrixXd> M) {
  q_.data = q;
  if (dyn_.JntToMass(q_, H_) != KDL::SolverI::E_NOERROR)
    throw std::runtime_error("KDL JntToMass failed");
  M = H_.data;
}

void KdlDynamics::bias(const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> b) {
  q_.data = q;
  qd_.data = qd;
  if (dyn_.JntToCoriolis(q_, qd_, coriolis_) != KDL::SolverI::E_NOERROR ||
      dyn_.JntToGravity(q_, gravity_) != KDL::SolverI::E_NOERROR)
    throw std::runtime_error("KDL JntToCoriolis / JntToGravity failed");
  b = coriolis_.data + gravity_.data;
}

KdlForwardDynamics::KdlForwardDynamics(const model::Params& p)
    : chain_(kdl_chain(p)),
      fd_(chain_, kdl_gravity(p)),
      q_(p.dof()),
      qd_(p.dof()),
      tau_(p.dof()),
      qdd_(p.dof()),
      f_ext_(chain_.getNrOfSegments(), KDL::Wrench::Zero()) {}  // one per segment

void KdlForwardDynamics::forward_dynamics(const Eigen::Ref<const Eigen::VectorXd>& q,
                                          const Eigen::Ref<const Eigen::VectorXd>& qd,
                                          const Eigen::Ref<const Eigen::VectorXd>& tau,
                                          Eigen::Ref<Eigen::VectorXd> qdd) {
  q_.data = q;
  qd_.data = qd;
  tau_.data = tau;
  if (fd_.CartToJnt(q_, qd_, tau_, f_ext_, qdd_) < 0)
    throw std::runtime_error("KDL ChainFdSolver_RNE failed");
  qdd = qdd_.data;
}

}  // namespace underact::peers
