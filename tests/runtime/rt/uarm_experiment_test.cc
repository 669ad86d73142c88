// The U-ARM controller end to end against the virtual U-ARM: EJ1-EJ3 reach the set-point with
// the brake applied (simulated clock: deterministic; and EJ1 on real threads), the watchdog
// trips on an injected stall and leaves the arm braked with zero torque, an exciting run (the
// trajectory tracker) plays with the brake released until the end, and no module's cycle
// allocates, with either controller.
#include "runtime/rt/uarm_experiment.h"

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "runtime/rt/experiment_config.h"
#include "tests/support/heap_counter.h"
#include "tests/support/run_command.h"

using namespace underact::rt;

namespace {

const std::string kExperiments = UNDERACT_SOURCE_DIR "/experiments/";

struct NullLog {
  std::FILE* f = std::fopen("/dev/null", "w");
  ~NullLog() { std::fclose(f); }
};

ExperimentResult run(const std::string& name, ClockMode clock, double duration = 0.0) {
  const ExperimentConfig cfg = load_experiment(kExperiments + name + ".yaml");
  NullLog log;
  ExperimentOptions o;
  o.clock = clock;
  o.duration = duration;
  return run_experiment(cfg, o, log.f);
}

void check_reached(const ExperimentResult& r) {
  INFO(r.summary.scenario << " final errors " << r.summary.final_error_deg.transpose() << " true "
                          << r.true_final_error_deg.transpose());
  CHECK(r.summary.converged);
  CHECK(r.fault == Fault::shutdown);
  REQUIRE(r.summary.brake_times_s.size() == 1);
  CHECK(std::isfinite(r.summary.brake_times_s[0]));
  CHECK(r.brake_engaged_s[0] >= r.summary.brake_times_s[0]);  // the brake's delay
  CHECK(r.summary.final_error_deg.cwiseAbs().maxCoeff() < 0.5);
  CHECK(r.true_final_error_deg.cwiseAbs().maxCoeff() < 0.5);
  CHECK(r.safe_state);
  CHECK(r.final_brakes[0] == 1.0);
  CHECK(r.log_dropped == 0);
}

// An exciting run of the U-ARM under gravity: q1 on one harmonic (0.5 Hz, 60 deg/s about
// 20 deg), q2 free; 2 s. Its experiment file in a fresh folder, the scenario beside it.
std::string exciting_experiment() {
  const std::string dir = underact::testing::temp_dir();
  underact::testing::write_file(dir + "/excite.yaml", "robot: " UNDERACT_SOURCE_DIR
                                                      "/robots/uarm2.yaml\n"
                                                      "duration_s: 2.0\n"
                                                      "initial_deg: [20, 0]\n"
                                                      "initial_velocity_deg_s: [60, 0]\n"
                                                      "tolerance: {angle_deg: 1.0}\n"
                                                      "controller:\n"
                                                      "  type: trajectory\n"
                                                      "  reference:\n"
                                                      "    - fourier:\n"
                                                      "        base_frequency_hz: 0.5\n"
                                                      "        offset: 20\n"
                                                      "        a: [60]\n"
                                                      "        b: [0]\n"
                                                      "  gains: {kp: 400, kd: 40, ki: 0}\n");
  underact::testing::write_file(dir + "/excite-rt.yaml",
                                "scenario: excite.yaml\n"
                                "safety: {position_limit_deg: [[-180, 180], [-360, 360]]}\n");
  return dir + "/excite-rt.yaml";
}

// Drives the modules by hand from 0 to `end` in steps of 0.1 ms (the plant at 10 kHz, the
// encoder and actuator at 2 kHz, the arm at 1 kHz), calling `after` after each step; the
// heap calls of the cycles. Not the watchdog: the executive's heartbeats do not beat here.
template <class After>
std::size_t drive_by_hand(UarmRig& rig, double end, After after) {
  std::size_t calls = 0;
  for (int k = 0; k * 1e-4 <= end + 1e-9; ++k) {
    const double t = k * 1e-4;
    underact::testing::HeapCounter heap;
    rig.hardware().advance(t);
    if (k % 5 == 0) rig.encoder().cycle(t);
    if (k % 10 == 0) rig.arm().cycle(t);
    if (k % 5 == 0) rig.actuator().cycle(t);
    calls += heap.calls();
    after();
  }
  return calls;
}

// The watchdog at t, its heartbeats at 0: a stall, the gate latches; then the arm, actuator and
// plant in the safe state. The heap calls.
std::size_t trip_by_hand(UarmRig& rig, double t) {
  underact::testing::HeapCounter heap;
  rig.watchdog().cycle(t);
  rig.arm().cycle(t);
  rig.actuator().cycle(t);
  rig.hardware().advance(t);
  return heap.calls();
}

}  // namespace

TEST_CASE("an exciting run plays on the simulated clock with the brake released to its end",
          "[rt][experiment]") {
  const ExperimentConfig cfg = load_experiment(exciting_experiment());
  NullLog log;
  ExperimentOptions o;
  o.clock = ClockMode::simulated;
  const ExperimentResult r = run_experiment(cfg, o, log.f);
  INFO(r.summary.diagnosis << " final errors " << r.summary.final_error_deg.transpose());
  CHECK(r.summary.controller == "trajectory");
  CHECK(r.fault == Fault::shutdown);
  CHECK(r.summary.converged);  // q1 tracked within 1 deg to the end, no brake needed
  REQUIRE(r.summary.brake_times_s.size() == 1);
  CHECK(std::isnan(r.summary.brake_times_s[0]));  // never commanded by the controller
  // The brake held only once the safe state (the end of the controlled phase) engaged it.
  CHECK(r.brake_engaged_s[0] >= r.safe_at_s);
  CHECK(r.safe_at_s == Approx(2.0).margin(0.002));
  CHECK(r.safe_state);
  CHECK(std::abs(r.summary.final_error_deg[0]) < 1.0);
  CHECK(r.summary.driving_joint_turns.size() == 1);
  CHECK(r.log_dropped == 0);
  CHECK(r.log_rows > 1900);
}

TEST_CASE("EJ1-EJ3 on the simulated clock reach the set-point with the brake applied",
          "[rt][experiment]") {
  for (const char* name : {"EJ1", "EJ2", "EJ3"}) {
    const ExperimentResult r = run(name, ClockMode::simulated);
    check_reached(r);
    CHECK(r.summary.brake_times_s[0] > 0.3);  // q2 had to be brought from its initial angle first
    CHECK(r.summary.max_abs_torque[0] <= 5.0 + 1e-9);
  }
}

TEST_CASE("EJ1 on real threads reaches the set-point with the brake applied", "[rt][experiment]") {
  const ExperimentResult r = run("EJ1", ClockMode::real, 5.0);
  check_reached(r);
  CHECK(r.clock == "real");
  for (const TaskTiming& t : r.timing) {
    CHECK(t.cycles > 0);
    CHECK(t.jitter_p50_us <= t.jitter_max_us + 1.0);
  }
}

TEST_CASE("the watchdog trips on a stalled encoder: zero torque, every brake on",
          "[rt][experiment][safety]") {
  ExperimentConfig cfg = load_experiment(kExperiments + "EJ1.yaml");
  cfg.stall_task = "encoder";
  cfg.stall_at = 0.5;  // mid-swing, the passive joint free and the torque non-zero
  cfg.stall_for = 1.0;
  for (ClockMode clock : {ClockMode::simulated, ClockMode::real}) {
    NullLog log;
    const ExperimentResult r = run_experiment(cfg, {clock, 2.0, nullptr}, log.f);
    INFO(r.clock << ": " << fault_name(r.fault) << " " << r.fault_detail << " at " << r.safe_at_s);
    CHECK((r.fault == Fault::stall || r.fault == Fault::stale_encoder));
    CHECK(r.safe_at_s > 0.5);
    CHECK(r.safe_at_s < 0.5 + 0.5);  // the stall lasts 1 s: caught well before its end
    CHECK(r.safe_state);
    CHECK(r.final_torque[0] == 0.0);
    CHECK(r.final_brakes[0] == 1.0);
    CHECK(!r.summary.converged);
    CHECK(std::isnan(r.summary.brake_times_s[0]));  // the sequence had not braked: the watchdog did
  }
}

TEST_CASE("real clock: a drill stalling the arm for an hour ends when the watchdog trips",
          "[rt][experiment][safety]") {
  // The stalled thread used to sleep out its whole window while the run waited to join it.
  ExperimentConfig cfg = load_experiment(kExperiments + "EJ1.yaml");
  cfg.stall_task = "arm";
  cfg.stall_at = 0.3;
  cfg.stall_for = kMaxExperimentDuration;
  NullLog log;
  const ExperimentResult r = run_experiment(cfg, {ClockMode::real, 60.0, nullptr}, log.f);
  CHECK(r.fault == Fault::stall);
  CHECK(r.fault_detail == "module 'arm' stalled");
  CHECK(r.safe_at_s > 0.3);
  CHECK(r.safe_state);
  CHECK(r.final_torque[0] == 0.0);
  CHECK(r.final_brakes[0] == 1.0);
}

TEST_CASE("a joint beyond its position limit latches the safe state", "[rt][experiment][safety]") {
  ExperimentConfig cfg = load_experiment(kExperiments + "EJ1.yaml");
  cfg.limits.upper[0] = 0.01;  // q1 starts at 0 and swings: it crosses this quickly
  cfg.limits.lower[0] = -0.2;
  NullLog log;
  const ExperimentResult r = run_experiment(cfg, {ClockMode::simulated, 2.0, nullptr}, log.f);
  CHECK(r.fault == Fault::position_limit);
  CHECK(r.fault_detail == "joint q1 beyond its position limit");
  CHECK(r.safe_state);
}

TEST_CASE("no module's cycle allocates", "[rt][experiment][heap]") {
  const ExperimentConfig cfg = load_experiment(kExperiments + "EJ2.yaml");
  NullLog log;
  std::atomic<int> stop{0};
  UarmRig rig(cfg, 2.0, log.f, stop);
  // The watchdog, early (no heartbeat is old yet) and once the gate is latched below.
  std::size_t calls = 0;
  {
    underact::testing::HeapCounter heap;
    rig.watchdog().cycle(0.001);
    calls += heap.calls();
  }
  CHECK(!rig.gate().tripped());
  // A second and a half: the swing, the brake, eq. (21).
  long braked_cycles = 0;
  calls += drive_by_hand(rig, 1.5, [&] { braked_cycles += rig.arm().in_braked_stage(); });
  CHECK(braked_cycles > 0);  // both stages of the law ran
  CHECK(!rig.gate().tripped());
  calls += trip_by_hand(rig, 1.6);
  CHECK(rig.gate().tripped());
  CHECK(calls == 0);
}

TEST_CASE("no module's cycle allocates in an exciting run", "[rt][experiment][heap]") {
  const ExperimentConfig cfg = load_experiment(exciting_experiment());
  NullLog log;
  std::atomic<int> stop{0};
  UarmRig rig(cfg, 2.0, log.f, stop);
  REQUIRE(rig.arm().joint_controller() == nullptr);  // the trajectory tracker
  // A second of the run, the swing of the free joint included, then the safe state.
  double q2_lo = 0.0, q2_hi = 0.0;
  bool released = true;
  std::size_t calls = drive_by_hand(rig, 1.0, [&] {
    const underact::hw::VirtualArmState s = rig.hardware().state();
    q2_lo = std::min(q2_lo, s.q[1]);
    q2_hi = std::max(q2_hi, s.q[1]);
    released = released && s.brakes[0] == 0.0;
  });
  CHECK(released);             // the brake released throughout
  CHECK(q2_hi - q2_lo > 0.1);  // the free joint swung by coupling
  CHECK(!rig.gate().tripped());
  calls += trip_by_hand(rig, 1.1);
  CHECK(rig.gate().tripped());
  CHECK(calls == 0);
}
