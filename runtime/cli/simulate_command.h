// `underact simulate SCENARIO [--out DIR]` (docs/cli.md): one run; writes DIR/trajectory.csv and
// DIR/summary.json, each through a temporary file renamed into place once the run has
// succeeded, so bad input (exit 2) or a failure leaves nothing half-written. A run that does
// not converge says why on stderr (summary.json's `diagnosis`) and, with
// --require-convergence, exits 3. With --animate it then draws the run as DIR/motion.gif
// (report/animation.h; its script and data beside it: motion.gp, motion.dat); without gnuplot on
// PATH that fails (exit 1) after the other files are written.
#pragma once

#include <ostream>
#include <string>

namespace underact::cli {

struct SimulateOptions {
  std::string scenario_path;
  std::string out_dir;  ///< empty: runs/NAME (NAME the scenario's name)
  std::string backend;  ///< "numeric", "generated", or empty: generated where it can be had
  bool require_convergence = false;  ///< exit 3 when the run does not converge
  bool animate = false;              ///< also draw DIR/motion.gif (gnuplot)
};

/// Runs the command, prints summary.json to `out` and, for a run that did not converge, its
/// diagnosis to `err` ("underact simulate: NAME did not converge: …"); returns the exit code
/// (kExitNotConverged for such a run under --require-convergence, else kExitOk). Throws
/// description::SpecError on bad input.
int run_simulate(const SimulateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace underact::cli
