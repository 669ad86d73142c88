// The partitions of a robot spec: actuated and passive joints (eq. 2), controlled and driving
// joints (eq. 5), active and passive task coordinates (eq. 9).
#include "runtime/model/partition.h"

#include <catch2/catch.hpp>
#include <vector>

using namespace underact;

TEST_CASE("the partitions of arm3: q_a, q_p, q_c, q_d and x_a, x_p", "[model][partition]") {
  // Joints 1 and 2 actuated, joint 3 passive; q_c = (q1, q3), x_a = (x, y).
  const description::RobotSpec spec =
      description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/arm3.yaml");
  const model::Partition part = model::Partition::from_spec(spec);
  CHECK(part.n == 3);
  CHECK(part.actuated == std::vector<int>{0, 1});  // eq. (2)
  CHECK(part.passive == std::vector<int>{2});
  CHECK(part.controlled == std::vector<int>{0, 2});  // eq. (5)
  CHECK(part.driving == std::vector<int>{1});
  CHECK(part.cartesian == std::vector<int>{0, 1});  // eq. (9)
  CHECK(part.cartesian_passive == std::vector<int>{2});
  CHECK(part.r() == 2);
  CHECK(part.p() == 1);
  CHECK(part.has_cartesian());
}

TEST_CASE("without task coordinates there is no x_p, and x_a keeps the spec's order",
          "[model][partition]") {
  description::RobotSpec spec =
      description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/arm3.yaml");
  spec.cartesian.clear();
  model::Partition part = model::Partition::from_spec(spec);
  CHECK_FALSE(part.has_cartesian());
  CHECK(part.cartesian_passive.empty());
  spec.cartesian = {2, 0};  // (phi, x): y is the passive coordinate
  part = model::Partition::from_spec(spec);
  CHECK(part.cartesian == std::vector<int>{2, 0});
  CHECK(part.cartesian_passive == std::vector<int>{1});
}
