// The outer laws: the VSC's surface and required acceleration (18)/(19)/(22)-(24) as read, the
// PID's, its gain scale, and the braking sequence.
#include <catch2/catch.hpp>

#include <cmath>

#include "runtime/control/braking_sequence.h"
#include "runtime/control/pid.h"
#include "runtime/control/vsc.h"

using namespace underact::control;

TEST_CASE("saturation of the boundary layer", "[control][vsc]") {
  CHECK(saturate(0.3) == 0.3);
  CHECK(saturate(-0.99) == -0.99);
  CHECK(saturate(4.0) == 1.0);
  CHECK(saturate(-1e9) == -1.0);
}

TEST_CASE("VSC surface and required acceleration, inside and outside the layer", "[control][vsc]") {
  Eigen::Matrix2d G, P;
  G << 3, 0.1, 0, 10;
  P << 100, 0, 5, 90;
  VscLaw law({G, P, Eigen::Vector2d(0.1, 0.2)});
  const Eigen::Vector2d e(0.02, -0.5), ed(0.01, 0.3), acc(1.0, -2.0);
  Eigen::VectorXd xdd(2), s(2);
  law.required_acceleration(e, ed, acc, 1e-3, xdd, s);
  const Eigen::Vector2d s_ref = G * e + ed;  // eq. (18)
  CHECK((s - s_ref).norm() < 1e-15);
  // s = (0.02, -4.7): the first is inside its layer (0.02 / 0.1), the second saturates to -1.
  CHECK(s[0] == Approx(0.02));
  const Eigen::Vector2d sat(0.2, -1.0);
  const Eigen::Vector2d want = G * ed + acc + P * sat;  // eq. (19) as read
  CHECK((xdd - want).norm() < 1e-13);
  CHECK_THROWS_AS(VscLaw({G, P, Eigen::Vector2d(0.1, 0.0)}), std::invalid_argument);
}

TEST_CASE("PID required acceleration, integral and gain scale", "[control][pid]") {
  PidGains g{Eigen::MatrixXd::Constant(1, 1, 3.0), Eigen::MatrixXd::Constant(1, 1, 3.0),
             Eigen::MatrixXd::Constant(1, 1, 1.0)};
  const PidGains k = g.scaled(2.0);
  CHECK(k.kp(0, 0) == 12.0);
  CHECK(k.kd(0, 0) == 6.0);
  CHECK(k.ki(0, 0) == 8.0);
  // (s + 2)^3 = s^3 + 6 s^2 + 12 s + 8: every pole of the base family (at -1) moves to -2.
  PidLaw law(k);
  Eigen::VectorXd xdd(1), s(1);
  const Eigen::VectorXd e = Eigen::VectorXd::Constant(1, 0.5), ed = Eigen::VectorXd::Constant(1, -0.1),
                        acc = Eigen::VectorXd::Constant(1, 0.25);
  law.required_acceleration(e, ed, acc, 0.01, xdd, s);
  law.required_acceleration(e, ed, acc, 0.01, xdd, s);
  CHECK(law.integral()[0] == Approx(0.01));
  CHECK(xdd[0] == Approx(0.25 + 6.0 * -0.1 + 12.0 * 0.5 + 8.0 * 0.01));
  CHECK(std::isnan(s[0]));
  law.reset();
  CHECK(law.integral()[0] == 0.0);
}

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
