// The coupling check on arms whose answer is known: a passive link balanced on its joint with a
// tiny inertia (its M_pd is constant and tiny: flagged everywhere), an arm whose M_pd vanishes
// at a configuration worked out by hand, and the 3-link middle-passive arm of examples/common,
// where q_c = (elbow, wrist) converges and the default (shoulder, elbow) does not.
#include "runtime/model/coupling.h"

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "description/robot_spec.h"
#include "runtime/model/numeric_model.h"

using namespace underact;
using description::parse_robot_spec;

namespace {

/// Two links, joint 2 passive, its COM on its joint axis (com 0) with inertia I2.
description::RobotSpec balanced_two_link(double I2) {
  return parse_robot_spec(fmt::format(R"(name: balanced
joints:
  - name: a
    actuated: true
    link: {{mass: 1.0, inertia: 0.03, length: 0.3, com: 0.15}}
  - name: p
    actuated: false
    link: {{mass: 0.5, inertia: {}, length: 0.2, com: 0.0}}
)",
                                      I2),
                          "balanced.yaml");
}

}  // namespace

TEST_CASE("a passive link balanced on its joint is weakly coupled everywhere", "[coupling]") {
  // M_12 = M_22 = I2 and M_11 = I1 + m1 lc1^2 + I2 + m2 l1^2 for every q (com 0), so the index
  // |M_12| / sqrt(M_11 M_22) = sqrt(I2 / M_11) is a constant: 0.00322 for I2 = 1e-6.
  const double I2 = 1e-6, M11 = 0.03 + 1.0 * 0.15 * 0.15 + I2 + 0.5 * 0.3 * 0.3;
  const auto spec = balanced_two_link(I2);
  const model::CouplingReport rep =
      model::check_coupling(spec, model::Params::from_spec(spec), {500, 1});
  REQUIRE(rep.joint.size() == 1);
  const coupling::CouplingStats& s = rep.joint[0].stats;
  // CRBA forms M_12 = I2 as I2 + m2 |p2|^2 - m2 p2.p2, a cancellation of 0.045 against 1e-6:
  // about 1e-16 x 0.045 / 1e-6 = 5e-12 relative, so 1e-9 here.
  CHECK(s.min == Approx(std::sqrt(I2 / M11)).epsilon(1e-9));
  CHECK(s.median == Approx(std::sqrt(I2 / M11)).epsilon(1e-9));
  CHECK(s.near_singular == 1.0);
  CHECK(s.weak());
  // The Cartesian law (12) cannot move x_p with it either, for either choice of x_a.
  REQUIRE(rep.cartesian.size() == 2);
  for (const model::CouplingChoice& c : rep.cartesian) CHECK(c.stats.weak());
  // The paper's U-ARM (uarm2's links, COM 0.25 m out) is not weak.
  const auto uarm = parse_robot_spec(R"(name: u
joints:
  - {name: q1, actuated: true, link: {mass: 1.06, inertia: 0.031, length: 0.26, com: 0.12}}
  - {name: q2, actuated: false, link: {mass: 0.29, inertia: 0.020, length: 0.29, com: 0.25}}
)",
                                     "u.yaml");
  CHECK(
      !model::check_coupling(uarm, model::Params::from_spec(uarm), {500, 1}).joint[0].stats.weak());
}

TEST_CASE("M_pd vanishes where the hand calculation says, and the check counts it", "[coupling]") {
  // Joint 3 passive, q_d = q2 (q_c = (q1, q3)): M_32 = I3 + m3 lc3^2 + m3 l2 lc3 cos q3, zero at
  // cos q3 = -(I3 + m3 lc3^2) / (m3 l2 lc3) = -(0.002 + 0.5 * 0.01) / (0.5 * 0.3 * 0.1) = -0.4667.
  const auto spec = parse_robot_spec(R"(name: t
joints:
  - {name: q1, actuated: true, link: {mass: 1.0, inertia: 0.03, length: 0.3, com: 0.15}}
  - {name: q2, actuated: true, link: {mass: 1.0, inertia: 0.03, length: 0.3, com: 0.15}}
  - {name: q3, actuated: false, link: {mass: 0.5, inertia: 0.002, length: 0.2, com: 0.1}}
)",
                                     "t.yaml");
  const model::Params params = model::Params::from_spec(spec);
  model::NumericData d(3);
  Eigen::MatrixXd M(3, 3);
  const double q3 = std::acos(-(0.002 + 0.5 * 0.01) / (0.5 * 0.3 * 0.1));
  mass_matrix(params, d, Eigen::Vector3d(0.4, -1.0, q3), M);
  CHECK(coupling::joint_coupling_index(M, {2}, {1}) < 1e-14);
  const model::CouplingReport rep = model::check_coupling(spec, params);
  REQUIRE(rep.joint.size() == 2);
  REQUIRE(rep.joint[0].driving == std::vector<int>{1});
  const coupling::CouplingStats& s = rep.joint[0].stats;
  CHECK(s.min < 0.01);
  CHECK(s.near_singular > 0.0);
}

TEST_CASE("the 3-link middle-passive arm ranks q_c = (wrist, elbow) first", "[coupling]") {
  const auto spec = description::load_robot_spec(UNDERACT_SOURCE_DIR "/examples/common/myarm.yaml");
  const model::CouplingReport rep = model::check_coupling(spec, model::Params::from_spec(spec));
  REQUIRE(rep.joint.size() == 2);
  const model::CouplingChoice& best = rep.joint[rep.joint_rank[0]];
  CHECK(best.controlled == std::vector<int>{2, 1});  // wrist, elbow (passive joints last)
  CHECK(best.driving == std::vector<int>{0});
  CHECK(rep.joint[rep.joint_rank[1]].driving == std::vector<int>{2});
  // The same samples give the same numbers; another seed other samples.
  const model::CouplingReport again = model::check_coupling(spec, model::Params::from_spec(spec));
  CHECK(again.joint[0].stats.p5 == rep.joint[0].stats.p5);
  const model::CouplingReport other =
      model::check_coupling(spec, model::Params::from_spec(spec), {2000, 7});
  CHECK(other.joint[0].stats.p5 != rep.joint[0].stats.p5);
  // The index does not depend on delta (M scales with the masses and inertias).
  const model::CouplingReport scaled =
      model::check_coupling(spec, model::Params::from_spec(spec).scaled(1.3));
  CHECK(scaled.joint[0].stats.p5 == Approx(rep.joint[0].stats.p5).epsilon(1e-12));
}

TEST_CASE("joint limits bound the sampled ranges", "[coupling]") {
  // The balanced arm's index is constant, so use the hand case: with q3 limited to
  // [-20, 20] deg, cos q3 > 0 and M_32 stays well away from zero.
  const auto spec = parse_robot_spec(R"(name: t
joints:
  - {name: q1, actuated: true, link: {mass: 1.0, inertia: 0.03, length: 0.3, com: 0.15}}
  - {name: q2, actuated: true, link: {mass: 1.0, inertia: 0.03, length: 0.3, com: 0.15}}
  - {name: q3, actuated: false, limits_deg: [-20, 20],
     link: {mass: 0.5, inertia: 0.002, length: 0.2, com: 0.1}}
)",
                                     "t.yaml");
  const model::CouplingReport rep = model::check_coupling(spec, model::Params::from_spec(spec));
  REQUIRE(rep.joint[0].driving == std::vector<int>{1});
  INFO(rep.joint[0].stats.min);
  CHECK(rep.joint[0].stats.min > 0.5);
  CHECK(rep.joint[0].stats.near_singular == 0.0);
}
