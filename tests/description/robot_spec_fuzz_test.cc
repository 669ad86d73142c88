// Mutation fuzzing of the spec loader: any input either loads or raises a SpecError;
// nothing else escapes and nothing crashes.
#include <catch2/catch.hpp>
#include <random>
#include <string>

#include "description/robot_spec.h"
#include "description/yaml_node.h"
#include "tests/support/mutate.h"

namespace {
const std::string kSeed = R"(name: uarm2
gravity: [0.0, -9.81]
joints:
  - name: q1
    actuated: true
    torque_limit: 5.0
    friction: {viscous: 0.0, coulomb: 0.0}
    link: {mass: 1.06, inertia: 0.031, length: 0.26, com: 0.12}
  - name: q2
    actuated: false
    link: {mass: 0.29, inertia: 0.020, length: 0.29, com: 0.25}
control:
  controlled: [q2]
  cartesian: [x]
)";
const std::string kAlphabet = " \n\t:-[]{},#&*!|>'\"%@`?0123456789.eE+xyzqphinatrufls_";
}  // namespace

TEST_CASE("mutated specs load or fail with a SpecError, 20000 cases", "[spec][fuzz]") {
  std::mt19937 rng(20261213);
  int loaded = 0, rejected = 0;
  for (int k = 0; k < 20000; ++k) {
    const std::string text = underact::testing::mutate(kSeed, rng, 4, kAlphabet);
    try {
      const auto spec = underact::description::parse_robot_spec(text, "fuzz.yaml");
      REQUIRE(spec.dof() >= 2);
      REQUIRE(spec.actuated_count() >= spec.passive_count());
      REQUIRE(static_cast<int>(spec.controlled.size()) == spec.actuated_count());
      ++loaded;
    } catch (const underact::description::SpecError& e) {
      REQUIRE(std::string(e.what()).rfind("fuzz.yaml:", 0) == 0);
      ++rejected;
    } catch (const std::exception& e) {
      FAIL("unexpected exception " << e.what() << " for:\n" << text);
    }
  }
  CHECK(loaded > 100);
  CHECK(rejected > 1000);
}
