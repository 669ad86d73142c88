// The KDL peer against the numeric reference model: a peer is proven equal before it is
// benchmarked.
#include "bench/peers/kdl_chain.h"

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

#include "runtime/model/numeric_model.h"
#include "tests/support/random_arm.h"

using namespace underact;
using namespace underact::peers;
using namespace underact::testing;

TEST_CASE("kdl_chain has one RotZ joint per link and its tip at the arm's tip", "[bench][kdl]") {
  RandomArm rnd(5);
  const model::Params p = rnd.params(4);
  const KDL::Chain chain = kdl_chain(p);
  REQUIRE(chain.getNrOfJoints() == 4);
  REQUIRE(chain.getNrOfSegments() == 4);
  double reach = 0.0;
  for (unsigned i = 0; i < 4; ++i) {
    CHECK(chain.getSegment(i).getJoint().getType() == KDL::Joint::RotZ);
    CHECK(chain.getSegment(i).getInertia().getMass() == p.mass[i]);
    reach += p.length[i];
  }
  // At q = 0 the chain lies along the base x axis.
  KDL::Frame tip = KDL::Frame::Identity();
  for (unsigned i = 0; i < 4; ++i) tip = tip * chain.getSegment(i).pose(0.0);
  CHECK(tip.p.x() == Approx(reach).epsilon(1e-14));
  CHECK(tip.p.y() == Approx(0.0).margin(1e-14));
}

TEST_CASE("KDL's M and b equal the numeric model's on random chains, n = 2..8", "[bench][kdl]") {
  RandomArm rnd(23);
  int compared = 0;
  for (int n = 2; n <= 8; ++n) {
    for (int chain = 0; chain < 5; ++chain) {
      const model::Params p = rnd.params(n);
      KdlDynamics kdl(p);
      REQUIRE(kdl.dof() == n);
      model::NumericData d(n);
      Eigen::MatrixXd M(n, n), M_kdl(n, n);
      Eigen::VectorXd b(n), b_kdl(n);
      for (int k = 0; k < 20; ++k) {
        const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
        mass_matrix(p, d, q, M);
        bias(p, d, q, qd, b);
        kdl.mass_matrix(q, M_kdl);
        kdl.bias(q, qd, b_kdl);
        INFO("n = " << n << ", chain " << chain << ", state " << k << "\nM =\n"
                    << M << "\nM_kdl =\n"
                    << M_kdl << "\nb = " << b.transpose() << "\nb_kdl = " << b_kdl.transpose());
        CHECK((M_kdl - M).cwiseAbs().maxCoeff() <= 1e-10 * M.cwiseAbs().maxCoeff());
        CHECK((b_kdl - b).cwiseAbs().maxCoeff() <= 1e-10 * b.cwiseAbs().maxCoeff());
        ++compared;
      }
    }
  }
  CHECK(compared == 700);
}

TEST_CASE("KDL's forward dynamics equal M^-1 (tau - b) of the numeric model, n = 2..8",
          "[bench][kdl]") {
  RandomArm rnd(24);
  for (int n = 2; n <= 8; ++n) {
    const model::Params p = rnd.params(n);
    KdlForwardDynamics kdl(p);
    model::NumericData d(n);
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd b(n), qdd(n);
    for (int k = 0; k < 20; ++k) {
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n), tau = rnd.vector(n, 5);
      mass_matrix(p, d, q, M);
      bias(p, d, q, qd, b);
      kdl.forward_dynamics(q, qd, tau, qdd);
      const Eigen::VectorXd expected = M.llt().solve(tau - b);
      INFO("n = " << n << ", state " << k);
      CHECK((qdd - expected).cwiseAbs().maxCoeff() <= 1e-9 * (1 + expected.cwiseAbs().maxCoeff()));
    }
  }
}
