// `underact simulate SCENARIO [--out DIR]` (design §6): one run; writes DIR/trajectory.csv and
// DIR/summary.json, each through a temporary file renamed into place once the run has
// succeeded, so bad input (exit 2) or a failure leaves nothing half-written.
#pragma once

#include <ostream>
#include <string>

namespace underact::cli {

struct SimulateOptions {
  std::string scenario_path;
  std::string out_dir;  ///< empty: runs/NAME (NAME the scenario's name)
  std::string backend;  ///< "numeric", "generated", or empty: generated where it can be had
};

/// Runs the command and prints summary.json to `out`; throws description::SpecError on bad input.
void run_simulate(const SimulateOptions& options, std::ostream& out);

}  // namespace underact::cli
