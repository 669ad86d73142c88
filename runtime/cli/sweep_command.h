// `underact sweep SWEEP.yaml [--out DIR] [--threads N] [--resume] [--journal-block N]`
// (docs/sweep.md): runs a sweep's cases in parallel (and across MPI ranks under mpirun), with a
// journal in DIR to resume from, and writes DIR/cases.csv, DIR/summary.json and the figures in
// DIR/figures/. Bad input (the sweep file, a value a scenario rejects, --out, a journal of another
// sweep) is exit 2 with nothing written; a case that fails at run time is recorded as failed.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

#include "runtime/sweep/runner.h"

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

/// `--threads` (0 or more) and `--journal-block` (1 or more), else a UsageError.
void check_run_options(int threads, int journal_block);
/// Throws report::GnuplotMissing when `gnuplot` cannot be found (`who_needs` says who needs it,
/// with its verb: "the sweep's figures need").
void check_gnuplot(const std::string& gnuplot, const std::string& who_needs);
/// Runs the cases of `sweep` as `underact sweep` does, with the journal in `dir` (created):
/// every case's scenario checked first, then threads (0: every core, under MPI shared by the
/// ranks of this machine), the ranks of `mpi` (or null), `--resume`.
sweep::SweepRun run_cases(const sweep::Sweep& sweep, const std::filesystem::path& dir, int threads,
                          bool resume, int journal_block, sweep::Transport* mpi);
/// Runs `body` with the MPI ranks of the job when launched by mpirun (else null): bad input is
/// exit 2 on every rank (rank 0 says why), another failure on one rank aborts the job.
int with_ranks(const std::function<int(sweep::Transport*)>& body);

}  // namespace underact::cli
