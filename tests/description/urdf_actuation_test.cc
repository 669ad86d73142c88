// Actuation: the overlay's passive list over <ros2_control> over <transmission>, every joint
// actuated without any; a block naming a joint the URDF does not have is an error at it.
#include "description/urdf_actuation.h"

#include <catch2/catch.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tests/description/urdf_test_support.h"

using namespace underact::description;
using namespace underact::description::urdf_import;
using namespace underact::testing;

TEST_CASE("actuation of a document's joints: the overlay's list, else the URDF's blocks",
          "[urdf]") {
  const std::string transmission = replaced(kTwoLink, "</robot>", R"(
  <transmission name="t"><joint name="j2"/><actuator name="m"/></transmission>
</robot>)");
  const Document doc(transmission, "a.urdf");
  std::string source;
  CHECK(actuation(doc, {"j1", "j2"}, std::nullopt, source) == std::vector<bool>{false, true});
  CHECK(source.find("<transmission> <actuator>") != std::string::npos);
  // The overlay's passive list wins, and is its own source.
  source.clear();
  CHECK(actuation(doc, {"j1", "j2"}, parse_yaml("[j2]", "o.yaml"), source) ==
        std::vector<bool>{true, false});
  CHECK(source.empty());
  CHECK_THROWS_WITH(actuation(doc, {"j1", "j2"}, parse_yaml("[j2, j2]", "o.yaml"), source),
                    Catch::Contains("'j2' is listed twice"));
  const Document plain(kTwoLink, "a.urdf");
  CHECK(actuation(plain, {"j1", "j2"}, std::nullopt, source) == std::vector<bool>{true, true});
}

TEST_CASE("actuation: <ros2_control> over <transmission>, all actuated without either", "[urdf]") {
  CHECK(parse_urdf(kTwoLink, "a.urdf").passive_count() == 0);
  const std::string transmission = replaced(kTwoLink, "</robot>", R"(
  <transmission name="t"><joint name="j2"/><actuator name="m"/></transmission>
</robot>)");
  RobotSpec s = parse_urdf(transmission, "a.urdf");
  CHECK_FALSE(s.joints[0].actuated);
  CHECK(s.joints[1].actuated);
  const std::string both = replaced(transmission, "</robot>", R"(
  <ros2_control name="c"><joint name="j1"><command_interface name="effort"/></joint>
    <joint name="j2"><state_interface name="position"/></joint></ros2_control>
</robot>)");
  s = parse_urdf(both, "a.urdf");
  CHECK(s.joints[0].actuated);
  CHECK_FALSE(s.joints[1].actuated);
  CHECK(error_of(replaced(both, "<command_interface name=\"effort\"/>", "")) ==
        "arm.urdf:2:1: error: fewer actuated than passive joints (r = 0, p = 2): r >= p is needed "
        "to control the passive joints (Arai and Tachi, 1991) (passive: the joints without a "
        "<command_interface> in <ros2_control>; an overlay's passive: sets them)");
  CHECK(error_of(replaced(both, "<joint name=\"j2\"><state", "<joint name=\"jx\"><state")) ==
        "arm.urdf:33:5: error: <ros2_control> <joint name=\"jx\">: not a joint of this URDF");
}
