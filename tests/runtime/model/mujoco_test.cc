// The numeric reference model against MuJoCo on random chains, n = 2..8.
#include <catch2/catch.hpp>

#include "bench/peers/mujoco_chain.h"
#include "runtime/model/numeric_model.h"
#include "tests/support/random_arm.h"

using namespace underact;
using namespace underact::peers;
using namespace underact::testing;

TEST_CASE("M and b match MuJoCo's mj_fullM and qfrc_bias on random chains, n = 2..8",
          "[model][mujoco]") {
  RandomArm rnd(11);
  int compared = 0;
  for (int n = 2; n <= 8; ++n) {
    for (int spec = 0; spec < 5; ++spec) {
      const Params p = rnd.params(n);
      MujocoChain mj(p);
      REQUIRE(mj.model()->nv == n);
      NumericData d(n);
      Eigen::MatrixXd M(n, n);
      Eigen::VectorXd b(n);
      for (int k = 0; k < 20; ++k) {
        const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
        mj.evaluate(q, qd);
        mass_matrix(p, d, q, M);
        bias(p, d, q, qd, b);
        const Eigen::MatrixXd Mmj = mj.mass_matrix();
        const Eigen::VectorXd bmj = mj.bias();
        INFO("n = " << n << ", spec " << spec << ", state " << k);
        CHECK((M - Mmj).cwiseAbs().maxCoeff() <= 1e-10 * Mmj.cwiseAbs().maxCoeff());
        CHECK((b - bmj).cwiseAbs().maxCoeff() <= 1e-10 * (1.0 + bmj.cwiseAbs().maxCoeff()));
        ++compared;
      }
    }
  }
  CHECK(compared == 700);
}
