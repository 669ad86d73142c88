// The scenario loader: every shipped scenario loads with the values of Tables 2 and 4; every
// mistake is a SpecError naming the file, line, column, key and value.
#include "runtime/sim/scenario.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "description/units.h"
#include "tests/support/run_command.h"

using namespace underact::sim;
using underact::kPi;
using underact::kRadPerDeg;
using underact::description::SpecError;

namespace {

using underact::testing::kScenarios;
const std::string kUarm2 = UNDERACT_SOURCE_DIR "/robots/uarm2.yaml";

// A valid joint-space scenario; line numbers matter to the messages below.
std::string base() {
  return "robot: " + kUarm2 +
         "\n"                                            // 1
         "delta: 1.3\n"                                  // 2
         "duration_s: 1.0\n"                             // 3
         "initial_deg: [-45, 90]\n"                      // 4
         "controller:\n"                                 // 5
         "  type: joint_vsc\n"                           // 6
         "  setpoint_deg: [90, 0]\n"                     // 7
         "  controlled: {gamma: 12, P: 25, eps: 0.1}\n"  // 8
         "  braked: {gamma: 12, P: 25, eps: 0.1}\n";     // 9
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "/tmp/s.yaml");
  } catch (const SpecError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("the shipped scenarios load with the paper's gains", "[sim][scenario]") {
  const Scenario j1 = load_scenario(kScenarios + "J1.yaml");
  CHECK(j1.name == "J1");
  CHECK(j1.controller.type == ControllerType::joint_vsc);
  CHECK(j1.delta == 1.0);
  CHECK(j1.q0[0] == Approx(-kPi / 4));
  CHECK(j1.controller.references[0].evaluate(0.0).value == Approx(kPi / 2));
  CHECK(j1.controller.vsc.gamma(0, 0) == 12.0);
  CHECK(j1.controller.vsc.P(0, 0) == 25.0);
  CHECK(j1.controller.vsc.eps[0] == 0.1);
  CHECK(j1.controller.brake.position == 0.0015);
  CHECK(j1.friction.joints[1].coulomb == 0.002);
  CHECK(j1.delta_on == DeltaSide::plant);
  CHECK(j1.controller.wrap_after_brake == underact::control::ErrorWrap::once);
  CHECK(load_scenario(kScenarios + "J2.yaml").delta == 1.3);
  const Scenario j3 = load_scenario(kScenarios + "J3.yaml");
  CHECK(j3.robot.dof() == 3);
  CHECK(j3.controller.vsc.gamma(1, 1) == 10.0);
  CHECK(j3.controller.vsc.P(1, 1) == 90.0);
  CHECK(j3.controller.vsc_braked.P(1, 1) == 120.0);
  CHECK(j3.controller.vsc.P(0, 1) == 0.0);
  const Scenario c2 = load_scenario(kScenarios + "C2.yaml");
  CHECK(c2.controller.type == ControllerType::cartesian_vsc);
  CHECK(c2.params.gravity.norm() == 0.0);
  CHECK(c2.delta == 1.3);
  CHECK(c2.controller.vsc.gamma(0, 0) == 50.0);
  for (const char* pid : {"J1-PID", "J2-PID", "C1-PID", "C2-PID"}) {
    const Scenario s = load_scenario(kScenarios + pid + ".yaml");
    INFO(pid);
    CHECK(is_pid(s.controller.type));
    REQUIRE(s.match_peak_torque);
    CHECK(s.match_peak_torque->name + "-PID" == s.name);
  }
}

TEST_CASE("scenario errors name the file, line, column, key and value", "[sim][scenario]") {
  CHECK(
      error_of(base() + "dleta: 1.0\n")
          .rfind("/tmp/s.yaml:10:1: error: dleta: unknown key 'dleta' (allowed: robot, duration_s,",
                 0) == 0);
  CHECK(error_of(replace(base(), "delta: 1.3", "delta: fast")) ==
        "/tmp/s.yaml:2:8: error: delta: expected a number, got 'fast'");
  CHECK(error_of(replace(base(), "delta: 1.3", "delta: -1")) ==
        "/tmp/s.yaml:2:8: error: delta: must be positive, got '-1'");
  CHECK(error_of(replace(base(), "[-45, 90]", "[-45]")) ==
        "/tmp/s.yaml:4:14: error: initial_deg: expected 2 values, got 1");
  CHECK(error_of(replace(base(), "joint_vsc", "joint_magic")) ==
        "/tmp/s.yaml:6:9: error: controller.type: unknown controller 'joint_magic' (one of: "
        "joint_vsc, joint_pid, cartesian_vsc, cartesian_pid, lqr, trajectory)");
  CHECK(error_of(replace(base(), "eps: 0.1}\n  braked", "eps: -0.1}\n  braked")) ==
        "/tmp/s.yaml:8:39: error: controller.controlled.eps: must be positive, got '-0.1'");
  CHECK(error_of(replace(base(), "P: 25, eps: 0.1}\n  braked", "eps: 0.1}\n  braked")) ==
        "/tmp/s.yaml:8:15: error: controller.controlled: missing key 'P'");
  CHECK(error_of(replace(base(), "duration_s: 1.0", "duration_s: 0.0001")) ==
        "/tmp/s.yaml:3:13: error: duration_s: must be at least one control period (0.001 s), got "
        "'0.0001'");
  CHECK(error_of(replace(base(), kUarm2, "nowhere.yaml")) ==
        "/tmp/s.yaml:1:8: error: robot: cannot read the robot spec 'nowhere.yaml' "
        "(/tmp/nowhere.yaml): cannot open file");
  CHECK(error_of(base() + "substeps: 2.5\n") ==
        "/tmp/s.yaml:10:11: error: substeps: must be a positive integer, got '2.5'");
  CHECK(error_of(base() + "torque_limit: [1, 2]\n") ==
        "/tmp/s.yaml:10:15: error: torque_limit: expected 1 values, got 2");
  CHECK(error_of(replace(base(), "  setpoint_deg: [90, 0]\n", "")) ==
        "/tmp/s.yaml:6:3: error: controller: give exactly one of 'setpoint_deg' and 'reference'");
  // PID keys are errors on a VSC; a PID may only match a VSC scenario.
  CHECK(error_of(base() + "  gain_scale: 2\n")
            .rfind("/tmp/s.yaml:10:3: error: controller.gain_scale: unknown key 'gain_scale'", 0) ==
        0);
  const std::string pid =
      replace(replace(replace(base(), "joint_vsc", "joint_pid"),
                      "{gamma: 12, P: 25, eps: 0.1}\n  braked", "{kp: 1, kd: 1, ki: 0}\n  braked"),
              "braked: {gamma: 12, P: 25, eps: 0.1}", "braked: {kp: 1, kd: 1, ki: 0}");
  CHECK(error_of(pid) == "no error");
  CHECK(error_of(pid + "  match_peak_torque: " + kScenarios + "C1.yaml\n") ==
        "/tmp/s.yaml:10:22: error: controller.match_peak_torque: must name a joint-space VSC "
        "scenario, '" +
            kScenarios + "C1.yaml' is cartesian_vsc");
  CHECK(error_of(pid + "  match_peak_torque: " + kScenarios + "J1-PID.yaml\n")
            .find("error: controller.match_peak_torque: a scenario named by match_peak_torque "
                  "cannot itself match another") != std::string::npos);
  // A Cartesian controller on an arm without a Cartesian law, and a YAML syntax error.
  CHECK(error_of("robot: [\n").rfind("/tmp/s.yaml:", 0) == 0);
}

TEST_CASE("references, friction lists, disturbances and tilt are read", "[sim][scenario]") {
  std::string t = replace(base(), "  setpoint_deg: [90, 0]\n",
                          "  reference:\n"
                          "    - {step: {to: 90, at_s: 0.5}}\n"
                          "    - {polynomial: {coefficients: [0, 10], duration_s: 2}}\n");
  t += "friction: [{viscous: 0.1}, {coulomb: 0.3}]\n"
       "disturbance: {torque: [0.1, 0], tilt: {angle_deg: 1, direction_deg: -90}}\n";
  const Scenario s = parse_scenario(t, "/tmp/s.yaml");
  CHECK(s.controller.references[0].kind() == underact::control::Reference::Kind::step);
  CHECK(s.controller.references[1].evaluate(1.0).value == Approx(10 * kRadPerDeg));
  CHECK(s.friction.joints[0].viscous == 0.1);
  CHECK(s.friction.joints[1].coulomb == 0.3);
  CHECK(s.disturbance.constant[0] == 0.1);
  CHECK(s.plant_gravity[1] == Approx(-9.81 - 9.81 * std::sin(kRadPerDeg)));
  CHECK(s.params.gravity[1] == -9.81);  // the controller's gravity does not tilt
}

TEST_CASE("work sizes are capped before anything is allocated or run", "[sim][scenario][limits]") {
  CHECK(error_of(base() + "substeps: 1000000000\n") ==
        "/tmp/s.yaml:10:11: error: substeps: must be at most 1000, got '1000000000'");
  CHECK(error_of(replace(base(), "duration_s: 1.0", "duration_s: 1e4") + "substeps: 1000\n") ==
        "/tmp/s.yaml:3:13: error: duration_s: the run would take more than 1e+09 RK4 steps "
        "(control periods x substeps), got '1e4'");
  // 1e5 s at 1 kHz, a row each period: 1e8 rows of (at most) 16 columns.
  CHECK(error_of(replace(base(), "duration_s: 1.0", "duration_s: 1e5")) ==
        "/tmp/s.yaml:3:13: error: duration_s: would log more than 1e+08 values (trajectory rows "
        "x 16 columns at most), got '1e5'; raise log_every");
  CHECK(error_of(replace(base(), "duration_s: 1.0", "duration_s: 1e5") + "log_every: 100\n") ==
        "no error");
}

TEST_CASE("negative gains and values that would make a run non-finite are errors",
          "[sim][scenario][limits]") {
  CHECK(error_of(replace(base(), "controlled: {gamma: 12,", "controlled: {gamma: -12,")) ==
        "/tmp/s.yaml:8:23: error: controller.controlled.gamma: must be positive, got '-12'");
  CHECK(error_of(replace(base(), "braked: {gamma: 12, P: 25", "braked: {gamma: 12, P: [[-2]]")) ==
        "/tmp/s.yaml:9:28: error: controller.braked.P[0][0]: must be positive, got '-2'");
  CHECK(error_of(replace(base(), "braked: {gamma: 12, P: 25", "braked: {gamma: 12, P: [0]")) ==
        "/tmp/s.yaml:9:27: error: controller.braked.P[0]: must be positive, got '0'");
  CHECK(error_of(replace(base(), "braked: {gamma: 12,", "braked: {gamma: 1e300,")) ==
        "/tmp/s.yaml:9:19: error: controller.braked.gamma: must be within ±1e+09, got '1e300'");
  const std::string pid =
      replace(replace(replace(base(), "joint_vsc", "joint_pid"),
                      "{gamma: 12, P: 25, eps: 0.1}\n  braked", "{kp: 1, kd: -1, ki: 0}\n  braked"),
              "braked: {gamma: 12, P: 25, eps: 0.1}", "braked: {kp: 1, kd: 1, ki: -1}");
  CHECK(error_of(pid) ==
        "/tmp/s.yaml:8:27: error: controller.controlled.kd: must be positive, got '-1'");
  CHECK(error_of(replace(pid, "kd: -1", "kd: 1")) ==
        "/tmp/s.yaml:9:30: error: controller.braked.ki: must be non-negative, got '-1'");
  CHECK(error_of(base() + "friction: {viscous: 1e308}\n") ==
        "/tmp/s.yaml:10:21: error: friction.viscous: must be at most 1e+06, got '1e308'");
  CHECK(error_of(base() + "delta: 1e308\n").find("key 'delta' appears twice") != std::string::npos);
  CHECK(error_of(replace(base(), "delta: 1.3", "delta: 1e308")) ==
        "/tmp/s.yaml:2:8: error: delta: must be at most 100, got '1e308'");
  CHECK(error_of(base() + "initial_velocity_deg_s: [0, 1e300]\n") ==
        "/tmp/s.yaml:10:29: error: initial_velocity_deg_s[1]: must be within ±100000, got '1e300'");
  CHECK(error_of(base() + "disturbance: {torque: [1e308, 0]}\n") ==
        "/tmp/s.yaml:10:24: error: disturbance.torque[0]: must be within ±1e+06, got '1e308'");
}

TEST_CASE("a scenario's name names one folder: no path separator, no '..'", "[sim][scenario]") {
  CHECK(error_of(base() + "name: /etc/evil\n") ==
        "/tmp/s.yaml:10:7: error: name: must not contain a path separator (it names a folder), "
        "got '/etc/evil'");
  CHECK(error_of(base() + "name: ../../up\n") ==
        "/tmp/s.yaml:10:7: error: name: must not contain a path separator (it names a folder), "
        "got '../../up'");
  CHECK(error_of(base() + "name: ..\n") ==
        "/tmp/s.yaml:10:7: error: name: must not contain '..' (it names a folder), got '..'");
  CHECK(error_of(base() + "name: ''\n") == "/tmp/s.yaml:10:7: error: name: must not be empty");
  CHECK(error_of(base() + "name: J1.fast\n") == "no error");
}

TEST_CASE("a robot that is a device or a folder is an error at the key", "[sim][scenario]") {
  CHECK(error_of(replace(base(), kUarm2, "/dev/zero")) ==
        "/tmp/s.yaml:1:8: error: robot: cannot read the robot spec '/dev/zero' (/dev/zero): is not "
        "a regular file (it is a character device)");
  CHECK(error_of(replace(base(), kUarm2, "/tmp")) ==
        "/tmp/s.yaml:1:8: error: robot: cannot read the robot spec '/tmp' (/tmp): is a folder, not "
        "a file");
}

TEST_CASE("model names the controller's model apart from the plant, of the robot's structure",
          "[sim][scenario]") {
  const std::string dir = underact::testing::temp_dir();
  // uarm2 with link 2 twice as heavy: the controller's model; the plant stays uarm2 (times delta).
  std::string spec = underact::testing::read_file(kUarm2);
  spec = replace(spec, "mass: 0.29", "mass: 0.58");
  underact::testing::write_file(dir + "/heavy.yaml", spec);
  const Scenario sc = parse_scenario(base() + "model: heavy.yaml\n", dir + "/s.yaml");
  REQUIRE(sc.model.has_value());
  CHECK(controller_params(sc).mass[1] == 0.58);
  CHECK(controller_params(sc).gravity == sc.params.gravity);
  CHECK(plant_params(sc).mass[1] == Approx(1.3 * 0.29).epsilon(1e-15));
  CHECK(controller_params(
            parse_scenario(base() + "model: heavy.yaml\ndelta_on: controller\n", dir + "/s.yaml"))
            .mass[1] == Approx(1.3 * 0.58).epsilon(1e-15));
  // Another structure: joint 2 named otherwise.
  underact::testing::write_file(
      dir + "/other.yaml",
      replace(replace(spec, "name: q2", "name: elbow"), "controlled: [q2]", "controlled: [elbow]"));
  try {
    parse_scenario(base() + "model: other.yaml\n", dir + "/s.yaml");
    FAIL("no error");
  } catch (const SpecError& e) {
    CHECK(std::string(e.what()) ==
          dir +
              "/s.yaml:10:8: error: model: joint 2 is 'elbow' (passive), the robot's 'q2' "
              "(passive)");
  }
}

TEST_CASE("delta_on picks the side delta scales, wrap_after_brake takes true, false or once",
          "[sim][scenario]") {
  using underact::control::ErrorWrap;
  const Scenario plant = parse_scenario(base(), "/tmp/s.yaml");  // the default: the plant
  CHECK(plant.delta_on == DeltaSide::plant);
  CHECK(plant_params(plant).mass[0] == Approx(1.3 * plant.params.mass[0]).epsilon(1e-15));
  CHECK(plant_params(plant).inertia[1] == Approx(1.3 * plant.params.inertia[1]).epsilon(1e-15));
  CHECK(controller_params(plant).mass == plant.params.mass);
  const Scenario ctrl = parse_scenario(base() + "delta_on: controller\n", "/tmp/s.yaml");
  CHECK(ctrl.delta_on == DeltaSide::controller);
  CHECK(plant_params(ctrl).mass == ctrl.params.mass);
  CHECK(controller_params(ctrl).mass[1] == Approx(1.3 * ctrl.params.mass[1]).epsilon(1e-15));
  CHECK(controller_params(ctrl).length == ctrl.params.length);  // delta leaves the lengths
  CHECK(error_of(base() + "delta_on: both\n") ==
        "/tmp/s.yaml:10:11: error: delta_on: expected 'plant' or 'controller', got 'both'");

  CHECK(plant.controller.wrap_after_brake == ErrorWrap::none);
  const std::string wrap = "  wrap_after_brake: ";
  CHECK(parse_scenario(base() + wrap + "true\n", "/tmp/s.yaml").controller.wrap_after_brake ==
        ErrorWrap::every_step);
  CHECK(parse_scenario(base() + wrap + "once\n", "/tmp/s.yaml").controller.wrap_after_brake ==
        ErrorWrap::once);
  CHECK(parse_scenario(base() + wrap + "false\n", "/tmp/s.yaml").controller.wrap_after_brake ==
        ErrorWrap::none);
  CHECK(error_of(base() + wrap + "twice\n") ==
        "/tmp/s.yaml:10:21: error: controller.wrap_after_brake: expected true, false or once, got "
        "'twice'");
}

TEST_CASE("robot: takes a URDF, whose errors name the URDF's lines", "[sim][scenario][urdf]") {
  const std::string urdf = UNDERACT_SOURCE_DIR "/tests/urdf/uarm2.urdf";
  const Scenario s = parse_scenario(replace(base(), kUarm2, urdf), "/tmp/s.yaml");
  const Scenario y = parse_scenario(base(), "/tmp/s.yaml");
  CHECK(s.robot.name == "uarm2");
  CHECK(s.robot.file == urdf);
  REQUIRE(s.robot.dof() == 2);
  CHECK_FALSE(s.robot.joints[1].actuated);
  CHECK(s.robot.joints[1].link.length == y.robot.joints[1].link.length);
  CHECK(s.robot.joints[0].link.inertia == y.robot.joints[0].link.inertia);
  CHECK(s.robot.controlled == y.robot.controlled);
  CHECK(error_of(replace(base(), kUarm2, UNDERACT_SOURCE_DIR "/tests/urdf/missing.urdf"))
            .rfind("/tmp/s.yaml:1:8: error: robot: cannot read the robot spec", 0) == 0);
}

TEST_CASE("measurement, actuation, perturbation and model_errors read into the scenario",
          "[sim][scenario]") {
  const Scenario off = parse_scenario(base(), "/tmp/s.yaml");
  CHECK_FALSE(off.measurement.active());
  CHECK_FALSE(off.actuation.active());
  CHECK(off.disturbance.pulses.empty());
  CHECK(off.model_errors.none());
  const Scenario sc = parse_scenario(
      base() +
          "measurement: {counts_per_rev: 4096, position_noise_deg: 0.5, velocity_noise_deg_s: 2, "
          "delay_s: 0.0026, seed: 9}\n"
          "actuation: {torque_noise: 0.3, response_k: 0.5, seed: 4}\n"
          "perturbation: {seed: 5, pulses: 2, min_gap_s: 0.3, to_s: 0.9}\n"
          "model_errors: {q2: {mass: 1.25, com: 0.8, viscous: 0.1, coulomb: -1}}\n",
      "/tmp/s.yaml");
  CHECK(sc.measurement.count_step[1] == 2 * kPi / 4096);
  CHECK(sc.measurement.position_sigma[0] == 0.5 * kRadPerDeg);
  CHECK(sc.measurement.velocity_sigma[1] == 2 * kRadPerDeg);
  CHECK(sc.measurement.delay_periods == 3);  // 2.6 periods, rounded to the nearest
  CHECK(sc.measurement.seed == 9);
  CHECK(sc.actuation.torque_noise == 0.3);
  CHECK(sc.actuation.response_k == 0.5);
  // Perturbation: 2 pulses per joint in [0, 0.9] s, 0.3 s apart, widths and amplitudes in the
  // defaults' ranges, the same profile for the same seed.
  REQUIRE(sc.disturbance.pulses.size() == 4);
  for (int j = 0; j < 2; ++j) {
    const TorquePulse& a = sc.disturbance.pulses[2 * j];
    const TorquePulse& b = sc.disturbance.pulses[2 * j + 1];
    CHECK(a.joint == j);
    CHECK(b.time - a.time >= 0.3 - 1e-12);
    CHECK(a.time >= 0.0);
    CHECK(b.time <= 0.9);
    for (const TorquePulse* p : {&a, &b}) {
      CHECK(p->width >= 0.05);
      CHECK(p->width <= 0.1);
      CHECK(std::abs(p->amplitude) >= 0.1);
      CHECK(std::abs(p->amplitude) <= 1.0);
    }
  }
  const Scenario again = parse_scenario(
      base() + "perturbation: {seed: 5, pulses: 2, min_gap_s: 0.3, to_s: 0.9}\n", "/tmp/s.yaml");
  CHECK(again.disturbance.pulses[3].time == sc.disturbance.pulses[3].time);
  CHECK(again.disturbance.pulses[3].amplitude == sc.disturbance.pulses[3].amplitude);
  const Scenario other = parse_scenario(
      base() + "perturbation: {seed: 6, pulses: 2, min_gap_s: 0.3, to_s: 0.9}\n", "/tmp/s.yaml");
  CHECK(other.disturbance.pulses[3].time != sc.disturbance.pulses[3].time);
  // Model errors: link q2's mass and COM on the plant (delta_on: plant), times delta; the
  // friction offsets on the plant's friction, clamped at zero.
  const underact::model::Params plant = plant_params(sc), ctrl = controller_params(sc);
  CHECK(plant.mass[1] == sc.params.mass[1] * 1.3 * 1.25);
  CHECK(plant.mass[0] == sc.params.mass[0] * 1.3);
  CHECK(plant.com[1] == sc.params.com[1] * 0.8);
  CHECK(plant.inertia[1] == sc.params.inertia[1] * 1.3);
  CHECK(ctrl.mass == sc.params.mass);
  CHECK(sc.friction.joints[1].viscous == off.friction.joints[1].viscous + 0.1);
  CHECK(sc.friction.joints[1].coulomb == 0.0);
  const Scenario on_ctrl = parse_scenario(
      base() + "delta_on: controller\nmodel_errors: {q1: {inertia: 0.75}}\n", "/tmp/s.yaml");
  CHECK(controller_params(on_ctrl).inertia[0] == on_ctrl.params.inertia[0] * 1.3 * 0.75);
  CHECK(plant_params(on_ctrl).inertia == on_ctrl.params.inertia);
}

TEST_CASE(
    "bad measurement, actuation, perturbation and model_errors values are errors at their key",
    "[sim][scenario]") {
  CHECK(
      error_of(base() + "measurement: {velocity_noise_deg_s: -1}\n") ==
      "/tmp/s.yaml:10:37: error: measurement.velocity_noise_deg_s: must not be negative, got '-1'");
  CHECK(error_of(base() + "measurement: {counts_per_rev: 10.5}\n")
            .find("measurement.counts_per_rev: must be an integer in 1..1000000000, got '10.5'") !=
        std::string::npos);
  CHECK(error_of(base() + "actuation: {response_k: 0}\n")
            .find("actuation.response_k: must be positive, got '0'") != std::string::npos);
  CHECK(error_of(base() + "actuation: {response_k: 2.5}\n")
            .find("actuation.response_k: must be in (0, 2]") != std::string::npos);
  CHECK(error_of(base() + "actuation: {torque_noise: -0.1}\n")
            .find("actuation.torque_noise: must not be negative") != std::string::npos);
  CHECK(error_of(base() + "perturbation: {pulses: 3}\n").find("missing key 'seed'") !=
        std::string::npos);
  CHECK(error_of(base() + "perturbation: {seed: 1, pulses: 5, min_gap_s: 1}\n")
            .find("5 pulses at least 1 s apart do not fit in [0, 0.8] s") != std::string::npos);
  CHECK(error_of(base() + "model_errors: {q3: {mass: 1.1}}\n")
            .find("model_errors.q3: unknown key 'q3' (allowed: q1, q2)") != std::string::npos);
  CHECK(error_of(base() + "model_errors: {q1: {mass: 0}}\n")
            .find("model_errors.q1.mass: must be positive, got '0'") != std::string::npos);
  CHECK(error_of(base() + "measurement: {delay_s: 1e7}\n")
            .find("measurement.delay_s: must be at most 100000 control periods") !=
        std::string::npos);
}

TEST_CASE("a trajectory scenario reads the actuated joints' Fourier series", "[sim][scenario]") {
  const std::string t =
      "robot: " + kUarm2 +
      "\n"
      "duration_s: 1.0\n"
      "initial_deg: [0, 0]\n"
      "controller:\n"
      "  type: trajectory\n"
      "  reference:\n"
      "    - fourier: {base_frequency_hz: 0.5, offset: 10, a: [30, -10], b: [5, 20]}\n"
      "  gains: {kp: 400, kd: 40, ki: 0}\n";
  const Scenario sc = parse_scenario(t, "/tmp/s.yaml");
  CHECK(sc.controller.type == ControllerType::trajectory);
  REQUIRE(sc.controller.references.size() == 1);
  const auto& r = sc.controller.references[0];
  CHECK(r.kind() == underact::control::Reference::Kind::fourier);
  // Degrees and degrees per second: q(0) = offset - sum b_k / (w k), qd(0) = sum a_k.
  const double w = 2 * kPi * 0.5;
  CHECK(r.evaluate(0.0).value == Approx(kRadPerDeg * (10 - 5 / w - 20 / (2 * w))).epsilon(1e-12));
  CHECK(r.evaluate(0.0).rate == Approx(kRadPerDeg * 20).epsilon(1e-12));
  CHECK(sc.controller.pid.kp(0, 0) == 400);
  CHECK(error_of(replace(t, "b: [5, 20]", "b: [5]")) ==
        "/tmp/s.yaml:7:70: error: controller.reference[0].fourier.b: expected 2 values, got 1");
  CHECK(error_of(replace(t, "base_frequency_hz: 0.5", "base_frequency_hz: 0")) ==
        "/tmp/s.yaml:7:36: error: controller.reference[0].fourier.base_frequency_hz: must be "
        "positive, got '0'");
  // One reference per actuated joint (uarm2: r = 1).
  CHECK(error_of(replace(t, "  gains", "    - 5\n  gains")).find("expected 1 values, got 2") !=
        std::string::npos);
}
