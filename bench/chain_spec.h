// The chains that generate_bench times and the generator tests count: n links, every second
// joint passive (p = floor(n / 2)), plausible values that vary along the chain.
#pragma once

#include <fmt/format.h>

#include <string>

#include "description/robot_spec.h"

namespace underact::bench {

/// The robot spec text (YAML) of chainN.
inline std::string alternating_chain_yaml(int n) {
  std::string yaml = fmt::format("name: chain{}\ngravity: [0.0, -9.81]\njoints:\n", n);
  for (int i = 0; i < n; ++i)
    yaml += fmt::format(
        "  - {{name: q{}, actuated: {}, link: {{mass: {}, inertia: {}, length: {}, com: {}}}}}\n",
        i + 1, i % 2 ? "false" : "true", 1.0 + 0.1 * i, 0.02 + 0.001 * i, 0.3, 0.15);
  return yaml;
}

inline description::RobotSpec alternating_chain(int n) {
  return description::parse_robot_spec(alternating_chain_yaml(n), fmt::format("chain{}.yaml", n));
}

}  // namespace underact::bench
