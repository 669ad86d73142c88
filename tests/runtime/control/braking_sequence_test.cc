// The braking sequence: each passive joint braked at its set-point at rest, once and for good,
// with the instant it was braked.
#include "runtime/control/braking_sequence.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace underact::control;

TEST_CASE("the braking sequence brakes at the thresholds and remembers the instant",
          "[control][brake]") {
  BrakingSequence b({1, 2}, {0.0015, 0.001});
  Eigen::Vector3d e(0.5, 0.001, 0.01), qd(1.0, 0.002, 0.0);
  b.update(0.1, e, qd);
  CHECK(!b.braked(0));  // velocity too large
  CHECK(!b.braked(1));  // error too large
  qd[1] = 0.0009;
  b.update(0.2, e, qd);
  CHECK(b.braked(0));
  CHECK(b.brake_time(0) == 0.2);
  CHECK(!b.all_braked());
  e[2] = -0.0014;
  qd[1] = 5.0;  // once braked, stays braked
  b.update(0.3, e, qd);
  CHECK(b.braked(0));
  CHECK(b.brake_time(0) == 0.2);
  CHECK(b.all_braked());
  CHECK(b.brake_time(1) == 0.3);
  CHECK(BrakingSequence({}, {}).all_braked());
}

TEST_CASE("the braking sequence's states, thresholds and untouched joints", "[control][brake]") {
  BrakingSequence b({0}, {0.01, 0.02});
  CHECK(b.size() == 1);
  CHECK(b.thresholds().position == 0.01);
  CHECK(b.thresholds().velocity == 0.02);
  CHECK(std::isnan(b.brake_time(0)));
  CHECK(b.states() == std::vector<char>{0});
  // Only the passive joints' errors count: joint 1 (not passive) far off does not stop it.
  b.update(0.5, Eigen::Vector2d(-0.009, 3.0), Eigen::Vector2d(0.019, 9.0));
  CHECK(b.states() == std::vector<char>{1});
  CHECK(b.brake_time(0) == 0.5);
  // The thresholds are strict: at exactly |q~| = position a joint is not yet braked.
  BrakingSequence at({0}, {0.01, 0.02});
  at.update(0.1, Eigen::VectorXd::Constant(1, 0.01), Eigen::VectorXd::Zero(1));
  CHECK_FALSE(at.braked(0));
}
