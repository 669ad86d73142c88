// A planar arm written in the spatial form reads as the planar arm it is (description/
// planar_form.h): its planar values where the spatial form is the planar one's image, the same
// M and b as the spatial model wherever its plane lies and whichever way its axes point, arms
// that are not planar left spatial, and the loader's use of it.
#include "description/planar_form.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "description/robot_spec.h"
#include "runtime/model/numeric_model.h"
#include "runtime/model/spatial_model.h"
#include "tests/support/random_spatial_arm.h"

using namespace underact;
using namespace underact::testing;
using description::planar_form;
using description::RobotSpec;

namespace {

std::array<double, 9> row_major(const Eigen::Matrix3d& m) {
  std::array<double, 9> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[3 * i + j] = m(i, j);
  return r;
}

Eigen::Matrix3d matrix(const std::array<double, 9>& r) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
}

}  // namespace

TEST_CASE("the spatial form of a planar arm reads back as that arm's planar values",
          "[spec][planar]") {
  RandomArm rnd(81);
  for (int n = 1; n <= 5; ++n) {
    model::Params p = rnd.general_params(n);  // axis signs, zero offsets, across offsets
    // Joint 1's axis is the plane's normal, +1 by definition (with -1 the same arm is seen from
    // the plane's other side: mirrored values, the same dynamics, tested below).
    p.axis[0] = 1;
    const auto planar = planar_form(planar_as_spatial(p));
    REQUIRE(planar);
    CHECK_FALSE(planar->spatial);
    const model::Params back = model::Params::from_spec(*planar);
    INFO("n = " << n);
    CHECK((back.axis - p.axis).cwiseAbs().maxCoeff() == 0.0);
    for (int i = 0; i < n; ++i)
      CHECK(std::remainder(back.zero_offset[i] - p.zero_offset[i], 2 * kPi) ==
            Approx(0.0).margin(1e-14));
    for (const auto field :
         {&model::Params::mass, &model::Params::inertia, &model::Params::length,
          &model::Params::length_across, &model::Params::com, &model::Params::com_across})
      CHECK(((back.*field) - (p.*field)).cwiseAbs().maxCoeff() <= 1e-14);
    CHECK((back.gravity - p.gravity).cwiseAbs().maxCoeff() <= 1e-14);
  }
}

TEST_CASE("a planar arm in any plane, its axes either way, has the spatial model's M and b",
          "[spec][planar]") {
  RandomArm rnd(82);
  for (int n = 1; n <= 6; ++n) {
    RobotSpec s = planar_as_spatial(rnd.general_params(n));
    // The whole arm turned into a random plane, and joints turned over (their axes then point
    // against the normal), out-of-plane offsets and COMs, inertias with products.
    const Eigen::Matrix3d Q =
        Eigen::Quaterniond(Eigen::Vector4d::Random().normalized()).toRotationMatrix();
    for (int i = 0; i < n; ++i) {
      auto& sp = s.joints[i].spatial;
      Eigen::Matrix3d r = matrix(sp.origin.rotation);
      if (i == 0) r = Q * r;
      if (rnd.uniform(0, 1) < 0.5) r = r * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX());
      sp.origin.rotation = row_major(r);
      sp.origin.xyz[2] = rnd.uniform(-0.2, 0.2);
      sp.com[2] = rnd.uniform(-0.1, 0.1);
      sp.inertia[1] = 0.1 * sp.inertia[0];   // ixy
      sp.inertia[2] = -0.1 * sp.inertia[0];  // ixz
    }
    s.tip.xyz[2] = rnd.uniform(-0.2, 0.2);
    const Eigen::Vector3d g = Q * Eigen::Vector3d(s.gravity3[0], s.gravity3[1], 0.0) +
                              2.0 * (Q * Eigen::Vector3d::UnitZ());  // and a normal part
    s.gravity3 = {g.x(), g.y(), g.z()};
    const auto planar = planar_form(s);
    REQUIRE(planar);
    const model::Params ps = model::Params::from_spec(s), pp = model::Params::from_spec(*planar);
    model::SpatialData d(n);
    model::NumericData pd(n);
    Eigen::MatrixXd M(n, n), Mp(n, n);
    Eigen::VectorXd b(n), bp(n);
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
      mass_matrix(ps, d, q, M);
      mass_matrix(pp, pd, q, Mp);
      bias(ps, d, q, qd, b);
      bias(pp, pd, q, qd, bp);
      INFO("n = " << n << ", state " << k);
      CHECK((M - Mp).cwiseAbs().maxCoeff() <= 1e-12 * M.cwiseAbs().maxCoeff());
      CHECK((b - bp).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + b.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("an arm the planar form cannot hold stays spatial", "[spec][planar]") {
  RandomArm rnd(83);
  const RobotSpec planar = planar_as_spatial(rnd.general_params(3));
  REQUIRE(planar_form(planar));
  RobotSpec s = planar;
  s.joints[1].spatial.type = description::JointType::prismatic;
  CHECK_FALSE(planar_form(s));
  // An axis 1e-3 rad off joint 1's is not parallel; 1e-5 rad is (kAxisParallelTolerance).
  for (const double tilt : {1e-3, 1e-5}) {
    s = planar;
    s.joints[2].spatial.axis = {std::sin(tilt), 0.0, std::cos(tilt) * s.joints[2].spatial.axis[2]};
    CHECK(planar_form(s).has_value() == (tilt < 1e-4));
  }
  // The next joint straight along the axis: a planar link of no length.
  s = planar;
  s.joints[2].spatial.origin.xyz = {0.0, 0.0, 0.3};
  CHECK_FALSE(planar_form(s));
}

TEST_CASE("the loader reads a planar arm in the spatial form as planar", "[spec][planar]") {
  // uarm2 (robots/uarm2.yaml) in the spatial form, gravity in its vertical plane.
  const RobotSpec s = description::parse_robot_spec(R"(
name: uarm2
gravity: [0, -9.81, 0]
joints:
  - name: q1
    actuated: true
    axis: [0, 0, 1]
    link: {mass: 1.06, com: [0.12, 0, 0], inertia: {ixx: 0.031, iyy: 0.031, izz: 0.031}}
  - name: q2
    actuated: false
    origin: {xyz: [0.26, 0, 0]}
    axis: [0, 0, 1]
    link: {mass: 0.29, com: [0.25, 0, 0], inertia: {ixx: 0.02, iyy: 0.02, izz: 0.02}}
tip: {xyz: [0.29, 0, 0]}
)",
                                                    "uarm2.yaml");
  const RobotSpec ref = description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
  CHECK_FALSE(s.spatial);
  CHECK(s.gravity == ref.gravity);
  REQUIRE(s.dof() == 2);
  for (int i = 0; i < 2; ++i) {
    const auto &a = s.joints[i].link, &b = ref.joints[i].link;
    CHECK(a.mass == b.mass);
    CHECK(a.inertia == b.inertia);
    CHECK(a.length == b.length);
    CHECK(a.com == b.com);
    CHECK(a.length_across == 0.0);
    CHECK(a.com_across == 0.0);
    CHECK(s.joints[i].axis == 1);
    CHECK(s.joints[i].zero_offset == 0.0);
    CHECK(s.joints[i].actuated == ref.joints[i].actuated);
  }
  CHECK(s.controlled == ref.controlled);
  CHECK(s.cartesian == ref.cartesian);
}
