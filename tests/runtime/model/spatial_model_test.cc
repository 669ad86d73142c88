// The spatial reference model on random spatial arms (revolute and prismatic joints, n = 1..7):
// against MuJoCo (the MJCF export) and Orocos KDL, against itself (CRBA vs Newton–Euler, forward
// vs inverse dynamics, the energy balance, J̇q̇ by differences), against the planar model on a
// planar arm written as a spatial one, without allocating, and its drawn points (joint_positions).
#include "runtime/model/spatial_model.h"

#include <mujoco/mujoco.h>

#include <catch2/catch.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "bench/peers/kdl_chain.h"
#include "bench/peers/mujoco_chain.h"
#include "description/mjcf.h"
#include "runtime/model/numeric_model.h"
#include "tests/support/heap_counter.h"
#include "tests/support/random_spatial_arm.h"

using namespace underact;
using namespace underact::testing;

namespace {

// |a - ref| relative to |ref|, both in the max norm.
double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

// The model's values at one state, for comparing with a peer.
struct Values {
  explicit Values(int n) : d(n), M(n, n), b(n), J(6, n), x(3) {}
  void evaluate(const model::Params& p, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    mass_matrix(p, d, q, M);
    bias(p, d, q, qd, b);
    jacobian(p, d, q, J);
    tip(p, d, q, x);
    tip_rotation(p, d, q, R);
  }
  model::SpatialData d;
  Eigen::MatrixXd M;
  Eigen::VectorXd b;
  Eigen::MatrixXd J;
  Eigen::VectorXd x;
  Eigen::Matrix3d R;
};

// The largest relative differences seen, one per quantity.
struct Worst {
  double M = 0.0, b = 0.0, J = 0.0, x = 0.0, R = 0.0, qdd = 0.0, jdot = 0.0;
  int states = 0;
};

}  // namespace

TEST_CASE("spatial M, b, J, tip position and rotation match MuJoCo on 21 random arms, n = 1..7",
          "[model][spatial][mujoco]") {
  RandomArm rnd(41);
  Worst worst;
  int prismatic = 0;
  for (int n = 1; n <= 7; ++n) {
    for (int set = 0; set < 3; ++set) {
      // Friction on every second arm: MuJoCo's damping is a passive force and its frictionloss
      // a constraint, neither in qfrc_bias, so b must still agree.
      SpatialArmOptions o;
      o.friction = set % 2 == 1;
      const description::RobotSpec s = random_spatial_arm(rnd, n, o);
      for (const auto& j : s.joints)
        prismatic += j.spatial.type == description::JointType::prismatic;
      const model::Params p = model::Params::from_spec(s);
      peers::MujocoChain mj(peers::load_mjcf(description::mjcf_model(s)));
      REQUIRE(mj.model()->nv == n);
      const int site = mj_name2id(mj.model(), mjOBJ_SITE, "tip");
      REQUIRE(site >= 0);
      Values v(n);
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacp(3, n), jacr(3, n);
      for (int k = 0; k < 10; ++k) {
        const Eigen::VectorXd q = random_positions(rnd, s), qd = rnd.velocities(n);
        mj.evaluate(q, qd);
        v.evaluate(p, q, qd);
        mj_jacSite(mj.model(), mj.data(), jacp.data(), jacr.data(), site);
        Eigen::MatrixXd Jmj(6, n);
        Jmj << jacp, jacr;
        const Eigen::Vector3d xmj =
            Eigen::Map<const Eigen::Vector3d>(mj.data()->site_xpos + 3 * site);
        const Eigen::Matrix3d Rmj = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
            mj.data()->site_xmat + 9 * site);
        worst.M = std::max(worst.M, relative(v.M, mj.mass_matrix()));
        worst.b = std::max(worst.b, relative(v.b, mj.bias()));
        worst.J = std::max(worst.J, relative(v.J, Jmj));
        worst.x = std::max(worst.x, relative(v.x, xmj));
        worst.R = std::max(worst.R, relative(v.R, Rmj));
        ++worst.states;
      }
    }
  }
  INFO("max relative difference: M " << worst.M << ", b " << worst.b << ", J " << worst.J
                                     << ", tip " << worst.x << ", rotation " << worst.R);
  CHECK(worst.states == 210);
  CHECK(prismatic >= 5);
  CHECK(worst.M <= 1e-9);
  CHECK(worst.b <= 1e-9);
  CHECK(worst.J <= 1e-9);
  CHECK(worst.x <= 1e-9);
  CHECK(worst.R <= 1e-9);
}

TEST_CASE("spatial M, b, J, forward dynamics and Jdot qd match KDL on 21 random arms, n = 1..7",
          "[model][spatial][kdl]") {
  RandomArm rnd(42);
  Worst worst;
  for (int n = 1; n <= 7; ++n) {
    for (int set = 0; set < 3; ++set) {
      const description::RobotSpec s = random_spatial_arm(rnd, n);
      const model::Params p = model::Params::from_spec(s);
      peers::KdlDynamics dyn(p);
      peers::KdlForwardDynamics fd(p);
      const KDL::Chain chain = peers::kdl_chain(p);
      REQUIRE(static_cast<int>(chain.getNrOfJoints()) == n);
      KDL::ChainJntToJacSolver jac_solver(chain);
      // The hybrid representation: the end frame's origin as the reference point, base axes.
      KDL::ChainJntToJacDotSolver jdot_solver(chain);
      jdot_solver.setRepresentation(KDL::ChainJntToJacDotSolver::HYBRID);
      Values v(n);
      KDL::JntArray kq(n);
      KDL::JntArrayVel kqv(n);
      KDL::Jacobian kJ(n);
      KDL::Twist kjdot;
      Eigen::MatrixXd Mk(n, n);
      Eigen::VectorXd bk(n), qdd(n), qddk(n), jdot(6), jdotk(6);
      for (int k = 0; k < 10; ++k) {
        const Eigen::VectorXd q = random_positions(rnd, s), qd = rnd.velocities(n),
                              tau = rnd.vector(n, 5.0);
        v.evaluate(p, q, qd);
        dyn.mass_matrix(q, Mk);
        dyn.bias(q, qd, bk);
        kq.data = q;
        REQUIRE(jac_solver.JntToJac(kq, kJ) == KDL::SolverI::E_NOERROR);
        forward_dynamics(p, v.d, q, qd, tau, qdd);
        fd.forward_dynamics(q, qd, tau, qddk);
        kqv.q.data = q;
        kqv.qdot.data = qd;
        REQUIRE(jdot_solver.JntToJacDot(kqv, kjdot) == KDL::SolverI::E_NOERROR);
        for (int r = 0; r < 3; ++r) {
          jdotk[r] = kjdot.vel[r];
          jdotk[3 + r] = kjdot.rot[r];
        }
        jacobian_dot_qd(p, v.d, q, qd, jdot);
        worst.M = std::max(worst.M, relative(v.M, Mk));
        worst.b = std::max(worst.b, relative(v.b, bk));
        // KDL's Jacobian too is the end frame's origin's (linear over angular, base axes).
        worst.J = std::max(worst.J, relative(v.J, kJ.data));
        worst.qdd = std::max(worst.qdd, relative(qdd, qddk));
        worst.jdot = std::max(worst.jdot, relative(jdot, jdotk));
        ++worst.states;
      }
    }
  }
  INFO("max relative difference: M " << worst.M << ", b " << worst.b << ", J " << worst.J
                                     << ", qdd " << worst.qdd << ", J̇q̇ " << worst.jdot);
  CHECK(worst.states == 210);
  CHECK(worst.M <= 1e-9);
  CHECK(worst.b <= 1e-9);
  CHECK(worst.J <= 1e-9);
  CHECK(worst.qdd <= 1e-9);
  CHECK(worst.jdot <= 1e-9);
}

TEST_CASE("spatial Jdot qd is the central difference of J along qd, n = 1..7", "[model][spatial]") {
  RandomArm rnd(43);
  // Truncation: O(h²) times J's third derivative along qd (order |qd|³ |J|); rounding: about
  // 1e-16 |J| |qd| / h. With h = 1e-5, |qd| <= 3 and links within a few metres, both are
  // below 1e-8 of the acceleration's scale.
  const double h = 1e-5;
  double worst = 0.0;
  for (int n = 1; n <= 7; ++n) {
    for (int set = 0; set < 3; ++set) {
      const description::RobotSpec s = random_spatial_arm(rnd, n);
      const model::Params p = model::Params::from_spec(s);
      model::SpatialData d(n);
      Eigen::MatrixXd Jp(6, n), Jm(6, n);
      Eigen::VectorXd a(6);
      for (int k = 0; k < 5; ++k) {
        const Eigen::VectorXd q = random_positions(rnd, s), qd = rnd.velocities(n);
        jacobian(p, d, q + h * qd, Jp);
        jacobian(p, d, q - h * qd, Jm);
        jacobian_dot_qd(p, d, q, qd, a);
        const Eigen::VectorXd diff = (Jp - Jm) / (2 * h) * qd;
        worst =
            std::max(worst, (a - diff).cwiseAbs().maxCoeff() / (1.0 + diff.cwiseAbs().maxCoeff()));
      }
    }
  }
  INFO("max relative difference " << worst);
  CHECK(worst <= 1e-8);
}

TEST_CASE(
    "spatial dynamics agree with themselves: CRBA columns are Newton–Euler at unit qdd, "
    "M forward_dynamics(tau) + b = tau, and dE/dt = qd·tau",
    "[model][spatial]") {
  RandomArm rnd(44);
  double worst_crba = 0.0, worst_fd = 0.0, worst_energy = 0.0;
  for (int n = 1; n <= 7; ++n) {
    for (int set = 0; set < 3; ++set) {
      const description::RobotSpec s = random_spatial_arm(rnd, n);
      const model::Params p = model::Params::from_spec(s);
      model::SpatialData d(n);
      Eigen::MatrixXd M(n, n);
      Eigen::VectorXd b(n), tau0(n), tau(n), qdd(n);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      const Eigen::VectorXd q = random_positions(rnd, s), qd = rnd.velocities(n),
                            f = rnd.vector(n, 5.0);
      mass_matrix(p, d, q, M);
      CHECK((M - M.transpose()).cwiseAbs().maxCoeff() == 0.0);
      inverse_dynamics(p, d, q, zero, zero, tau0);
      for (int j = 0; j < n; ++j) {
        inverse_dynamics(p, d, q, zero, Eigen::VectorXd::Unit(n, j), tau);
        worst_crba = std::max(worst_crba, relative(tau - tau0, M.col(j)));
      }
      bias(p, d, q, qd, b);
      forward_dynamics(p, d, q, qd, f, qdd);
      worst_fd = std::max(worst_fd, relative(M * qdd + b, f));
      inverse_dynamics(p, d, q, qd, qdd, tau);
      worst_fd = std::max(worst_fd, relative(tau, f));
      // The energy's rate along the motion (q, qd, qdd) by a central difference in time: the
      // power of the applied forces, O(h²) apart.
      const double h = 1e-5;
      const double rate = (total_energy(p, d, q + h * qd, qd + h * qdd) -
                           total_energy(p, d, q - h * qd, qd - h * qdd)) /
                          (2 * h);
      worst_energy =
          std::max(worst_energy, std::abs(rate - qd.dot(f)) / (1.0 + std::abs(qd.dot(f))));
    }
  }
  INFO("CRBA " << worst_crba << ", forward dynamics " << worst_fd << ", energy " << worst_energy);
  CHECK(worst_crba <= 1e-12);
  CHECK(worst_fd <= 1e-10);
  CHECK(worst_energy <= 1e-7);
}

TEST_CASE(
    "a planar arm written as a spatial one has the planar model's M, b, tip, J and Jdot qd, "
    "n = 1..6",
    "[model][spatial]") {
  RandomArm rnd(45);
  for (int n = 1; n <= 6; ++n) {
    for (int set = 0; set < 4; ++set) {
      // The general geometry: axis signs, zero offsets, across offsets.
      const model::Params planar = rnd.general_params(n);
      const model::Params p = model::Params::from_spec(planar_as_spatial(planar));
      model::NumericData pd(n);
      model::SpatialData d(n);
      Eigen::MatrixXd M(n, n), Mp(n, n), J(6, n), Jp(3, n);
      Eigen::VectorXd b(n), bp(n), x(3), xp(3), a(6), ap(3);
      Eigen::Matrix3d R;
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
      mass_matrix(p, d, q, M);
      mass_matrix(planar, pd, q, Mp);
      bias(p, d, q, qd, b);
      bias(planar, pd, q, qd, bp);
      tip(p, d, q, x);
      tip(planar, pd, q, xp);
      tip_rotation(p, d, q, R);
      jacobian(p, d, q, J);
      jacobian(planar, pd, q, Jp);
      jacobian_dot_qd(p, d, q, qd, a);
      jacobian_dot_qd(planar, pd, q, qd, ap);
      INFO("n = " << n << ", set " << set);
      CHECK(relative(M, Mp) <= 1e-12);
      CHECK(relative(b, bp) <= 1e-12);
      CHECK((x.head<2>() - xp.head<2>()).cwiseAbs().maxCoeff() <= 1e-12);
      CHECK(x[2] == Approx(0.0).margin(1e-15));
      // phi is the angle of the tip frame's x axis.
      CHECK(std::remainder(std::atan2(R(1, 0), R(0, 0)) - xp[2], 2 * kPi) ==
            Approx(0.0).margin(1e-12));
      CHECK((J.topRows<2>() - Jp.topRows<2>()).cwiseAbs().maxCoeff() <= 1e-12);
      CHECK((J.row(5) - Jp.row(2)).cwiseAbs().maxCoeff() <= 1e-15);
      CHECK(J.middleRows<3>(2).cwiseAbs().maxCoeff() <= 1e-15);  // z, omega_x, omega_y
      CHECK((a.head<2>() - ap.head<2>()).cwiseAbs().maxCoeff() <=
            1e-12 * (1.0 + ap.cwiseAbs().maxCoeff()));
      CHECK(a.tail<4>().cwiseAbs().maxCoeff() <= 1e-12);
    }
  }
}

TEST_CASE("the spatial model allocates nothing once its workspace exists",
          "[model][spatial][alloc]") {
  RandomArm rnd(46);
  for (int n : {1, 3, 7}) {
    const description::RobotSpec s = random_spatial_arm(rnd, n);
    const model::Params p = model::Params::from_spec(s);
    model::SpatialData d(n);
    Eigen::MatrixXd M(n, n), J(6, n);
    Eigen::VectorXd b(n), tau(n), qdd(n), x(3), a(6);
    Eigen::Matrix3d R;
    const Eigen::VectorXd q = random_positions(rnd, s), qd = rnd.velocities(n),
                          f = rnd.vector(n, 1.0);
    HeapCounter heap;
    forward_kinematics(p, d, q);
    inverse_dynamics(p, d, q, qd, f, tau);
    bias(p, d, q, qd, b);
    mass_matrix(p, d, q, M);
    forward_dynamics(p, d, q, qd, f, qdd);
    tip(p, d, q, x);
    tip_rotation(p, d, q, R);
    jacobian(p, d, q, J);
    jacobian_dot_qd(p, d, q, qd, a);
    const double e = total_energy(p, d, q, qd);
    const std::size_t calls = heap.calls();  // before INFO, which allocates
    INFO("n = " << n << ", energy " << e);
    CHECK(calls == 0);
  }
}

TEST_CASE("joint_positions of a spatial arm: joint 1 at its origin, the last point tip(), n = 1..7",
          "[model][spatial]") {
  RandomArm rnd(47);
  for (int n = 1; n <= 7; ++n) {
    for (int set = 0; set < 3; ++set) {
      const description::RobotSpec s = random_spatial_arm(rnd, n);
      const model::Params p = model::Params::from_spec(s);
      model::SpatialData d(n);
      Eigen::VectorXd x(3);
      const Eigen::VectorXd q = random_positions(rnd, s);
      const Eigen::Matrix3Xd points = joint_positions(p, q);
      REQUIRE(points.cols() == n + 2);
      tip(p, d, q, x);
      CHECK((points.col(n + 1) - x).cwiseAbs().maxCoeff() < 1e-14);
      CHECK(points.col(0).isZero());
      // Joint 1's frame is its origin in the base frame, whatever q_1 (a slide moves it along
      // the axis).
      const auto& j1 = s.joints[0].spatial;
      Eigen::Vector3d origin(j1.origin.xyz[0], j1.origin.xyz[1], j1.origin.xyz[2]);
      if (j1.type == description::JointType::prismatic)
        origin += q[0] * p.geometry->origin[0].linear() * p.geometry->axis.col(0);
      CHECK((points.col(1) - origin).cwiseAbs().maxCoeff() < 1e-14);
    }
  }
}
