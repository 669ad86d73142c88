// The LQR controller (runtime/control/lqr_controller.h) on the Table 1 arm upright, its passive
// second joint free: a stabilising gain of the discrete linearisation, the equilibrium torque at
// the set-point, a step that allocates nothing, and the refusal of a set-point where gravity
// pulls the passive joint.
#include "runtime/control/lqr_controller.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "runtime/model/linearization.h"
#include "tests/support/control_fixtures.h"
#include "tests/support/heap_counter.h"

using namespace underact;
using namespace underact::control;
using underact::testing::HeapCounter;
using underact::testing::kDt;
using underact::testing::robot_spec;
using underact::testing::spec_model;

namespace {
const Eigen::VectorXd kUpright = Eigen::Vector2d(1.5707963267948966, 0.0);
}

TEST_CASE("LQR upright: a stabilising gain, the equilibrium's torque, no allocation") {
  const description::RobotSpec spec = robot_spec("uarm2");
  LqrWeights w;
  w.q = Eigen::Vector2d(100, 100);
  LqrController c(spec_model(spec), kUpright, w, kDt);
  CHECK(c.design().K.rows() == 1);
  CHECK(c.design().K.cols() == 4);
  CHECK(c.design().closed_loop_radius < 1);
  CHECK(c.design().residual < 1e-10);
  // Upright both links are vertical: gravity pulls no joint, so tau* = 0 and tau = 0 there.
  CHECK(std::abs(c.equilibrium_torque()[0]) < 1e-12);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  c.step(0.0, kUpright, zero, kDt);
  CHECK(std::abs(c.tau()[0]) < 1e-12);
  CHECK(std::isnan(c.surface()[0]));
  CHECK(c.brakes() == std::vector<char>{0});
  // The second link leaning +5 deg: the law swings the first one the same way, under it (the
  // pendubot's non-minimum-phase catch), a torque of the sign of K's second column.
  const Eigen::VectorXd leaning = kUpright + Eigen::Vector2d(0.0, 5 * 3.14159265358979 / 180);
  HeapCounter heap;
  c.step(0.001, leaning, zero, kDt);
  CHECK(heap.calls() == 0);
  CHECK(c.tau()[0] == Approx(-c.design().K(0, 1) * leaning[1]).epsilon(1e-12));
  CHECK(c.error()[1] == Approx(-leaning[1]));
}

TEST_CASE("LQR: a set-point where gravity pulls the passive joint, and bad weights, are refused") {
  const description::RobotSpec spec = robot_spec("uarm2");
  try {
    LqrController(spec_model(spec), Eigen::Vector2d(0.0, 0.0), {}, kDt);  // horizontal
    FAIL("no error");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("passive joint 2") != std::string::npos);
  }
  LqrWeights bad;
  bad.tau = Eigen::VectorXd::Zero(1);
  CHECK_THROWS_AS(LqrController(spec_model(spec), kUpright, bad, kDt), std::invalid_argument);
  bad.tau = Eigen::VectorXd::Ones(2);
  CHECK_THROWS_AS(LqrController(spec_model(spec), kUpright, bad, kDt), std::invalid_argument);
}
