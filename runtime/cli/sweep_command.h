// `underact sweep SWEEP.yaml [--out DIR] [--threads N] [--resume] [--journal-block N]`
// (docs/sweep.md): runs a sweep's cases in parallel (and across MPI ranks under mpirun), with a
// journal in DIR to resume from, and writes DIR/cases.csv, DIR/summary.json and the figures in
// DIR/figures/. Bad input (the sweep file, a value a scenario rejects, --out, a journal of another
// sweep) is exit 2 with nothing written; a case that fails at run time is recorded as failed.
#pragma once

#include <ostream>
#include <string>

namespace underact::cli {

struct SweepCommandOptions {
  std::string sweep_path;
  std::string out_dir;  ///< default: runs/NAME
  int threads = 0;      ///< 0: every core (under MPI: the cores / the ranks here)
  bool resume = false;
  int journal_block = 64;           ///< cases per journal block
  std::string gnuplot = "gnuplot";  ///< draws the figures (if the sweep asks for any)
};

/// Runs the command; prints one line of counts to `out` (rank 0). Returns the exit code.
int run_sweep_command(const SweepCommandOptions& options, std::ostream& out);

}  // namespace underact::cli
