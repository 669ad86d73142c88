// Mutation fuzzing of the scenario loader: any input either loads or raises a SpecError;
// nothing else escapes and nothing crashes.
#include <catch2/catch.hpp>
#include <random>
#include <string>

#include "description/yaml_node.h"
#include "runtime/sim/scenario.h"
#include "tests/support/mutate.h"

namespace {
const std::string kSeed = R"(robot: ../robots/uarm2.yaml
gravity: [0.0, 0.0]
delta: 1.3
duration_s: 5.0
control_period_s: 0.001
substeps: 4
initial_deg: [60, -60]
friction: {viscous: 0.01, coulomb: 0.02}
torque_limit: 50.0
disturbance: {torque: [0, 0.1], sine: {amplitude: [0.1, 0], period_s: 2}, tilt: {angle_deg: 1, direction_deg: 0}}
tolerance: {angle_deg: 0.1, task_m: 0.001}
controller:
  type: cartesian_vsc
  reference:
    - sine: {amplitude: 0.136, period_s: 1.0, phase_deg: 90}
  gains: {gamma: [[50]], P: [100], eps: 0.1}
)";
const std::string kAlphabet = " \n\t:-[]{},#&*!|>'\"%@`?0123456789.eE+xyzqphinatrufls_";
}  // namespace

TEST_CASE("mutated scenarios load or fail with a SpecError, 5000 cases", "[sim][scenario][fuzz]") {
  // The file name anchors the relative robot path in the real scenarios folder.
  const std::string file = UNDERACT_SOURCE_DIR "/scenarios/fuzz.yaml";
  std::mt19937 rng(20261214);
  int loaded = 0, rejected = 0;
  for (int k = 0; k < 5000; ++k) {
    const std::string text = underact::testing::mutate(kSeed, rng, 2, kAlphabet);
    try {
      const auto s = underact::sim::parse_scenario(text, file);
      REQUIRE(s.q0.size() == s.robot.dof());
      REQUIRE(s.duration >= s.period);
      ++loaded;
    } catch (const underact::description::SpecError& e) {
      const std::string what = e.what();
      // Errors are in this file, or in the robot spec it names.
      REQUIRE((what.rfind(file + ":", 0) == 0 || what.find("robots/") != std::string::npos));
      ++rejected;
    } catch (const std::exception& e) {
      FAIL("unexpected exception " << e.what() << " for:\n" << text);
    }
  }
  CHECK(loaded > 100);
  CHECK(rejected > 500);
}
