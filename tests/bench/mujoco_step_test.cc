// The MuJoCo step peer against classical RK4 on the numeric model's forward dynamics.
#include "bench/peers/mujoco_step.h"

#include <catch2/catch.hpp>

#include "runtime/model/numeric_model.h"
#include "tests/support/random_arm.h"

using namespace underact;
using namespace underact::peers;
using namespace underact::testing;

namespace {

/// One classical RK4 step of (q, qd)' = (qd, M^-1 (tau - b)) with tau held.
void rk4_step(const model::Params& p, model::NumericData& d, double h, const Eigen::VectorXd& tau,
              Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  const Eigen::VectorXd v1 = qd, a1 = forward_dynamics(p, d, q, v1, tau);
  const Eigen::VectorXd v2 = qd + h / 2 * a1, a2 = forward_dynamics(p, d, q + h / 2 * v1, v2, tau);
  const Eigen::VectorXd v3 = qd + h / 2 * a2, a3 = forward_dynamics(p, d, q + h / 2 * v2, v3, tau);
  const Eigen::VectorXd v4 = qd + h * a3, a4 = forward_dynamics(p, d, q + h * v3, v4, tau);
  q += h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
  qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
}

}  // namespace

TEST_CASE("MujocoStep is one classical RK4 step of the chain's dynamics, n = 2..8",
          "[bench][mujoco]") {
  RandomArm rnd(31);
  const double dt = 0.005;  // large enough that explicit Euler would be off by ~1e-5
  int compared = 0;
  for (int n = 2; n <= 8; ++n) {
    for (int chain = 0; chain < 3; ++chain) {
      const model::Params p = rnd.params(n);
      MujocoStep mj(p, dt);
      REQUIRE(mj.dof() == n);
      REQUIRE(mj.dt() == dt);
      model::NumericData d(n);
      for (int k = 0; k < 5; ++k) {
        Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
        const Eigen::VectorXd tau = rnd.vector(n, 2.0);
        mj.set_state(q, qd);
        mj.step(tau);
        rk4_step(p, d, dt, tau, q, qd);
        INFO("n = " << n << ", chain " << chain << ", state " << k);
        CHECK((mj.q() - q).cwiseAbs().maxCoeff() <= 1e-10 * (1.0 + q.cwiseAbs().maxCoeff()));
        CHECK((mj.qd() - qd).cwiseAbs().maxCoeff() <= 1e-10 * (1.0 + qd.cwiseAbs().maxCoeff()));
        ++compared;
      }
    }
  }
  CHECK(compared == 105);
}
