#include "bench/peers/kdl_chain.h"

#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include <stdexcept>
#include <string>

namespace underact::peers {

KDL::Chain kdl_chain(const Params& p) {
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

KdlDynamics::KdlDynamics(const Params& p)
    : chain_(kdl_chain(p)),
      // The gravity vector itself: the solvers accelerate the base by -grav.
      dyn_(chain_, KDL::Vector(p.gravity.x(), p.gravity.y(), 0.0)),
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

KdlForwardDynamics::KdlForwardDynamics(const Params& p)
    : chain_(kdl_chain(p)),
      fd_(chain_, KDL::Vector(p.gravity.x(), p.gravity.y(), 0.0)),
      q_(p.dof()),
      qd_(p.dof()),
      tau_(p.dof()),
      qdd_(p.dof()),
      f_ext_(static_cast<std::size_t>(p.dof()), KDL::Wrench::Zero()) {}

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
