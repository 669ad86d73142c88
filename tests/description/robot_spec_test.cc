// The robot spec loader: the schema of docs/spec.md, each validation rule with its message.
#include "description/robot_spec.h"

#include <catch2/catch.hpp>
#include <string>

#include "description/units.h"
#include "tests/description/spec_test_support.h"

using underact::kPi;
using underact::description::parse_robot_spec;
using underact::description::RobotSpec;
using underact::description::SpecError;
using underact::testing::replaced;
using underact::testing::spec_error_of;

namespace {

// A valid two-link spec; tests replace one line of it.
const std::string kValid = R"(name: two
gravity: [0.0, -9.81]
joints:
  - name: q1
    actuated: true
    torque_limit: 5.0
    friction: {viscous: 0.1, coulomb: 0.2}
    link: {mass: 1.06, inertia: 0.031, length: 0.26, com: 0.12}
  - name: q2
    actuated: false
    link: {mass: 0.29, inertia: 0.020, length: 0.29, com: 0.25}
)";

}  // namespace

TEST_CASE("a valid spec loads with its values and defaults", "[spec]") {
  const RobotSpec s = parse_robot_spec(kValid, "robot.yaml");
  CHECK(s.name == "two");
  REQUIRE(s.dof() == 2);
  CHECK(s.actuated_count() == 1);
  CHECK(s.passive_count() == 1);
  CHECK(s.gravity[1] == -9.81);
  CHECK(s.joints[0].torque_limit == 5.0);
  CHECK(s.joints[0].friction.coulomb == 0.2);
  CHECK(!s.joints[1].torque_limit);
  CHECK(s.joints[1].link.com == 0.25);
  CHECK(s.controlled == std::vector<int>{1});  // §2's default (eq. (4)): the passive joint
  CHECK(s.driving_joints() == std::vector<int>{0});
  CHECK(s.cartesian == std::vector<int>{0});  // the first r of (x, y, phi)
}

TEST_CASE("default q_c: r - p actuated joints nearest the base, then the passive ones", "[spec]") {
  const std::string three = R"(name: three
joints:
  - {name: a, actuated: false, link: {mass: 1, inertia: 1, length: 1, com: 0.5}}
  - {name: b, actuated: true, link: {mass: 1, inertia: 1, length: 1, com: 0.5}}
  - {name: c, actuated: true, link: {mass: 1, inertia: 1, length: 1, com: 0.5}}
  - {name: d, actuated: true, link: {mass: 1, inertia: 1, length: 1, com: 0.5}}
  - {name: e, actuated: false, link: {mass: 1, inertia: 1, length: 1, com: 0.5}}
)";
  const RobotSpec s = parse_robot_spec(three, "robot.yaml");
  CHECK(s.controlled == std::vector<int>{1, 0, 4});
  CHECK(s.driving_joints() == std::vector<int>{2, 3});
  CHECK(s.cartesian.empty());  // n > 3: no Cartesian law
}

TEST_CASE("the repository's robots load", "[spec]") {
  const RobotSpec u =
      underact::description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
  CHECK(u.joints[0].link.mass == 1.06);
  CHECK(u.joints[1].link.inertia == 0.020);
  CHECK(u.controlled == std::vector<int>{1});
  const RobotSpec a =
      underact::description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/arm3.yaml");
  CHECK(a.actuated_joints() == std::vector<int>{0, 1});
  CHECK(a.controlled == std::vector<int>{0, 2});
  CHECK(a.cartesian == std::vector<int>{0, 1});
}

TEST_CASE("a joint is found by its name", "[spec]") {
  const RobotSpec a =
      underact::description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/arm3.yaml");
  for (int i = 0; i < a.dof(); ++i) CHECK(a.find_joint(a.joints[i].name) == i);
  CHECK(a.find_joint("no such joint") == -1);
  CHECK(a.find_joint("") == -1);
}

TEST_CASE("unknown keys are errors at the key", "[spec][errors]") {
  CHECK(spec_error_of(
            replaced(kValid, "    actuated: false", "    actuated: false\n    brake: yes")) ==
        "robot.yaml:11:5: error: joints[1].brake: unknown key 'brake' (allowed: name, actuated, "
        "link, torque_limit, friction, axis, zero_offset_deg, limits_deg)");
  CHECK(spec_error_of(kValid + "colour: red\n") ==
        "robot.yaml:12:1: error: colour: unknown key 'colour' (allowed: name, joints, gravity, "
        "control)");
  CHECK(spec_error_of(replaced(kValid, "com: 0.25}", "com: 0.25, colour: 1}")) ==
        "robot.yaml:11:65: error: joints[1].link.colour: unknown key 'colour' (allowed: mass, "
        "inertia, length, com)");
}

TEST_CASE("repeated keys are errors", "[spec][errors]") {
  CHECK(spec_error_of(replaced(kValid, "mass: 0.29,", "mass: 0.29, mass: 0.3,")) ==
        "robot.yaml:11:24: error: joints[1].link.mass: key 'mass' appears twice");
}

TEST_CASE("missing keys are errors at the map", "[spec][errors]") {
  CHECK(spec_error_of(replaced(kValid, "inertia: 0.020, ", "")) ==
        "robot.yaml:11:11: error: joints[1].link: missing key 'inertia'");
  CHECK(spec_error_of(replaced(kValid, "    actuated: false\n", "")) ==
        "robot.yaml:9:5: error: joints[1]: missing key 'actuated'");
  CHECK(spec_error_of("joints: []\n") == "robot.yaml:1:1: error: missing key 'name'");
}

TEST_CASE("mass, inertia and length must be finite and positive", "[spec][errors]") {
  CHECK(spec_error_of(replaced(kValid, "mass: 0.29", "mass: -0.29")) ==
        "robot.yaml:11:18: error: joints[1].link.mass: must be positive, got '-0.29'");
  CHECK(spec_error_of(replaced(kValid, "inertia: 0.020", "inertia: 0")) ==
        "robot.yaml:11:33: error: joints[1].link.inertia: must be positive, got '0'");
  CHECK(spec_error_of(replaced(kValid, "length: 0.29", "length: .inf")) ==
        "robot.yaml:11:48: error: joints[1].link.length: expected a number, got '.inf'");
  CHECK(spec_error_of(replaced(kValid, "length: 0.29", "length: nan")) ==
        "robot.yaml:11:48: error: joints[1].link.length: expected a finite number, got 'nan'");
  CHECK(spec_error_of(replaced(kValid, "mass: 1.06", "mass: heavy")) ==
        "robot.yaml:8:18: error: joints[0].link.mass: expected a number, got 'heavy'");
  CHECK(spec_error_of(replaced(kValid, "mass: 1.06", "mass: \"1.06\"")) ==
        "robot.yaml:8:18: error: joints[0].link.mass: expected a number, got '1.06'");
  CHECK(spec_error_of(replaced(kValid, "com: 0.25", "com: -0.1")) ==
        "robot.yaml:11:59: error: joints[1].link.com: must not be negative, got '-0.1'");
}

TEST_CASE("values beyond the documented limits are errors (no run can turn non-finite)",
          "[spec][errors]") {
  CHECK(spec_error_of(replaced(kValid, "mass: 1.06", "mass: 1e308")) ==
        "robot.yaml:8:18: error: joints[0].link.mass: must be at most 1e+06, got '1e308'");
  CHECK(spec_error_of(replaced(kValid, "inertia: 0.031", "inertia: 2e6")) ==
        "robot.yaml:8:33: error: joints[0].link.inertia: must be at most 1e+06, got '2e6'");
  CHECK(spec_error_of(replaced(kValid, "length: 0.26", "length: 1e4")) ==
        "robot.yaml:8:48: error: joints[0].link.length: must be at most 1000, got '1e4'");
  CHECK(spec_error_of(replaced(kValid, "com: 0.12", "com: 1e300")) ==
        "robot.yaml:8:59: error: joints[0].link.com: must be at most 1000, got '1e300'");
  CHECK(spec_error_of(replaced(kValid, "viscous: 0.1", "viscous: 1e308")) ==
        "robot.yaml:7:25: error: joints[0].friction.viscous: must be at most 1e+06, got '1e308'");
  CHECK(spec_error_of(replaced(kValid, "torque_limit: 5.0", "torque_limit: 1e7")) ==
        "robot.yaml:6:19: error: joints[0].torque_limit: must be at most 1e+06, got '1e7'");
  CHECK(spec_error_of(replaced(kValid, "[0.0, -9.81]", "[0.0, -1e308]")) ==
        "robot.yaml:2:16: error: gravity[1]: must be within ±1000, got '-1e308'");
}

TEST_CASE("at most 100 joints", "[spec][errors]") {
  std::string many = "name: many\njoints:\n";
  for (int i = 0; i < 101; ++i)
    many += "  - {name: q" + std::to_string(i) +
            ", actuated: true, link: {mass: 1, inertia: 1, "
            "length: 1, com: 0.5}}\n";
  CHECK(spec_error_of(many) == "robot.yaml:3:3: error: joints: at most 100 joints, got 101");
}

TEST_CASE("joint fields are checked", "[spec][errors]") {
  CHECK(spec_error_of(replaced(kValid, "actuated: false", "actuated: maybe")) ==
        "robot.yaml:10:15: error: joints[1].actuated: expected true or false, got 'maybe'");
  CHECK(spec_error_of(replaced(kValid, "torque_limit: 5.0", "torque_limit: -5")) ==
        "robot.yaml:6:19: error: joints[0].torque_limit: must be positive, got '-5'");
  CHECK(spec_error_of(replaced(kValid, "    actuated: false\n",
                               "    actuated: false\n    torque_limit: 2\n")) ==
        "robot.yaml:11:5: error: joints[1].torque_limit: a passive joint has no actuator, so no "
        "torque limit");
  CHECK(spec_error_of(replaced(kValid, "coulomb: 0.2", "coulomb: -0.2")) ==
        "robot.yaml:7:39: error: joints[0].friction.coulomb: must not be negative, got '-0.2'");
  CHECK(spec_error_of(replaced(kValid, "coulomb: 0.2", "stiction: 0.2")) ==
        "robot.yaml:7:30: error: joints[0].friction.stiction: unknown key 'stiction' (allowed: "
        "viscous, coulomb)");
}

TEST_CASE("the general planar geometry: axis, zero offset, limits, points in the plane", "[spec]") {
  const RobotSpec d = parse_robot_spec(kValid, "robot.yaml");
  CHECK_FALSE(d.has_general_geometry());
  CHECK(d.joints[0].axis == 1);
  CHECK_FALSE(d.joints[0].limits);
  const std::string g =
      replaced(replaced(kValid, "    actuated: false\n",
                        "    actuated: false\n    axis: -1\n    zero_offset_deg: 90\n"
                        "    limits_deg: [-45, 135]\n"),
               "length: 0.29, com: 0.25", "length: [0.29, -0.01], com: [-0.02, 0.03]");
  const RobotSpec s = parse_robot_spec(g, "robot.yaml");
  CHECK(s.has_general_geometry());
  CHECK(s.joints[1].axis == -1);
  CHECK(s.joints[1].zero_offset == Approx(kPi / 2));
  REQUIRE(s.joints[1].limits);
  CHECK((*s.joints[1].limits)[0] == Approx(-kPi / 4));
  CHECK((*s.joints[1].limits)[1] == Approx(3 * kPi / 4));
  CHECK(s.joints[1].link.length == 0.29);
  CHECK(s.joints[1].link.length_across == -0.01);
  CHECK(s.joints[1].link.com == -0.02);
  CHECK(s.joints[1].link.com_across == 0.03);

  const std::string a = "    actuated: false\n";
  CHECK(spec_error_of(replaced(kValid, a, a + "    axis: 0\n")) ==
        "robot.yaml:11:11: error: joints[1].axis: must be 1 or -1, got '0'");
  CHECK(spec_error_of(replaced(kValid, a, a + "    limits_deg: [10, -10]\n")) ==
        "robot.yaml:11:17: error: joints[1].limits_deg: the lower limit must be below the upper, "
        "got [10, -10]");
  CHECK(spec_error_of(replaced(kValid, a, a + "    zero_offset_deg: 400\n")) ==
        "robot.yaml:11:22: error: joints[1].zero_offset_deg: must be within ±360, got '400'");
  CHECK(spec_error_of(replaced(kValid, "length: 0.29", "length: [0, 0]")) ==
        "robot.yaml:11:48: error: joints[1].link.length: the next joint may not lie on this "
        "joint's axis (got [0, 0])");
  CHECK(spec_error_of(replaced(kValid, "com: 0.25", "com: [0.1]")) ==
        "robot.yaml:11:59: error: joints[1].link.com: expected 2 values, got 1");
}

TEST_CASE("duplicate joint names are errors", "[spec][errors]") {
  CHECK(spec_error_of(replaced(kValid, "name: q2", "name: q1")) ==
        "robot.yaml:9:11: error: joints[1].name: duplicate joint name 'q1'");
}

TEST_CASE("the name is a C prefix", "[spec][errors]") {
  CHECK(spec_error_of(replaced(kValid, "name: two", "name: Two-Link")) ==
        "robot.yaml:1:7: error: name: must match [a-z][a-z0-9_]* (it is a C prefix), got "
        "'Two-Link'");
}

TEST_CASE("gravity is two finite numbers", "[spec][errors]") {
  CHECK(spec_error_of(replaced(kValid, "[0.0, -9.81]", "[0.0, -9.81, 0.0]")) ==
        "robot.yaml:2:10: error: gravity: expected 2 values, got 3");
  CHECK(spec_error_of(replaced(kValid, "[0.0, -9.81]", "[0.0, down]")) ==
        "robot.yaml:2:16: error: gravity[1]: expected a number, got 'down'");
}

TEST_CASE("fewer actuated than passive joints is an error (r < p)", "[spec][errors]") {
  const std::string r_less_p =
      replaced(kValid, "    actuated: true\n    torque_limit: 5.0\n", "    actuated: false\n");
  CHECK(spec_error_of(r_less_p) ==
        "robot.yaml:4:3: error: joints: fewer actuated than passive joints (r = 0, p = 2): r >= p "
        "is needed to control the passive joints (Arai and Tachi, 1991)");
}

TEST_CASE("an arm needs at least two joints", "[spec][errors]") {
  const std::string one = R"(name: one
joints:
  - {name: a, actuated: true, link: {mass: 1, inertia: 1, length: 1, com: 0.5}}
)";
  CHECK(spec_error_of(one) ==
        "robot.yaml:3:3: error: joints: an underactuated arm needs n >= 2 joints, got 1");
}

TEST_CASE("control names must be joints, and q_c must be complete", "[spec][errors]") {
  CHECK(spec_error_of(kValid + "control:\n  controlled: [q3]\n") ==
        "robot.yaml:13:16: error: control.controlled[0]: 'q3' is not a joint of this robot");
  CHECK(spec_error_of(kValid + "control:\n  controlled: [q1]\n") ==
        "robot.yaml:13:15: error: control.controlled: must contain every passive joint; 'q2' is "
        "missing");
  CHECK(spec_error_of(kValid + "control:\n  controlled: [q1, q2]\n") ==
        "robot.yaml:13:15: error: control.controlled: must list r = 1 joints (one per actuator), "
        "got 2");
  CHECK(spec_error_of(kValid + "control:\n  speed: 2\n") ==
        "robot.yaml:13:3: error: control.speed: unknown key 'speed' (allowed: controlled, "
        "cartesian)");
}

TEST_CASE("cartesian coordinates are checked", "[spec][errors]") {
  CHECK(spec_error_of(kValid + "control:\n  cartesian: [phi]\n") ==
        "robot.yaml:13:15: error: control.cartesian[0]: 'phi' is not a task coordinate of an n = "
        "2 arm (one of: x, y)");
  CHECK(spec_error_of(kValid + "control:\n  cartesian: [z]\n") ==
        "robot.yaml:13:15: error: control.cartesian[0]: 'z' is not a task coordinate of an n = 2 "
        "arm (one of: x, y)");
  const RobotSpec s = parse_robot_spec(kValid + "control:\n  cartesian: [y]\n", "robot.yaml");
  CHECK(s.cartesian == std::vector<int>{1});
}

TEST_CASE("cartesian with n > 3 is an error", "[spec][errors]") {
  const std::string four = R"(name: four
joints:
  - {name: a, actuated: true, link: {mass: 1, inertia: 1, length: 1, com: 0.5}}
  - {name: b, actuated: true, link: {mass: 1, inertia: 1, length: 1, com: 0.5}}
  - {name: c, actuated: true, link: {mass: 1, inertia: 1, length: 1, com: 0.5}}
  - {name: d, actuated: false, link: {mass: 1, inertia: 1, length: 1, com: 0.5}}
control:
  cartesian: [x, y, phi]
)";
  CHECK(spec_error_of(four) ==
        "robot.yaml:8:3: error: control.cartesian: the Cartesian law needs n <= 3 task "
        "coordinates (x, y, phi), this robot has n = 4");
}

TEST_CASE("YAML syntax errors and unreadable files name the place", "[spec][errors]") {
  CHECK(spec_error_of("name: [unclosed\n") ==
        "robot.yaml:2:1: error: invalid YAML: end of sequence flow not found");
  CHECK(spec_error_of("") == "robot.yaml:1:1: error: the file is empty (expected a YAML map)");
  CHECK(spec_error_of("# only a comment\n\n") ==
        "robot.yaml:1:1: error: the file is empty (expected a YAML map)");
  CHECK(spec_error_of("~\n") == "robot.yaml:1:1: error: expected a map, got nothing");
  CHECK(spec_error_of("- 1\n- 2\n") == "robot.yaml:1:1: error: expected a map, got a sequence");
  try {
    underact::description::load_robot_spec("/nonexistent/robot.yaml");
    FAIL("no error");
  } catch (const SpecError& e) {
    CHECK(std::string(e.what()) == "/nonexistent/robot.yaml: error: cannot open file");
  }
}
