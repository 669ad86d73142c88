// The experiment loader's limits: the controlled phase, the fault drill's times and the virtual
// arm's work are capped, and the name names one folder; each an error at its line.
#include "runtime/rt/experiment_config.h"

#include <catch2/catch.hpp>
#include <string>

#include "description/yaml_node.h"
#include "tests/support/run_command.h"

using underact::description::SpecError;
using underact::rt::parse_experiment;

namespace {

const std::string kFile = UNDERACT_SOURCE_DIR "/experiments/t.yaml";

std::string error_of(const std::string& extra) {
  try {
    parse_experiment("scenario: ../scenarios/EJ1.yaml\n" + extra, kFile);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("the experiment's duration and fault times are range-checked", "[rt][config]") {
  CHECK(error_of("") == "no error");
  CHECK(error_of("duration_s: 1e9\n") ==
        kFile + ":2:13: error: duration_s: must be at most 3600, got '1e9'");
  CHECK(error_of("duration_s: 3600\n") == "no error");
  CHECK(error_of("fault: {stall: arm, at_s: 0.5, for_s: 1e300}\n") ==
        kFile + ":2:39: error: fault.for_s: must be at most 3600, got '1e300'");
  CHECK(error_of("fault: {stall: arm, at_s: 1e300, for_s: 1}\n") ==
        kFile + ":2:27: error: fault.at_s: must be at most 3600, got '1e300'");
  CHECK(error_of("fault: {stall: arm, at_s: 0.5, for_s: 3600}\n") == "no error");
}

TEST_CASE("the virtual arm's RK4 work per second is capped", "[rt][config]") {
  CHECK(error_of("rates_hz: {plant: 100000}\nvirtual_arm: {substeps: 100}\n") ==
        kFile +
            ":3:25: error: virtual_arm.substeps: the virtual arm would take more than 1e+06 "
            "RK4 steps per second (plant rate 100000 Hz x substeps), got '100'");
  CHECK(error_of("rates_hz: {plant: 10000}\nvirtual_arm: {substeps: 100}\n") == "no error");
}

TEST_CASE("an experiment's name names one folder", "[rt][config]") {
  CHECK(error_of("name: ../../etc\n") ==
        kFile +
            ":2:7: error: name: must not contain a path separator (it names a folder), got "
            "'../../etc'");
  CHECK(error_of("name: a..b\n") ==
        kFile + ":2:7: error: name: must not contain '..' (it names a folder), got 'a..b'");
}

TEST_CASE("a scenario with the simulation's measurement or actuation keys is refused",
          "[rt][config]") {
  // The real-time run reads its own encoder model and drives its own actuators: a scenario's
  // `measurement` or `actuation` would be silently ignored there.
  const std::string dir = underact::testing::temp_dir();
  const std::string ej1 = underact::testing::read_file(UNDERACT_SOURCE_DIR "/scenarios/EJ1.yaml");
  const std::string robot = "robot: " UNDERACT_SOURCE_DIR "/robots/";
  std::string text = ej1;
  text.replace(text.find("robot: ../robots/"), 17, robot);
  for (const char* keys : {"measurement: {delay_s: 0.01}\n", "actuation: {response_k: 0.5}\n"}) {
    underact::testing::write_file(dir + "/s.yaml", text + keys);
    std::string error = "no error";
    try {
      parse_experiment("scenario: " + dir + "/s.yaml\n", kFile);
    } catch (const SpecError& e) {
      error = e.what();
    }
    INFO(keys);
    CHECK(error.find("sets the simulation's measurement or actuation keys") != std::string::npos);
  }
  underact::testing::write_file(dir + "/s.yaml", text + "measurement: {delay_s: 0}\n");
  CHECK_NOTHROW(parse_experiment("scenario: " + dir + "/s.yaml\n", kFile));  // off: accepted
}

TEST_CASE("an exciting run's trajectory scenario is accepted, the other controllers refused",
          "[rt][config]") {
  const std::string dir = underact::testing::temp_dir();
  underact::testing::write_file(dir + "/excite.yaml", "robot: " UNDERACT_SOURCE_DIR
                                                      "/robots/uarm2.yaml\n"
                                                      "duration_s: 1.0\n"
                                                      "initial_deg: [0, 0]\n"
                                                      "controller:\n"
                                                      "  type: trajectory\n"
                                                      "  reference: [{sine: {amplitude: 10, "
                                                      "period_s: 1}}]\n"
                                                      "  gains: {kp: 400, kd: 40, ki: 0}\n");
  const auto x = parse_experiment("scenario: " + dir + "/excite.yaml\n", kFile);
  CHECK(x.scenario.controller.type == underact::control::ControllerType::trajectory);
  CHECK(x.duration == 1.0);
  std::string error = "no error";
  try {
    parse_experiment("scenario: ../scenarios/C1.yaml\n", kFile);
  } catch (const SpecError& e) {
    error = e.what();
  }
  CHECK(error.find(kFile + ":1:11: error: scenario: the U-ARM controller runs the joint-space "
                           "laws with the braking sequence (joint_vsc, joint_pid) or an exciting "
                           "run's tracker (trajectory, underact excite); '../scenarios/C1.yaml' "
                           "is cartesian_vsc") == 0);
}
