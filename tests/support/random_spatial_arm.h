// Random spatial arms and their states for property tests (deterministic: a fixed seed per
// test), as RobotSpecs (docs/spatial.md): the random part of every spatial model test.
#pragma once

#include <fmt/format.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "description/robot_spec.h"
#include "description/units.h"
#include "runtime/model/params.h"
#include "tests/support/random_arm.h"

namespace underact::testing {

/// What random_spatial_arm draws besides its fixed ranges.
struct SpatialArmOptions {
  double prismatic = 0.3;      ///< the chance that a joint is prismatic
  bool random_gravity = true;  ///< a random gravity3 up to 10 m/s², else the default
  bool friction = false;       ///< random viscous and Coulomb friction on every joint
};

/// A random unit vector (uniform on the sphere: a uniform point of the unit ball, normalised).
inline Eigen::Vector3d random_unit(RandomArm& rnd) {
  for (;;) {
    const Eigen::Vector3d u(rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(-1, 1));
    const double r = u.norm();
    if (r > 0.1 && r <= 1.0) return u / r;
  }
}

/// A random rotation (uniform: a uniform unit quaternion, from a uniform point of the 4-ball).
inline Eigen::Matrix3d random_rotation(RandomArm& rnd) {
  for (;;) {
    Eigen::Vector4d u(rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(-1, 1),
                      rnd.uniform(-1, 1));
    const double r = u.norm();
    if (r > 0.1 && r <= 1.0)
      return Eigen::Quaterniond(u[0] / r, u[1] / r, u[2] / r, u[3] / r).toRotationMatrix();
  }
}

/// A random transform: a random rotation, the translation within ±0.5 m per component.
inline description::Transform random_transform(RandomArm& rnd) {
  description::Transform t;
  const Eigen::Matrix3d R = random_rotation(rnd);
  for (int r = 0; r < 3; ++r) {
    t.xyz[r] = rnd.uniform(-0.5, 0.5);
    for (int c = 0; c < 3; ++c) t.rotation[3 * r + c] = R(r, c);
  }
  return t;
}

/// A random spatial arm of n joints: random unit axes and origins, some prismatic joints,
/// masses 0.1–3 kg, COMs within ±0.3 m, inertia tensors R diag(I1, I2, I3) Rᵀ of a random R and
/// principal moments 0.002–0.1 kg·m² with the triangle inequality's margin (each at most 90% of
/// the other two's sum), a random tip frame; every joint actuated but the second (the
/// dynamics do not care which are).
inline description::RobotSpec random_spatial_arm(RandomArm& rnd, int n,
                                                 const SpatialArmOptions& o = {}) {
  description::RobotSpec s;
  s.file = "random";
  s.name = "spatial";
  s.spatial = true;
  for (int i = 0; i < n; ++i) {
    description::JointSpec j;
    j.name = fmt::format("q{}", i + 1);
    j.actuated = i != 1;
    j.link.mass = rnd.uniform(0.1, 3.0);
    if (o.friction) j.friction = {rnd.uniform(0.0, 0.5), rnd.uniform(0.0, 0.5)};
    auto& sp = j.spatial;
    sp.type = rnd.uniform(0, 1) < o.prismatic ? description::JointType::prismatic
                                              : description::JointType::revolute;
    sp.origin = random_transform(rnd);
    const Eigen::Vector3d axis = random_unit(rnd);
    for (int k = 0; k < 3; ++k) {
      sp.axis[k] = axis[k];
      sp.com[k] = rnd.uniform(-0.3, 0.3);
    }
    const double a = rnd.uniform(0.002, 0.1), b = rnd.uniform(0.002, 0.1);
    const double c = std::abs(a - b) + rnd.uniform(0.1, 0.9) * (a + b - std::abs(a - b));
    const Eigen::Matrix3d R = random_rotation(rnd);
    const Eigen::Matrix3d I = R * Eigen::Vector3d(a, b, c).asDiagonal() * R.transpose();
    sp.inertia = {I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2)};
    s.joints.push_back(j);
  }
  s.tip = random_transform(rnd);
  if (o.random_gravity) {
    const Eigen::Vector3d g = rnd.uniform(0.0, 10.0) * random_unit(rnd);
    s.gravity3 = {g.x(), g.y(), g.z()};
  }
  return s;
}

/// Joint positions of a spatial arm: angles within ±pi, slides within ±0.5 m.
inline Eigen::VectorXd random_positions(RandomArm& rnd, const description::RobotSpec& s) {
  Eigen::VectorXd q(s.dof());
  for (int i = 0; i < s.dof(); ++i)
    q[i] = s.joints[i].spatial.type == description::JointType::prismatic ? rnd.uniform(-0.5, 0.5)
                                                                         : rnd.uniform(-kPi, kPi);
  return q;
}

/// A planar arm (planar Params, the general geometry) as a spatial spec: every axis ±z, link i's
/// frame at the previous link's (length, length_across, 0) turned by the zero offset about z,
/// the COM at (com, com_across, 0), the tip at the last link's (length, length_across, 0),
/// gravity in the x-y plane. The moments about x and y (which planar motion never excites)
/// equal the one about z.
inline description::RobotSpec planar_as_spatial(const model::Params& p) {
  description::RobotSpec s;
  s.file = "planar";
  s.name = "planar";
  s.spatial = true;
  for (int i = 0; i < p.dof(); ++i) {
    description::JointSpec j;
    j.name = fmt::format("q{}", i + 1);
    j.link.mass = p.mass[i];
    auto& sp = j.spatial;
    if (i > 0) sp.origin.xyz = {p.length[i - 1], p.length_across[i - 1], 0.0};
    const double c = std::cos(p.zero_offset[i]), sn = std::sin(p.zero_offset[i]);
    sp.origin.rotation = {c, -sn, 0.0, sn, c, 0.0, 0.0, 0.0, 1.0};
    sp.axis = {0.0, 0.0, p.axis[i]};
    sp.com = {p.com[i], p.com_across[i], 0.0};
    sp.inertia = {p.inertia[i], 0.0, 0.0, p.inertia[i], 0.0, p.inertia[i]};
    s.joints.push_back(j);
  }
  const int n = p.dof();
  s.tip.xyz = {p.length[n - 1], p.length_across[n - 1], 0.0};
  s.gravity3 = {p.gravity.x(), p.gravity.y(), 0.0};
  return s;
}

}  // namespace underact::testing
