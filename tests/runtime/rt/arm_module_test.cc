// The arm module on the two-link U-ARM, its cycles driven by hand: before a fault it writes the
// joint controller's torque (eq. (20), then (21)), brakes and surface to "arm_command" and logs
// them under its columns; a non-finite measurement or a joint outside its position or velocity
// limit trips the gate with the right fault and joint, after which it commands zero torque and
// every brake; for brake_settle after the brake it holds eq. (20)'s last torque; its metrics.
// With the trajectory tracker of an exciting run it writes the tracker's torque and never a brake.
#include "runtime/rt/arm_module.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "tests/support/control_fixtures.h"
#include "tests/support/fake_hardware.h"

using namespace underact;
using namespace underact::rt;
using namespace underact::testing;

namespace {

constexpr double kPeriod = 1e-3, kTolerance = 1e-3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Eigen::Vector2d kSetpoint(0.5, 0.3);  // q1, q2 (passive)

std::unique_ptr<control::JointController> uarm_controller() {
  return std::make_unique<control::JointController>(
      spec_model(robot_spec("uarm2")), setpoints(kSetpoint),
      std::make_unique<control::VscLaw>(vsc_gains(1, 12.0, 25.0, 0.1)),
      std::make_unique<control::VscLaw>(vsc_gains(1, 8.0, 20.0, 0.2)), control::BrakeThresholds{});
}

SafetyLimits limits() {
  return {Eigen::Vector2d(-3.0, -3.0), Eigen::Vector2d(3.0, 3.0), Eigen::Vector2d(5.0, 5.0)};
}

/// The arm module and the variables of the modules around it.
struct ArmRig {
  explicit ArmRig(double brake_settle = 0.0)
      : arm(uarm_controller(), gate, table, limits(), log, kPeriod, kTolerance, brake_settle) {
    connect();
  }
  /// With the trajectory tracker.
  explicit ArmRig(std::unique_ptr<control::TrajectoryController> tracker)
      : arm(std::move(tracker), gate, table, limits(), log, kPeriod, kTolerance) {
    connect();
  }
  void connect() {
    arm.connect(table);
    command = table.reader(ArmModule::kArmCommand);
  }
  /// One arm cycle at t on the measurement (q, qd) and the applied torque of the actuator.
  void cycle(double t, const Eigen::Vector2d& q, const Eigen::Vector2d& qd, double applied = 0.0) {
    const double x[4] = {q[0], q[1], qd[0], qd[1]};
    joint_state.write(t, x);
    const double out[2] = {applied, 0.0};
    actuator_output.write(t, out);
    arm.cycle(t);
  }
  /// "arm_command": tau_1, brake_2, s_1.
  std::vector<double> commanded() const {
    double c[3];
    command.read(c);
    return {c[0], c[1], c[2]};
  }

  FakeHardware hw{2, 1, 1};
  SafetyGate gate{hw};
  StateTable table;
  StateTable::Writer joint_state = table.declare("joint_state", 4);
  StateTable::Writer actuator_output = table.declare("actuator_output", 2);
  LogRing log{64};
  ArmModule arm;
  StateTable::Reader command;
};

}  // namespace

TEST_CASE("before a fault the arm writes and logs the controller's eq. (20) torque", "[rt][arm]") {
  ArmRig rig;
  auto twin = uarm_controller();
  const Eigen::Vector2d q(0.1, -0.4), qd(0.2, 0.3);
  rig.cycle(0.25, q, qd, 1.25);
  twin->step(0.25, q, qd, kPeriod);
  REQUIRE(!twin->in_braked_stage());
  CHECK(rig.commanded() == std::vector<double>{twin->tau()[0], 0.0, twin->surface()[0]});
  CHECK(!rig.gate.tripped());

  const std::vector<std::string> columns = rig.arm.log_columns({"q1", "q2"});
  CHECK(columns == std::vector<std::string>{"t", "q1", "q2", "qdot_q1", "qdot_q2", "tau_q1",
                                            "applied_q1", "s1", "brake_q2", "safe"});
  LogRecord rec;
  REQUIRE(rig.log.pop(rec));
  REQUIRE(rec.count == static_cast<int>(columns.size()));
  const std::vector<double> want{
      0.25, q[0], q[1], qd[0], qd[1], twin->tau()[0], 1.25, twin->surface()[0], 0.0, 0.0};
  CHECK(std::vector<double>(rec.value, rec.value + rec.count) == want);
}

TEST_CASE("with the trajectory tracker the arm writes its torque and keeps the brake released",
          "[rt][arm]") {
  auto tracker = [] {
    return std::make_unique<control::TrajectoryController>(
        spec_model(robot_spec("uarm2")), moving_references(1, 0.3), pid_gains(1, 400, 40, 0));
  };
  ArmRig rig(tracker());
  CHECK(rig.arm.joint_controller() == nullptr);
  auto twin = tracker();
  for (int k = 0; k < 5; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector2d q(0.1 + 0.01 * k, -0.4 + 0.05 * k), qd(0.2, 0.3);
    rig.cycle(t, q, qd);
    twin->step(t, q, qd, kPeriod);
    const std::vector<double> c = rig.commanded();
    CHECK(c[0] == twin->tau()[0]);
    CHECK(c[1] == 0.0);  // brake released
    CHECK(!rig.arm.in_braked_stage());
  }
  CHECK(!rig.gate.tripped());
  CHECK(std::isnan(rig.arm.metrics().run.brake_times()[0]));
}

TEST_CASE("the guards trip the gate with the fault and the joint, then zero torque, every brake",
          "[rt][arm][safety]") {
  struct Case {
    const char* what;
    Eigen::Vector2d q, qd;
    Fault fault;
    int detail;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const Case cases[] = {
      {"NaN angle", {kNaN, 0.0}, {0.0, 0.0}, Fault::non_finite, 0},
      {"infinite rate", {0.0, 0.0}, {0.0, inf}, Fault::non_finite, 0},
      {"q2 above", {0.0, 3.01}, {0.0, 0.0}, Fault::position_limit, 1},
      {"q1 below", {-3.01, 0.0}, {0.0, 0.0}, Fault::position_limit, 0},
      {"qdot1", {0.0, 0.0}, {-5.01, 0.0}, Fault::velocity_limit, 0},
      {"qdot2", {0.0, 0.0}, {0.0, 5.01}, Fault::velocity_limit, 1},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    ArmRig rig;
    rig.cycle(0.5, c.q, c.qd);
    REQUIRE(rig.gate.tripped());
    CHECK(rig.gate.fault() == c.fault);
    CHECK(rig.gate.detail() == c.detail);
    CHECK(rig.gate.at() == 0.5);
    CHECK(rig.hw.last_is_safe());
    // Tripped: zero torque and the brake, also on a good measurement afterwards.
    for (double t : {0.5, 0.501}) {
      if (t > 0.5) rig.cycle(t, Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d::Zero());
      const std::vector<double> cmd = rig.commanded();
      CHECK(cmd[0] == 0.0);
      CHECK(cmd[1] == 1.0);
      CHECK(std::isnan(cmd[2]));
      LogRecord rec;
      REQUIRE(rig.log.pop(rec));
      CHECK(rec.value[rec.count - 1] == 1.0);  // safe
    }
    CHECK(rig.arm.metrics().cycles == 0);  // the controller never ran
  }
}

TEST_CASE("a joint exactly at its limits is within them", "[rt][arm][safety]") {
  ArmRig rig;
  rig.cycle(0.0, Eigen::Vector2d(3.0, -3.0), Eigen::Vector2d(5.0, -5.0));
  CHECK(!rig.gate.tripped());
  CHECK(rig.arm.metrics().cycles == 1);
}

TEST_CASE("for brake_settle after the brake the arm holds eq. (20)'s last torque",
          "[rt][arm][brake]") {
  const double settle = 0.005, braked_at = 0.001;
  const Eigen::Vector2d qd(0.2, 0.0);
  for (double brake_settle : {settle, 0.0}) {
    INFO("brake_settle " << brake_settle);
    ArmRig rig(brake_settle);
    rig.cycle(0.0, Eigen::Vector2d(0.1, 0.2), qd);  // q2 0.1 rad off: eq. (20)
    const double tau20 = rig.commanded()[0];
    REQUIRE(tau20 == rig.arm.controller().tau()[0]);
    const Eigen::Vector2d at_rest(0.1, kSetpoint[1]);  // q2 at its set-point, at rest: braked
    std::vector<double> times{braked_at, braked_at + settle - 0.5 * kPeriod,
                              braked_at + settle + 0.5 * kPeriod};
    for (double t : times) {
      INFO("t = " << t);
      rig.cycle(t, at_rest, qd);
      REQUIRE(rig.arm.in_braked_stage());
      const double tau21 = rig.arm.controller().tau()[0];
      REQUIRE(tau21 != tau20);
      const bool held = t - braked_at < brake_settle;
      CHECK(rig.commanded()[0] == (held ? tau20 : tau21));
      CHECK(rig.commanded()[1] == 1.0);
    }
    // Metrics: every cycle ran the controller; the brake instant; the last error.
    const ArmMetrics& m = rig.arm.metrics();
    CHECK(m.cycles == 4);
    CHECK(m.last_t == times.back());
    REQUIRE(m.run.brake_times().size() == 1);
    CHECK(m.run.brake_times()[0] == braked_at);
    CHECK(m.final_error == rig.arm.controller().error());
    CHECK(m.final_error[0] == kSetpoint[0] - 0.1);
    CHECK(!m.run.settled(m.last_t));  // q1 is still 0.4 rad off
  }
}

TEST_CASE("the arm module rejects limits of the wrong size", "[rt][arm]") {
  FakeHardware hw(2, 1, 1);
  SafetyGate gate(hw);
  StateTable table;
  LogRing log(4);
  SafetyLimits bad = limits();
  bad.velocity.resize(1);
  CHECK_THROWS_WITH(ArmModule(uarm_controller(), gate, table, bad, log, kPeriod, kTolerance),
                    "arm: the safety limits need n values each");
}
