// The MJCF writer's text: names escaped for XML, a comment without "--", the general geometry's
// attributes only where the spec has them (MuJoCo's reading of it:
// tests/runtime/cli/export_test.cc).
#include "description/mjcf.h"

#include <catch2/catch.hpp>

using namespace underact::description;

TEST_CASE("MJCF text: escaped names, a valid comment, geometry attributes where used",
          "[description][mjcf]") {
  RobotSpec s = parse_robot_spec(R"(name: arm
joints:
  - {name: "a&b<c>\"d'", actuated: true, link: {mass: 1, inertia: 0.1, length: 0.5, com: 0.2}}
  - {name: "e--f", actuated: false, link: {mass: 1, inertia: 0.1, length: 0.5, com: 0.2}}
)",
                                 "dir--x/arm.yaml");
  std::string xml = mjcf_model(s);
  CHECK(xml.find(R"(<joint name="a&amp;b&lt;c&gt;&quot;d&apos;" type="hinge" axis="0 0 1")") !=
        std::string::npos);
  const std::size_t open = xml.find("<!--"), close = xml.find("-->");
  REQUIRE(open != std::string::npos);
  REQUIRE(close != std::string::npos);
  CHECK(xml.substr(open + 4, close - open - 4).find("--") == std::string::npos);
  // The paper's geometry: no rotations, points on the links' x axes.
  CHECK(xml.find("euler") == std::string::npos);
  CHECK(xml.find(R"(<body name="link2" pos="0.5 0 0">)") != std::string::npos);
  CHECK(xml.find(R"(<inertial pos="0.2 0 0" mass="1")") != std::string::npos);
  CHECK(xml.find("<motor name=\"a&amp;b") != std::string::npos);
  CHECK(xml.find("<motor name=\"e--f") == std::string::npos);  // passive: no motor
  // Axis -1, a zero offset and across offsets.
  s.joints[1].axis = -1;
  s.joints[1].zero_offset = 0.25;
  s.joints[0].link.length_across = 0.125;
  s.joints[1].link.com_across = -0.5;
  xml = mjcf_model(s);
  CHECK(xml.find(R"(<body name="link2" pos="0.5 0.125 0" euler="0 0 0.25">)") != std::string::npos);
  CHECK(xml.find(R"(type="hinge" axis="0 0 -1")") != std::string::npos);
  CHECK(xml.find(R"(<inertial pos="0.2 -0.5 0" mass="1")") != std::string::npos);
}
