// The frames of a URDF arm: a pose as an isometry; and a horizontal arm's values in the plane
// of motion (description/plane.h, tested in plane_test.cc).
#include "description/urdf_frames.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "description/units.h"
#include "tests/description/urdf_test_support.h"

using namespace underact::description;
using namespace underact::description::urdf_import;
using namespace underact::testing;
using underact::kPi;

TEST_CASE("a URDF pose as an isometry, and a pose with a NaN not finite", "[urdf]") {
  urdf::Pose p;
  p.position = urdf::Vector3(1.0, 2.0, 3.0);
  p.rotation.setFromRPY(0.0, 0.0, kPi / 2);
  CHECK(finite(p));
  CHECK((to_isometry(p) * Vector3d(1.0, 0.0, 0.0)).isApprox(Vector3d(1.0, 3.0, 3.0)));
  p.position.y = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(finite(p));
}

TEST_CASE("a horizontal arm: no gravity in its plane, the base frame the world's x and y",
          "[urdf]") {
  RobotSpec s = parse_urdf(kTwoLink, "a.urdf");
  CHECK(s.gravity == std::array<double, 2>{0.0, 0.0});
  CHECK(s.joints[0].zero_offset == 0.0);
  CHECK(s.joints[1].link.length == 0.2);
  // Joint 1's origin turned by 0.5 about z: link 1 starts at 0.5 rad from the base x axis.
  s = parse_urdf(replaced(kTwoLink, "<axis xyz=\"0 0 1\"/>\n  </joint>\n  <link name=\"l1\">",
                          "<origin rpy=\"0 0 0.5\"/><axis xyz=\"0 0 1\"/>\n  </joint>\n  <link "
                          "name=\"l1\">"),
                 "a.urdf");
  CHECK(s.joints[0].zero_offset == Approx(0.5).margin(1e-15));
  CHECK(s.joints[1].zero_offset == 0.0);
}
