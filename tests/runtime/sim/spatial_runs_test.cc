// Whole runs on spatial arms: the shipped failed-joint scenarios (F1: the 7-DoF iiwa's failed
// elbow brought to its set-point through the coupling and braked; F1-PID beside it; F2: tip
// tracking on the small spatial arm with its passive joint free) on both backends (the generated
// one alone under the sanitizers), the joint limits that stop a run, and a spatial control step
// that allocates nothing.
#include <catch2/catch.hpp>
#include <cmath>

#include "description/units.h"
#include "runtime/sim/simulation.h"
#include "tests/support/heap_counter.h"
#include "tests/support/run_backends.h"
#include "tests/support/run_command.h"

using namespace underact::sim;
using underact::model::Backend;

namespace {
using underact::testing::kScenarios;

Scenario scenario(const char* name, model::Backend backend) {
  Scenario sc = load_scenario(kScenarios + name + ".yaml");
  sc.backend = backend;
  return sc;
}
}  // namespace

TEST_CASE("F1: the failed elbow of the iiwa is brought to its set-point, braked, then the rest",
          "[sim][run][spatial]") {
  // Both backends in the normal build, the generated kernels alone under the sanitizers (the
  // numeric model runs some 60 times slower there: tests/support/run_backends.h).
  RunSummary by[2];
  int k = 0;
  for (model::Backend backend : underact::testing::whole_run_backends()) {
    const Scenario sc = scenario("F1", backend);
    Simulation sim(sc);
    sim.run();
    const RunSummary s = sim.summary();
    INFO(s.backend << ": brake " << s.brake_times_s[0] << ", errors "
                   << s.final_error_deg.transpose() << ", " << s.diagnosis);
    CHECK(s.backend == (backend == model::Backend::generated ? "generated" : "numeric"));
    REQUIRE(s.brake_times_s.size() == 1);
    CHECK(s.brake_times_s[0] > 0.5);
    CHECK(s.brake_times_s[0] < 5.0);
    CHECK(s.converged);
    CHECK(s.final_error_deg.cwiseAbs().maxCoeff() < 0.1);
    CHECK(s.singular_steps == 0);
    CHECK_FALSE(s.joint_limit.reached());
    for (int i = 0; i < s.max_abs_torque.size(); ++i)
      CHECK(s.max_abs_torque[i] <= sc.torque_limit[i]);
    // The braked elbow did not move after the brake.
    const TrajectoryLog& log = sim.trajectory();
    const int q4 = log.column("lbr_iiwa_joint_4"), b = log.column("brake_lbr_iiwa_joint_4");
    REQUIRE(q4 >= 0);
    REQUIRE(b >= 0);
    double at_brake = std::nan("");
    for (int r = 0; r < log.count; ++r)
      if (log.rows(r, b) != 0.0) {
        if (std::isnan(at_brake)) at_brake = log.rows(r, q4);
        REQUIRE(log.rows(r, q4) == at_brake);
      }
    by[k++] = s;
  }
  // The generated kernels and the numeric model give the same run.
  if (k == 2) {
    CHECK(by[0].brake_times_s[0] == by[1].brake_times_s[0]);
    CHECK((by[0].final_error_deg - by[1].final_error_deg).cwiseAbs().maxCoeff() < 1e-6);
  }
}

TEST_CASE("F1-PID: the PID at F1's peak torque leaves the elbow outside the brake window",
          "[sim][run][spatial]") {
  // The paper's comparison (§5) on the iiwa: the PID saturated at the VSC's peak torque, at the
  // smallest gain scale that reaches it. Under delta = 1.3 its error on the failed elbow never
  // gets inside the brake window, so the arm is never braked (docs/scenario.md).
  // The gain search runs F1-PID some 20 times: under ASan the numeric model's runs take minutes,
  // so the sanitizer builds check the generated backend only (the normal build checks both).
  for (model::Backend backend : underact::testing::whole_run_backends()) {
    Simulation vsc(scenario("F1", backend));
    vsc.run();
    const auto pid = run_scenario(scenario("F1-PID", backend));
    const RunSummary s = pid->summary();
    INFO(s.backend << ": " << s.diagnosis);
    CHECK(s.matched_peak_torque == Approx(vsc.summary().peak_torque()).epsilon(1e-12));
    CHECK(s.peak_torque() <= s.matched_peak_torque * (1 + 1e-12));
    CHECK(s.gain_scale > 1.0);
    CHECK_FALSE(s.converged);
    CHECK(std::isnan(s.brake_times_s[0]));
    REQUIRE(s.brake_window_reached.size() == 1);
    CHECK_FALSE(s.brake_window_reached[0]);
    CHECK(s.diagnosis.find("passive joint lbr_iiwa_joint_4 never inside the brake window") !=
          std::string::npos);
  }
}

TEST_CASE("the Cartesian PID on a spatial arm: F2's tip under the PID of Arai et al.",
          "[sim][run][spatial]") {
  // F2 with the Cartesian PID (eq. (12) with xdd^r = xdd^d + K_d e_dot + K_p e + K_i int e) at
  // a fixed gain scale: every controller type runs on a spatial arm.
  std::string text = underact::testing::read_file(kScenarios + "F2.yaml");
  const std::string vsc_gains = "  type: cartesian_vsc";
  text.replace(text.find(vsc_gains), vsc_gains.size(), "  type: cartesian_pid");
  const std::string gains = "  gains: {gamma: 20, P: 50, eps: 0.1}";
  REQUIRE(text.find(gains) != std::string::npos);
  text.replace(text.find(gains), gains.size(), "  gains: {kp: 3, kd: 3, ki: 1}\n  gain_scale: 20");
  Scenario sc = parse_scenario(text, kScenarios + "F2-PID.yaml");
  // The numeric model in the normal build, the generated kernels under the sanitizers.
  sc.backend = underact::testing::whole_run_backends().back();
  Simulation sim(sc);
  sim.run();
  const RunSummary s = sim.summary();
  INFO(s.diagnosis << " max " << s.max_task_error_m);
  CHECK(s.controller == "cartesian_pid");
  CHECK(s.gain_scale == 20.0);
  CHECK(s.singular_steps == 0);
  CHECK(s.max_task_error_m < 0.01);  // it tracks, if less closely than the VSC
}

TEST_CASE("F2: the small spatial arm's tip tracks its reference with the passive pitch free",
          "[sim][run][spatial]") {
  RunSummary by[2];
  int k = 0;
  for (model::Backend backend : underact::testing::whole_run_backends()) {  // as F1's
    const Scenario sc = scenario("F2", backend);
    REQUIRE(sc.controller.cartesian());
    Simulation sim(sc);
    sim.run();
    const RunSummary s = sim.summary();
    INFO(s.backend << ": final " << s.final_task_error_m.transpose() << ", max "
                   << s.max_task_error_m << ", " << s.diagnosis);
    CHECK(s.converged);
    CHECK(s.final_task_error_m.cwiseAbs().maxCoeff() < sc.task_tolerance);
    CHECK(s.singular_steps == 0);
    // The tip's columns are x, y, z; the references those of x_a.
    const TrajectoryLog& log = sim.trajectory();
    CHECK(log.column("z") >= 0);
    CHECK(log.column("ref_z") >= 0);
    CHECK(log.column("phi") < 0);
    by[k++] = s;
  }
  if (k == 2)
    CHECK((by[0].final_task_error_m - by[1].final_task_error_m).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("a joint past its limit stops the run and says which, when and where",
          "[sim][run][spatial]") {
  // The numeric model in the normal build, the generated kernels under the sanitizers.
  Scenario sc = scenario("F1", underact::testing::whole_run_backends().back());
  // The driving joint 2 swings from 90 to 110 deg and back: a limit of 100 deg stops it.
  sc.robot.joints[1].limits = std::array<double, 2>{-1.0, 100.0 * underact::kRadPerDeg};
  Simulation sim(sc);
  sim.run();
  const RunSummary s = sim.summary();
  INFO(s.diagnosis);
  REQUIRE(s.joint_limit.reached());
  CHECK(s.joint_limit.joint == "lbr_iiwa_joint_2");
  CHECK_FALSE(s.joint_limit.prismatic);
  CHECK(s.joint_limit.limit == Approx(100.0));
  CHECK(s.joint_limit.position > 100.0);
  CHECK(s.joint_limit.position < 100.5);  // found at the first control instant past it
  CHECK(s.joint_limit.time_s == Approx(s.duration_s));
  CHECK(s.duration_s < sc.duration);
  CHECK_FALSE(s.converged);
  CHECK(s.diagnosis.rfind("joint lbr_iiwa_joint_2 passed its limit 100 deg at t = ", 0) == 0);
  const underact::io::Json j = to_json(s);
  CHECK(j["joint_limit"]["joint"] == "lbr_iiwa_joint_2");
  CHECK(j["joint_limit"]["unit"] == "deg");
  // joint_limits: ignore runs through.
  sc.stop_at_joint_limits = false;
  Simulation through(sc);
  through.run();
  CHECK_FALSE(through.summary().joint_limit.reached());
  CHECK(through.summary().converged);
}

TEST_CASE("a spatial control step and simulation step allocate nothing", "[sim][alloc][spatial]") {
  for (const char* name : {"F1", "F2"})
    for (model::Backend backend : {model::Backend::generated, model::Backend::numeric}) {
      Scenario sc = scenario(name, backend);
      sc.duration = 0.3;
      Simulation sim(sc);
      sim.reset();
      underact::testing::HeapCounter heap;
      while (!sim.done()) sim.step();
      sim.finish();
      const std::size_t calls = heap.calls();
      INFO(name << " " << sim.summary().backend);
      CHECK(calls == 0);
    }
}

TEST_CASE("the tip's whole pose as x_a: position and roll, pitch, yaw tracked together",
          "[sim][run][spatial]") {
  // A fully actuated 6R arm: x tracks a 2 cm sine and yaw a 10 deg one while y, z, roll and
  // pitch hold; the orientation's error is the error quaternion's vector part, its rate the
  // tip's angular velocity (runtime/control/orientation.h).
  Scenario sc = load_scenario(UNDERACT_SOURCE_DIR "/tests/specs/scenarios/arm6-pose.yaml");
  sc.backend = model::Backend::numeric;
  REQUIRE(sc.robot.cartesian == std::vector<int>{0, 1, 2, 3, 4, 5});
  Simulation sim(sc);
  sim.run();
  const RunSummary s = sim.summary();
  INFO(s.diagnosis);
  CHECK(s.converged);
  CHECK(s.singular_steps == 0);
  CHECK(s.max_task_error_m < 1e-4);  // m and rad
  // The yaw reference moved by its whole 10 deg amplitude about where the tip started.
  const TrajectoryLog& log = sim.trajectory();
  const int yaw = log.column("ref_yaw");
  REQUIRE(yaw >= 0);
  double lo = 1e9, hi = -1e9;
  for (int r = 0; r < log.count; ++r)
    lo = std::min(lo, log.rows(r, yaw)), hi = std::max(hi, log.rows(r, yaw));
  CHECK((hi - lo) * underact::kDegPerRad == Approx(20.0).epsilon(1e-3));
}
