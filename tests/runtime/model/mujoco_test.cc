// The numeric reference model against MuJoCo on random chains, n = 2..8, with the paper's and
// the general geometry, and the axis sign as a mirror.
#include <catch2/catch.hpp>

#include "bench/peers/mujoco_chain.h"
#include "runtime/model/numeric_model.h"
#include "tests/support/random_arm.h"

using namespace underact;
using namespace underact::peers;
using namespace underact::testing;

namespace {

// The largest relative differences of M and b from MuJoCo's over `sets` random arms per n =
// 2..n_max, 20 states each (general: with the general geometry).
struct Differences {
  double M = 0.0, b = 0.0;
  int compared = 0;
};
Differences against_mujoco(RandomArm& rnd, int n_max, int sets, bool general) {
  Differences worst;
  for (int n = 2; n <= n_max; ++n) {
    for (int set = 0; set < sets; ++set) {
      const model::Params p = general ? rnd.general_params(n) : rnd.params(n);
      MujocoChain mj(p);
      REQUIRE(mj.model()->nv == n);
      model::NumericData d(n);
      Eigen::MatrixXd M(n, n);
      Eigen::VectorXd b(n);
      for (int k = 0; k < 20; ++k) {
        const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
        mj.evaluate(q, qd);
        mass_matrix(p, d, q, M);
        bias(p, d, q, qd, b);
        const Eigen::MatrixXd Mmj = mj.mass_matrix();
        const Eigen::VectorXd bmj = mj.bias();
        worst.M = std::max(worst.M, (M - Mmj).cwiseAbs().maxCoeff() / Mmj.cwiseAbs().maxCoeff());
        worst.b =
            std::max(worst.b, (b - bmj).cwiseAbs().maxCoeff() / (1.0 + bmj.cwiseAbs().maxCoeff()));
        ++worst.compared;
      }
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("M and b match MuJoCo's mj_fullM and qfrc_bias on random chains, n = 2..8",
          "[model][mujoco]") {
  RandomArm rnd(11);
  const Differences worst = against_mujoco(rnd, 8, 5, false);
  INFO("max relative difference: M " << worst.M << ", b " << worst.b);
  CHECK(worst.M <= 1e-10);
  CHECK(worst.b <= 1e-10);
  CHECK(worst.compared == 700);
}

TEST_CASE(
    "M and b match MuJoCo's with the general geometry: axis signs, zero offsets, across "
    "offsets of the next joint and the COM, n = 2..6",
    "[model][mujoco]") {
  RandomArm rnd(12);
  const Differences worst = against_mujoco(rnd, 6, 4, true);
  INFO("max relative difference: M " << worst.M << ", b " << worst.b);
  CHECK(worst.M <= 1e-10);
  CHECK(worst.b <= 1e-10);
  CHECK(worst.compared == 400);
}

TEST_CASE(
    "a joint with axis -1 is the arm with that axis +1 and q_k, tau_k of the other sign: "
    "M = S M' S, b = S b' (numeric model and MuJoCo)",
    "[model][mujoco]") {
  RandomArm rnd(13);
  for (int n = 2; n <= 5; ++n) {
    for (int k = 0; k < n; ++k) {
      model::Params p = rnd.general_params(n);
      p.axis.setOnes();
      model::Params flipped = p;
      flipped.axis[k] = -1.0;
      Eigen::VectorXd S = Eigen::VectorXd::Ones(n);
      S[k] = -1.0;
      MujocoChain mj(flipped);
      model::NumericData d(n);
      Eigen::MatrixXd M(n, n), Mf(n, n);
      Eigen::VectorXd b(n), bf(n);
      for (int s = 0; s < 10; ++s) {
        const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
        // The flipped arm at (q, qd) is the original at (S q, S qd).
        mass_matrix(flipped, d, q, Mf);
        bias(flipped, d, q, qd, bf);
        const Eigen::VectorXd Sq = S.cwiseProduct(q), Sqd = S.cwiseProduct(qd);
        mass_matrix(p, d, Sq, M);
        bias(p, d, Sq, Sqd, b);
        const Eigen::MatrixXd SMS = S.asDiagonal() * M * S.asDiagonal();
        INFO("n = " << n << ", joint " << k << ", state " << s);
        CHECK((Mf - SMS).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + M.cwiseAbs().maxCoeff()));
        CHECK((bf - S.cwiseProduct(b)).cwiseAbs().maxCoeff() <=
              1e-12 * (1.0 + b.cwiseAbs().maxCoeff()));
        // MuJoCo's hinge about -z agrees.
        mj.evaluate(q, qd);
        CHECK((mj.mass_matrix() - SMS).cwiseAbs().maxCoeff() <=
              1e-10 * (1.0 + M.cwiseAbs().maxCoeff()));
        CHECK((mj.bias() - S.cwiseProduct(b)).cwiseAbs().maxCoeff() <=
              1e-10 * (1.0 + b.cwiseAbs().maxCoeff()));
      }
    }
  }
}
