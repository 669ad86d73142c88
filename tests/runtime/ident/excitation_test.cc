// Exciting runs (runtime/ident/excitation.h) on the Table 1 arm: the optimised series is
// within its limits, better conditioned than its random starts, the same for the same seed,
// and the passive joint's simulated motion is the arm's under the collocated torque.
#include "runtime/ident/excitation.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "runtime/control/references.h"
#include "tests/support/control_fixtures.h"

using namespace underact;
using namespace underact::ident;
using namespace underact::control;
using underact::testing::robot_spec;
using underact::testing::spec_model;

namespace {
ExcitationOptions uarm2_options() {
  ExcitationOptions o;
  o.duration = 5.0;
  o.harmonics = 3;
  o.base_hz = 0.2;
  o.restarts = 2;
  o.iterations = 60;
  o.offset = Eigen::VectorXd::Zero(1);
  o.passive_initial = Eigen::VectorXd::Zero(1);
  o.lower = Eigen::Vector2d(-1.5, -std::numeric_limits<double>::infinity());
  o.upper = Eigen::Vector2d(1.5, std::numeric_limits<double>::infinity());
  o.speed = Eigen::Vector2d(2.0, 6.0);
  o.torque = Eigen::VectorXd::Constant(1, 5.0);
  o.viscous = o.coulomb = Eigen::VectorXd::Zero(2);
  return o;
}
}  // namespace

TEST_CASE("an optimised exciting run is within its limits and better conditioned than its start",
          "[control][excitation]") {
  const description::RobotSpec spec = robot_spec("uarm2");
  std::unique_ptr<model::ArmModel> model = spec_model(spec);
  ExcitationOptions o = uarm2_options();
  const Excitation e = optimise_excitation(*model, o);
  REQUIRE(e.feasible());
  CHECK(e.peak_speed[0] <= 2.0);
  CHECK(e.peak_speed[1] <= 6.0);
  CHECK(e.peak_torque[0] <= 5.0);
  CHECK(e.min_q[0] >= -1.5);
  CHECK(e.max_q[0] <= 1.5);
  CHECK(e.condition >= 1.0);
  CHECK(std::isfinite(e.condition));
  // No optimisation (0 iterations): the best of the random starts alone.
  ExcitationOptions none = o;
  none.iterations = 0;
  const Excitation start = optimise_excitation(*model, none);
  CHECK(e.condition < start.condition);
  // Deterministic: the same seed, the same run; evaluating its coefficients again, the same
  // condition number.
  const Excitation again = optimise_excitation(*model, o);
  CHECK(again.condition == e.condition);
  CHECK(again.a == e.a);
  CHECK(evaluate_excitation(*model, e.a, e.b, o).condition == e.condition);
  // The initial state is the series' at t = 0, the passive joint at rest at its start.
  const Reference r = Reference::fourier(0.0, o.base_hz, e.a.data(), e.b.data(), 3);
  CHECK(e.q0[0] == Approx(r.evaluate(0.0).value).margin(1e-14));
  CHECK(e.qd0[0] == Approx(r.evaluate(0.0).rate).margin(1e-14));
  CHECK(e.q0[1] == 0.0);
  CHECK(e.qd0[1] == 0.0);
}

TEST_CASE("an exciting run that exceeds a limit is reported, and bad options are refused",
          "[control][excitation]") {
  const description::RobotSpec spec = robot_spec("uarm2");
  std::unique_ptr<model::ArmModel> model = spec_model(spec);
  ExcitationOptions o = uarm2_options();
  o.speed[1] = 20.0;  // the free link swings (about 6.5 rad/s below)
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(1, 3), b = Eigen::MatrixXd::Zero(1, 3);
  a(0, 0) = 3.0;  // peak rate 3 rad/s against the limit 2
  const Excitation fast = evaluate_excitation(*model, a, b, o);
  CHECK(fast.peak_speed[0] == Approx(3.0).epsilon(1e-3));
  CHECK(fast.violation == Approx(0.5).epsilon(1e-3));
  CHECK(fast.violated_joint == 0);
  CHECK(fast.violated == Excitation::Limit::speed);
  CHECK(!fast.feasible());
  a(0, 0) = 0.5;  // within every limit
  const Excitation slow = evaluate_excitation(*model, a, b, o);
  INFO("peak speeds " << slow.peak_speed.transpose() << ", torque " << slow.peak_torque
                      << ", q1 in [" << slow.min_q[0] << ", " << slow.max_q[0] << "]");
  CHECK(slow.feasible());
  CHECK(slow.peak_speed[0] == Approx(0.5).epsilon(1e-3));
  o.speed[1] = 6.0;  // now the passive joint is too fast: 6.52 / 6 - 1
  const Excitation swinging = evaluate_excitation(*model, a, b, o);
  CHECK(swinging.violation == Approx(slow.peak_speed[1] / 6.0 - 1.0).epsilon(1e-9));
  CHECK(swinging.violated_joint == 1);
  CHECK(slow.violated_joint == -1);
  CHECK(slow.violated == Excitation::Limit::none);
  ExcitationOptions bad = o;
  bad.harmonics = 0;
  CHECK_THROWS_AS(optimise_excitation(*model, bad), std::invalid_argument);
  bad = o;
  bad.torque.resize(2);
  CHECK_THROWS_AS(optimise_excitation(*model, bad), std::invalid_argument);
}
