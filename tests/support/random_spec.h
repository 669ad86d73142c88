// Random robot specs: n joints with a random passive set (r >= p) and a random q_c / x_a.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "description/robot_spec.h"
#include "tests/support/random_arm.h"

namespace underact::testing {

/// A valid spec with n joints: p in 0..floor(n/2) passive joints at random places, q_c the
/// passive joints and r - p random actuated ones in random order, x_a random (n <= 3).
/// Link values are placeholders: tests pair it with RandomArm::params.
inline description::RobotSpec random_spec(RandomArm& rnd, int n, int min_passive = 1) {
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
  for (int i = static_cast<int>(act.size()) - 1; i > 0; --i) std::swap(act[i], act[rnd.integer(0, i)]);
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
  return s;
}

}  // namespace underact::testing
