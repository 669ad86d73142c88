// Random robot specs: n joints with a random passive set (r >= p) and a random q_c / x_a.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "description/robot_spec.h"
#include "description/units.h"
#include "tests/support/random_arm.h"

namespace underact::testing {

/// A valid spec with n joints: p in 0..floor(n/2) passive joints at random places, q_c the
/// passive joints and r - p random actuated ones in random order, x_a random (n <= 3).
/// Link values are placeholders: tests pair it with RandomArm::params(spec).
/// With `general`, the general geometry (docs/spec.md, "Frames"): random axis signs (at least
/// one -1), and each kind of offset (zero offsets, across offsets of the next joint, of the COM)
/// present or not at random, at least one present; RandomArm::params(spec) draws values for them.
inline description::RobotSpec random_spec(RandomArm& rnd, int n, int min_passive = 1,
                                          bool general = false) {
  description::RobotSpec s;
  s.file = "random.yaml";
  s.name = fmt::format("rand{}", n);
  const int p = rnd.integer(std::min(min_passive, n / 2), n / 2);
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rnd.integer(0, i)]);
  s.joints.resize(n);
  for (int i = 0; i < n; ++i) {
    s.joints[i].name = fmt::format("q{}", i + 1);
    s.joints[i].link = {1.0, 0.1, 1.0, 0.5};
  }
  for (int k = 0; k < p; ++k) s.joints[order[k]].actuated = false;
  std::vector<int> act = s.actuated_joints();
  for (int i = static_cast<int>(act.size()) - 1; i > 0; --i)
    std::swap(act[i], act[rnd.integer(0, i)]);
  const int r = n - p;
  for (int k = 0; k < r - p; ++k) s.controlled.push_back(act[k]);
  for (int j : s.passive_joints()) s.controlled.push_back(j);
  for (int i = r - 1; i > 0; --i) std::swap(s.controlled[i], s.controlled[rnd.integer(0, i)]);
  if (n <= 3) {
    std::vector<int> coords(n);
    for (int c = 0; c < n; ++c) coords[c] = c;
    for (int i = n - 1; i > 0; --i) std::swap(coords[i], coords[rnd.integer(0, i)]);
    s.cartesian.assign(coords.begin(), coords.begin() + r);
  }
  if (general) {
    for (auto& j : s.joints) j.axis = rnd.integer(0, 1) ? 1 : -1;
    s.joints[rnd.integer(0, n - 1)].axis = -1;
    int kinds = rnd.integer(1, 7);  // a non-empty subset of the three kinds
    for (auto& j : s.joints) {      // placeholders, non-zero where the kind is present
      if (kinds & 1) j.zero_offset = 0.5;
      if (kinds & 2) j.link.length_across = 0.1;
      if (kinds & 4) j.link.com_across = 0.1;
    }
  }
  return s;
}

/// A spatial spec as YAML text in its spatial form (docs/spec.md, "Spatial arms") that loads
/// back to it to within rounding of the rotations' degrees.
inline std::string spatial_spec_yaml(const description::RobotSpec& s) {
  auto g = [](double v) { return fmt::format("{:.17g}", v); };
  auto v3 = [&](const std::array<double, 3>& v) {
    return fmt::format("[{}, {}, {}]", g(v[0]), g(v[1]), g(v[2]));
  };
  auto frame = [&](const description::Transform& t) {
    const auto& R = t.rotation;  // rpy of R = Rz(yaw) Ry(pitch) Rx(roll), row-major
    const double roll = std::atan2(R[7], R[8]), pitch = std::asin(-R[6]),
                 yaw = std::atan2(R[3], R[0]);
    return fmt::format("{{xyz: {}, rpy_deg: [{}, {}, {}]}}", v3(t.xyz), g(roll * kDegPerRad),
                       g(pitch * kDegPerRad), g(yaw * kDegPerRad));
  };
  std::string y = fmt::format("name: {}\ngravity: {}\ntip: {}\njoints:\n", s.name, v3(s.gravity3),
                              frame(s.tip));
  for (const auto& j : s.joints) {
    const auto& sp = j.spatial;
    const bool prismatic = sp.type == description::JointType::prismatic;
    y += fmt::format("  - name: {}\n    actuated: {}\n    type: {}\n    origin: {}\n    axis: {}\n",
                     j.name, j.actuated ? "true" : "false", prismatic ? "prismatic" : "revolute",
                     frame(sp.origin), v3(sp.axis));
    if (prismatic) y += "    limits: [-0.5, 0.5]\n";
    const auto& I = sp.inertia;
    y += fmt::format(
        "    link: {{mass: {}, com: {}, inertia: {{ixx: {}, ixy: {}, ixz: {}, iyy: {}, iyz: {}, "
        "izz: {}}}}}\n",
        g(j.link.mass), v3(sp.com), g(I[0]), g(I[1]), g(I[2]), g(I[3]), g(I[4]), g(I[5]));
  }
  return y;
}

/// `s` as YAML text (docs/spec.md) that loads back to it (the zero offsets to within rounding
/// of their degrees), for what reads a spec file (underact-gen, the kernel cache, the CLI).
inline std::string spec_yaml(const description::RobotSpec& s) {
  auto g = [](double v) { return fmt::format("{:.17g}", v); };
  std::string y = fmt::format("name: {}\ngravity: [{}, {}]\njoints:\n", s.name, g(s.gravity[0]),
                              g(s.gravity[1]));
  for (const auto& j : s.joints) {
    y += fmt::format("  - name: {}\n    actuated: {}\n    axis: {}\n    zero_offset_deg: {}\n",
                     j.name, j.actuated ? "true" : "false", j.axis, g(j.zero_offset * kDegPerRad));
    if (j.torque_limit) y += fmt::format("    torque_limit: {}\n", g(*j.torque_limit));
    y += fmt::format("    link: {{mass: {}, inertia: {}, length: [{}, {}], com: [{}, {}]}}\n",
                     g(j.link.mass), g(j.link.inertia), g(j.link.length), g(j.link.length_across),
                     g(j.link.com), g(j.link.com_across));
  }
  std::string qc, xa;
  for (int i : s.controlled) qc += (qc.empty() ? "" : ", ") + s.joints[i].name;
  for (int c : s.cartesian)
    xa += (xa.empty() ? "" : ", ") + std::string(description::task_coordinate_name(c));
  y += fmt::format("control:\n  controlled: [{}]\n", qc);
  if (!xa.empty()) y += fmt::format("  cartesian: [{}]\n", xa);
  return y;
}

/// The spec with the values of `p` (RandomArm::params(spec)), for what reads the spec's values
/// (the generator's defaults, the MJCF export).
inline description::RobotSpec with_values(description::RobotSpec s, const model::Params& p) {
  for (int i = 0; i < s.dof(); ++i) {
    auto& j = s.joints[static_cast<std::size_t>(i)];
    j.link = {p.mass[i], p.inertia[i], p.length[i], p.com[i], p.length_across[i], p.com_across[i]};
    j.axis = static_cast<int>(p.axis[i]);
    j.zero_offset = p.zero_offset[i];
  }
  s.gravity = {p.gravity.x(), p.gravity.y()};
  return s;
}

}  // namespace underact::testing
