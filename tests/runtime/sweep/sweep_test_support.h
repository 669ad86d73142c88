// Tiny sweeps for the sweep tests: J1 (and J1-PID) shortened to a fraction of a second by an
// axis on duration_s, written into a temporary folder.
#pragma once

#include <string>

#include "tests/support/run_command.h"

namespace underact::testing {

/// A sweep file's first line: J1 is the scenario.
inline const std::string kJ1 = "scenario: " + kScenarios + "J1.yaml\n";

/// Writes `body` (axes, figures, ...) under a `scenario:`/`scenarios:` line into DIR/NAME.yaml and
/// returns its path.
inline std::string write_sweep(const std::string& dir, const std::string& name,
                               const std::string& body) {
  const std::string path = dir + "/" + name + ".yaml";
  write_file(path, body);
  return path;
}

/// A grid of 3 x 2 short J1 runs and 3 random initial poses: 18 cases.
inline std::string small_sweep(const std::string& dir) {
  return write_sweep(dir, "small",
                     "scenario: " + kScenarios +
                         "J1.yaml\n"
                         "axes:\n"
                         "  - key: duration_s\n"
                         "    values: [0.3]\n"
                         "  - key: delta\n"
                         "    range: {from: 0.8, to: 1.2, steps: 3}\n"
                         "  - keys: [friction.viscous, friction.coulomb]\n"
                         "    label: friction_scale\n"
                         "    scale: [1, 10]\n"
                         "  - key: initial_deg[1]\n"
                         "    uniform: [80, 100]\n"
                         "samples: 3\n"
                         "seed: 11\n");
}

}  // namespace underact::testing
