// The Cartesian controller (§4.3): its error is x_a^d - x_a of the tip (checked against the
// closed-form kinematics of the two-link arm), its rate uses xdot = J qdot (eq. (7)), its torque
// is eq. (12) at the outer law's required acceleration (23) (24), which the plant then gives
// x_a; there are no brakes; a robot without a Cartesian law or mismatched sizes are rejected.
#include "runtime/control/cartesian_controller.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "tests/support/control_fixtures.h"
#include "tests/support/random_arm.h"

using namespace underact;
using namespace underact::control;
using namespace underact::testing;

namespace {

/// Moving references of r task coordinates (m, or rad for phi).
std::vector<Reference> task_references(int r) { return moving_references(r, 0.05); }

}  // namespace

TEST_CASE("the task error is x_a^d - x_a of the tip, the torque eq. (12) at the VSC's (24)",
          "[control][cartesian]") {
  const TestRobot robot(GENERATE(as<std::string>(), "uarm2", "arm3"));
  INFO(robot.spec.name);
  const model::Partition& part = robot.partition();
  const int n = robot.n, r = robot.r;
  RandomArm rnd(30);
  const VscGains gains = vsc_gains(r, 50.0, 100.0, 0.1);
  CartesianController c(spec_model(robot.spec), task_references(r),
                        std::make_unique<VscLaw>(gains));
  CHECK(c.cartesian());
  REQUIRE(c.brakes().size() == static_cast<std::size_t>(part.p()));
  VscLaw law(gains);
  for (int trial = 0; trial < 20; ++trial) {
    const double t = 0.071 * trial;
    // Away from the singular stretched and folded poses.
    Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
    for (int i = 1; i < n; ++i) q[i] = (rnd.integer(0, 1) ? 1.0 : -1.0) * rnd.uniform(0.3, 2.8);
    c.step(t, q, qd, kDt);
    Eigen::VectorXd x(3), xd(3), xdd_bias(3);
    Eigen::MatrixXd J(3, n);
    robot.model->tip(q, x);
    robot.model->jacobian(q, J);
    xd = J * qd;  // eq. (7)
    Eigen::VectorXd e(r), e_dot(r), acc(r), ref(r);
    for (int k = 0; k < r; ++k) {
      const ReferenceSample d = task_references(r)[k].evaluate(t);
      ref[k] = d.value;
      e[k] = d.value - x[part.cartesian[k]];
      e_dot[k] = d.rate - xd[part.cartesian[k]];
      acc[k] = d.acceleration;
    }
    CHECK((c.error() - e).norm() < 1e-14);
    CHECK((c.reference() - ref).norm() < 1e-15);
    Eigen::VectorXd xdd(r), s(r), tau(r);
    law.required_acceleration(e, e_dot, acc, kDt, xdd, s);
    CHECK((c.surface() - (gains.gamma * e + e_dot)).norm() < 1e-12);  // eq. (23)
    REQUIRE(robot.model->cartesian_torque(q, qd, xdd, tau) == 0);
    CHECK((c.tau() - tau).norm() < 1e-12 * (1.0 + tau.norm()));
    CHECK(c.status() == 0);
    // The plant under tau: x_a = J qdd + Jdot qdot has the required acceleration.
    Eigen::VectorXd tau_full = Eigen::VectorXd::Zero(n), qdd(n);
    for (int k = 0; k < r; ++k) tau_full[part.actuated[k]] = c.tau()[k];
    robot.model->forward_dynamics(q, qd, tau_full, qdd);
    robot.model->jacobian_dot_qd(q, qd, xdd_bias);
    const Eigen::VectorXd x_dd = J * qdd + xdd_bias;
    CHECK((gather(x_dd, part.cartesian) - xdd).norm() < 1e-8 * (1.0 + xdd.norm()));
    for (char b : c.brakes()) CHECK(b == 0);
  }
}

TEST_CASE("the two-link tip the controller measures is the closed form", "[control][cartesian]") {
  const description::RobotSpec spec = robot_spec("uarm2");
  const double l1 = spec.joints[0].link.length, l2 = spec.joints[1].link.length;
  CartesianController c(spec_model(spec), {Reference::constant(0.25)},
                        std::make_unique<VscLaw>(vsc_gains(1, 50.0, 100.0, 0.1)));
  REQUIRE(spec.cartesian == std::vector<int>{description::kTaskX});
  const Eigen::Vector2d q(0.7, -1.1), qd(0.4, -0.9);
  c.step(0.0, q, qd, kDt);
  const double x = l1 * std::cos(q[0]) + l2 * std::cos(q[0] + q[1]);
  const double x_dot = -l1 * std::sin(q[0]) * qd[0] - l2 * std::sin(q[0] + q[1]) * (qd[0] + qd[1]);
  CHECK(c.error()[0] == Approx(0.25 - x).epsilon(1e-14));
  // s = Gamma x~ + x~dot with x~dot = -xdot (a constant reference).
  CHECK(c.surface()[0] == Approx(50.0 * (0.25 - x) - x_dot).epsilon(1e-12));
}

TEST_CASE("the Cartesian controller rejects mismatched sizes and robots without its law",
          "[control][cartesian]") {
  const description::RobotSpec arm3 = robot_spec("arm3");
  auto law = [](int r) { return std::make_unique<VscLaw>(vsc_gains(r, 1.0, 1.0, 0.1)); };
  const char* sizes = "CartesianController: r references and a law of size r needed";
  CHECK_THROWS_WITH(CartesianController(spec_model(arm3), task_references(1), law(2)), sizes);
  CHECK_THROWS_WITH(CartesianController(spec_model(arm3), task_references(2), law(1)), sizes);
  const description::RobotSpec chain4 =
      description::load_robot_spec(UNDERACT_SOURCE_DIR "/tests/specs/tchain4.yaml");
  REQUIRE(!chain4.has_cartesian());
  CHECK_THROWS_WITH(CartesianController(spec_model(chain4), task_references(2), law(2)),
                    "CartesianController: this robot has no Cartesian law");
}
