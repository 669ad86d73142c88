// The watchdog on the simulated clock and by hand: a healthy run ends in a shutdown at end_time;
// a stalled module trips Fault::stall naming its task; a joint state that stops being published
// trips stale_encoder; a stop signal trips Fault::signal with its number; once tripped it
// re-asserts the safe command every cycle and the first fault stays.
#include "runtime/rt/watchdog_module.h"

#include <array>
#include <atomic>
#include <catch2/catch.hpp>
#include <memory>
#include <string>

#include "runtime/rt/encoder_module.h"
#include "runtime/rt/executive.h"
#include "tests/support/fake_hardware.h"

using namespace underact::rt;

namespace {

/// A module that does nothing but complete its cycles.
struct Idle final : Module {
  explicit Idle(const char* n) : name_(n) {}
  const char* name() const noexcept override { return name_; }
  void cycle(double) noexcept override {}
  const char* name_;
};

/// Publishes "joint_state" every cycle before `silent_from` (and keeps cycling after it).
struct JointStateSource final : Module {
  explicit JointStateSource(StateTable& table)
      : out(table.declare(EncoderModule::kJointState, 4)) {}
  const char* name() const noexcept override { return "encoder"; }
  void cycle(double t) noexcept override {
    if (t < silent_from) out.write(t, x.data());
  }
  StateTable::Writer out;
  std::array<double, 4> x{};
  double silent_from = 1e300;
};

constexpr double kFast = 5e-4, kSlow = 1e-3;  // periods, s

/// Encoder, arm and actuator tasks, all monitored, and the watchdog, on a fake two-link arm.
struct WatchdogRig {
  explicit WatchdogRig(WatchdogConfig config) : encoder(table) {
    tasks = {exec.add(encoder, kFast, 0), exec.add(arm, kSlow, 0), exec.add(actuator, kFast, 0)};
    watchdog = std::make_unique<WatchdogModule>(exec, std::vector<int>(tasks.begin(), tasks.end()),
                                                gate, table, stop, config);
    exec.add(*watchdog, kSlow, 0);
  }
  /// Runs the simulated clock until the gate trips (or `until`).
  void run(double until) {
    exec.run(ClockMode::simulated, [&](double t) { return !gate.tripped() && t < until; });
  }

  underact::testing::FakeHardware hw{2, 1, 1};
  SafetyGate gate{hw};
  StateTable table;
  std::atomic<int> stop{0};
  JointStateSource encoder;
  Idle arm{"arm"}, actuator{"actuator"};
  Executive exec;
  std::array<int, 3> tasks{};
  std::unique_ptr<WatchdogModule> watchdog;
};

WatchdogConfig config(double timeout, double stale, double end_time) {
  WatchdogConfig c;
  c.timeout = timeout;
  c.stale = stale;
  c.end_time = end_time;
  return c;
}

}  // namespace

TEST_CASE("a healthy run is shut down at end_time", "[rt][watchdog]") {
  WatchdogRig rig(config(0.05, 0.05, 0.3));
  rig.run(1.0);
  CHECK(rig.gate.fault() == Fault::shutdown);
  CHECK(rig.gate.at() >= 0.3 - 1e-12);
  CHECK(rig.gate.at() <= 0.3 + kSlow + 1e-12);  // the first watchdog cycle at or after it
  CHECK(rig.hw.last_is_safe());
}

TEST_CASE("a module without a completed cycle for the timeout trips a stall naming it",
          "[rt][watchdog]") {
  const double timeout = 0.05, at = 0.1;
  for (int k = 0; k < 3; ++k) {
    WatchdogRig rig(config(timeout, 0.5, 1e300));
    const int task = rig.tasks[k];
    rig.exec.inject_stall(task, at, 1.0);
    rig.run(1.0);
    const std::string name = rig.exec.timing()[task].name;
    INFO(name);
    REQUIRE(rig.gate.tripped());
    CHECK(rig.gate.fault() == Fault::stall);
    CHECK(rig.gate.detail() == task);
    CHECK(rig.exec.timing()[rig.gate.detail()].name == std::string(k == 0   ? "encoder"
                                                                   : k == 1 ? "arm"
                                                                            : "actuator"));
    // Its last heartbeat is its last release before `at`: not before the timeout has passed.
    const double period = rig.exec.period(task);
    CHECK(rig.gate.at() >= at - period + timeout - 1e-12);
    CHECK(rig.gate.at() <= at + timeout + kSlow + 1e-12);
    CHECK(rig.hw.last_is_safe());
  }
}

TEST_CASE("a joint state older than `stale` trips stale_encoder", "[rt][watchdog]") {
  const double stale = 0.02, silent_from = 0.2;
  WatchdogRig rig(config(0.05, stale, 1e300));
  rig.encoder.silent_from = silent_from;  // the module still cycles: only its data age
  rig.run(1.0);
  REQUIRE(rig.gate.tripped());
  CHECK(rig.gate.fault() == Fault::stale_encoder);
  CHECK(rig.gate.at() >= silent_from - kFast + stale - 1e-12);
  CHECK(rig.gate.at() <= silent_from + stale + kSlow + 1e-12);
}

TEST_CASE(
    "a stop signal trips Fault::signal with its number, once tripped the watchdog holds "
    "the safe state",
    "[rt][watchdog]") {
  WatchdogRig rig(config(0.05, 0.05, 1e300));
  rig.encoder.cycle(0.01);  // fresh data; the heartbeats (0) are within the timeout
  rig.watchdog->cycle(0.01);
  CHECK(!rig.gate.tripped());
  rig.stop = 15;
  rig.watchdog->cycle(0.02);
  CHECK(rig.gate.fault() == Fault::signal);
  CHECK(rig.gate.detail() == 15);
  CHECK(rig.gate.at() == 0.02);
  for (int k = 0; k < 3; ++k) {
    const std::size_t writes = rig.hw.amplifiers.size();
    rig.hw.amplifiers.back() = {99};  // as if something else wrote meanwhile
    rig.watchdog->cycle(0.03 + 0.01 * k);
    CHECK(rig.hw.amplifiers.size() == writes + 1);
    CHECK(rig.hw.last_is_safe());
  }
  CHECK(rig.gate.fault() == Fault::signal);
  CHECK(rig.gate.at() == 0.02);
}

TEST_CASE("end_time trips a shutdown at, not before, that instant", "[rt][watchdog]") {
  WatchdogRig rig(config(0.05, 0.05, 0.04));
  rig.encoder.cycle(0.039);
  rig.watchdog->cycle(0.039);
  CHECK(!rig.gate.tripped());
  rig.encoder.cycle(0.04);
  rig.watchdog->cycle(0.04);
  CHECK(rig.gate.fault() == Fault::shutdown);
  CHECK(rig.gate.detail() == 0);
}
