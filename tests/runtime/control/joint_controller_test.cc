// The joint-space controller (§4.2): its errors are q^d - q, its torque is eq. (20) at the outer
// law's required acceleration of q_c while a passive joint is free (the plant's forward dynamics
// then gives q_c that acceleration), and eq. (21) at the braked law's acceleration of q_a once
// every passive joint is inside the braking thresholds; the braked law starts afresh; the wrap
// after braking takes the short way round.
#include "runtime/control/joint_controller.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "description/units.h"
#include "tests/support/control_fixtures.h"
#include "tests/support/random_arm.h"

using namespace underact;
using namespace underact::control;
using namespace underact::testing;

namespace {

using underact::testing::kDt;
constexpr double kAmplitude = 0.4;  // rad

/// q~, q~dot and the references' accelerations of all n joints at t.
struct JointErrors {
  Eigen::VectorXd e, e_dot, acc, value;
};
JointErrors joint_errors(const std::vector<Reference>& refs, double t, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& qd) {
  const int n = static_cast<int>(q.size());
  JointErrors r{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    const ReferenceSample d = refs[i].evaluate(t);
    r.value[i] = d.value;
    r.e[i] = d.value - q[i];
    r.e_dot[i] = d.rate - qd[i];
    r.acc[i] = d.acceleration;
  }
  return r;
}

/// tau_a (spec order of q_a) placed into the generalised force on all n joints.
Eigen::VectorXd full_torque(const model::Partition& part, const Eigen::VectorXd& tau_a) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(part.n);
  for (int k = 0; k < part.r(); ++k) tau[part.actuated[k]] = tau_a[k];
  return tau;
}

double rel_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / (1.0 + b.norm());
}

}  // namespace

TEST_CASE("a free passive joint: eq. (20) at the VSC's required acceleration of q_c",
          "[control][joint]") {
  const TestRobot robot(GENERATE(as<std::string>(), "uarm2", "arm3"));
  INFO(robot.spec.name);
  const model::Partition& part = robot.partition();
  const int n = robot.n, r = robot.r;
  RandomArm rnd(20);
  const VscGains gains = vsc_gains(r, 12.0, 25.0, 0.1);
  JointController c(spec_model(robot.spec), moving_references(n, kAmplitude),
                    std::make_unique<VscLaw>(gains),
                    std::make_unique<VscLaw>(vsc_gains(r, 8.0, 20.0, 0.2)), {});
  CHECK(!c.cartesian());
  VscLaw law(gains);
  for (int trial = 0; trial < 20; ++trial) {
    const double t = 0.137 * trial;
    const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
    c.step(t, q, qd, kDt);
    const JointErrors d = joint_errors(moving_references(n, kAmplitude), t, q, qd);
    CHECK((c.error() - d.e).norm() < 1e-15);  // q~ = q^d - q
    CHECK((c.reference() - d.value).norm() < 1e-15);
    // eq. (18), (19) on q_c, then (20).
    const Eigen::VectorXd ec = gather(d.e, part.controlled),
                          ec_dot = gather(d.e_dot, part.controlled);
    Eigen::VectorXd xdd(r), s(r), tau(r);
    law.required_acceleration(ec, ec_dot, gather(d.acc, part.controlled), kDt, xdd, s);
    REQUIRE(robot.model->joint_torque(q, qd, xdd, tau) == 0);
    CHECK(rel_diff(c.surface(), gains.gamma * ec + ec_dot) < 1e-14);
    CHECK(rel_diff(c.tau(), tau) < 1e-12);
    CHECK(c.status() == 0);
    // The plant under tau gives q_c the required acceleration.
    Eigen::VectorXd qdd(n);
    robot.model->forward_dynamics(q, qd, full_torque(part, c.tau()), qdd);
    CHECK(rel_diff(gather(qdd, part.controlled), xdd) < 1e-9);
    CHECK(!c.in_braked_stage());
    for (char b : c.brakes()) CHECK(b == 0);
  }
  CHECK(c.singular_steps() == 0);
}

TEST_CASE("the braking sequence switches to eq. (21) inside the thresholds and stays there",
          "[control][joint][brake]") {
  const TestRobot robot(GENERATE(as<std::string>(), "uarm2", "arm3"));
  INFO(robot.spec.name);
  const model::Partition& part = robot.partition();
  const int n = robot.n, r = robot.r;
  RandomArm rnd(21);
  REQUIRE(part.p() == 1);
  const int jp = part.passive[0];
  const BrakeThresholds th{0.0015, 0.001};
  const VscGains braked = vsc_gains(r, 8.0, 20.0, 0.2);
  const Eigen::VectorXd q_ref = rnd.angles(n);
  JointController c(spec_model(robot.spec), setpoints(q_ref),
                    std::make_unique<VscLaw>(vsc_gains(r, 12.0, 25.0, 0.1)),
                    std::make_unique<VscLaw>(braked), th);
  Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
  Eigen::VectorXd tau(r), xdd(r), s(r);

  // Just outside the position threshold, at rest: still eq. (20).
  q[jp] = q_ref[jp] - 1.1 * th.position;
  qd[jp] = 0.0;
  c.step(0.5, q, qd, kDt);
  CHECK(!c.in_braked_stage());
  CHECK(c.brakes()[0] == 0);
  CHECK(std::isnan(c.braking().brake_time(0)));
  // At the set-point but too fast: still eq. (20).
  q[jp] = q_ref[jp] - 0.5 * th.position;
  qd[jp] = 1.1 * th.velocity;
  c.step(0.6, q, qd, kDt);
  CHECK(!c.in_braked_stage());

  // Inside both thresholds: braked, and eq. (21) on q_a with the braked law.
  qd[jp] = 0.5 * th.velocity;
  for (double t : {0.7, 0.8}) {
    c.step(t, q, qd, kDt);
    CHECK(c.in_braked_stage());
    CHECK(c.brakes()[0] == 1);
    CHECK(c.braking().brake_time(0) == 0.7);
    const JointErrors d = joint_errors(setpoints(q_ref), t, q, qd);
    const Eigen::VectorXd ea = gather(d.e, part.actuated), ea_dot = gather(d.e_dot, part.actuated);
    VscLaw(braked).required_acceleration(ea, ea_dot, gather(d.acc, part.actuated), kDt, xdd, s);
    REQUIRE(robot.model->braked_torque(q, qd, xdd, tau) == 0);
    CHECK(rel_diff(c.surface(), braked.gamma * ea + ea_dot) < 1e-14);  // s_a after (21)
    CHECK(rel_diff(c.tau(), tau) < 1e-12);
    // The braked arm under tau gives q_a the required acceleration.
    Eigen::VectorXd qa_dd(r), hold(1);
    robot.model->braked_forward_dynamics(q, qd, full_torque(part, c.tau()), qa_dd, hold);
    CHECK(rel_diff(qa_dd, xdd) < 1e-9);
    q[jp] += 0.2;  // a braked joint stays braked, whatever its error
  }
}

TEST_CASE("the braked law starts afresh when eq. (21) takes over", "[control][joint][pid]") {
  const TestRobot robot("uarm2");
  const PidGains gains = pid_gains(1, 9.0, 6.0, 2.0);
  auto braked = std::make_unique<PidLaw>(gains);
  PidLaw* braked_law = braked.get();
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(1);
  Eigen::VectorXd xdd(1), s(1), tau(1);
  braked_law->required_acceleration(one, one, one, 1.0, xdd, s);  // an integral to forget
  REQUIRE(braked_law->integral()[0] == 1.0);
  const Eigen::Vector2d q_ref(0.4, -0.3);
  JointController c(spec_model(robot.spec), setpoints(q_ref), std::make_unique<PidLaw>(gains),
                    std::move(braked), {});
  const Eigen::Vector2d q(0.1, -0.3), qd(0.2, 0.0);  // q2 at its set-point, at rest
  c.step(0.0, q, qd, kDt);
  REQUIRE(c.in_braked_stage());
  CHECK(braked_law->integral()[0] == Approx(0.3 * kDt));  // one period of q~_1 = 0.3
  PidLaw fresh(gains);
  fresh.required_acceleration(Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Constant(1, -0.2),
                              Eigen::VectorXd::Zero(1), kDt, xdd, s);
  REQUIRE(robot.model->braked_torque(q, qd, xdd, tau) == 0);
  CHECK(c.tau()[0] == Approx(tau[0]).epsilon(1e-12));
  CHECK(std::isnan(c.surface()[0]));  // the PID has no surface
}

TEST_CASE("a PID outer law integrates the error of q_c step by step", "[control][joint][pid]") {
  const TestRobot robot("arm3");
  const model::Partition& part = robot.partition();
  const PidGains gains = pid_gains(2, 16.0, 8.0, 4.0);
  JointController c(spec_model(robot.spec), moving_references(3, kAmplitude),
                    std::make_unique<PidLaw>(gains), std::make_unique<PidLaw>(gains), {});
  PidLaw law(gains);
  RandomArm rnd(22);
  Eigen::VectorXd xdd(2), s(2), tau(2);
  for (int k = 0; k < 10; ++k) {
    const double t = k * kDt;
    const Eigen::VectorXd q = rnd.angles(3), qd = rnd.velocities(3);
    c.step(t, q, qd, kDt);
    const JointErrors d = joint_errors(moving_references(3, kAmplitude), t, q, qd);
    law.required_acceleration(gather(d.e, part.controlled), gather(d.e_dot, part.controlled),
                              gather(d.acc, part.controlled), kDt, xdd, s);
    REQUIRE(robot.model->joint_torque(q, qd, xdd, tau) == 0);
    CHECK(rel_diff(c.tau(), tau) < 1e-12);
    CHECK(std::isnan(c.surface()[0]));
  }
  CHECK(law.integral().norm() > 0.0);
}

TEST_CASE("with wrap_after_brake the active errors of eq. (21) take the short way round",
          "[control][joint][brake]") {
  const description::RobotSpec spec = robot_spec("uarm2");
  const Eigen::Vector2d q_ref(kPi - 0.1, 0.0);
  const Eigen::Vector2d q(-kPi + 0.1, 0.0), qd(0.0, 0.0);  // q1 0.2 rad away, the short way
  for (ErrorWrap wrap : {ErrorWrap::none, ErrorWrap::every_step, ErrorWrap::once}) {
    JointController c(spec_model(spec), setpoints(q_ref),
                      std::make_unique<VscLaw>(vsc_gains(1, 12.0, 25.0, 0.1)),
                      std::make_unique<VscLaw>(vsc_gains(1, 12.0, 25.0, 0.1)), {}, wrap);
    c.step(0.0, q, qd, kDt);
    REQUIRE(c.in_braked_stage());
    const bool wrapped = wrap != ErrorWrap::none;
    CHECK(c.error()[0] == Approx(wrapped ? -0.2 : 2.0 * kPi - 0.2).epsilon(1e-12));
    CHECK(c.error()[1] == 0.0);
    // q1 then moves 3 rad up, so the wrapped error passes -pi: every_step wraps it again (a jump
    // of 2 pi), once keeps the 2 pi taken off at the switch (continuous: -3.2).
    const Eigen::Vector2d q_later(-kPi + 3.1, 0.0);
    c.step(kDt, q_later, qd, kDt);
    const double plain = q_ref[0] - q_later[0];  // 2 pi - 3.2
    const double expected = wrap == ErrorWrap::none         ? plain
                            : wrap == ErrorWrap::every_step ? std::remainder(plain, 2.0 * kPi)
                                                            : plain - 2.0 * kPi;
    CHECK(c.error()[0] == Approx(expected).epsilon(1e-12));
    if (wrap == ErrorWrap::once) CHECK(c.error()[0] == Approx(-3.2).epsilon(1e-12));
    if (wrap == ErrorWrap::every_step)
      CHECK(c.error()[0] == Approx(2.0 * kPi - 3.2).epsilon(1e-12));
  }
  // Before the brake, the error is the paper's q~ = q^d - q, not wrapped.
  JointController free(spec_model(spec), setpoints(Eigen::Vector2d(kPi - 0.1, 1.0)),
                       std::make_unique<VscLaw>(vsc_gains(1, 12.0, 25.0, 0.1)),
                       std::make_unique<VscLaw>(vsc_gains(1, 12.0, 25.0, 0.1)), {},
                       ErrorWrap::every_step);
  free.step(0.0, q, qd, kDt);
  CHECK(!free.in_braked_stage());
  CHECK(free.error()[0] == Approx(2.0 * kPi - 0.2).epsilon(1e-12));
}

TEST_CASE("the joint controller rejects references or laws of the wrong size", "[control][joint]") {
  const description::RobotSpec spec = robot_spec("arm3");
  auto law = [](int r) { return std::make_unique<VscLaw>(vsc_gains(r, 1.0, 1.0, 0.1)); };
  CHECK_THROWS_WITH(
      JointController(spec_model(spec), moving_references(2, kAmplitude), law(2), law(2), {}),
      "JointController: one reference per joint is needed");
  CHECK_THROWS_WITH(
      JointController(spec_model(spec), moving_references(3, kAmplitude), law(1), law(2), {}),
      "JointController: the outer laws must have size r");
  CHECK_THROWS_WITH(
      JointController(spec_model(spec), moving_references(3, kAmplitude), law(2), law(3), {}),
      "JointController: the outer laws must have size r");
}
