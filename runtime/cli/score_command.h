// `underact score SCENARIO... [--criteria FILE] [--out DIR] [--threads N] [--resume]
// [--journal-block N]` (docs/score.md): a robustness score of each scenario's controller, each
// criterion of the criteria file (default: RealAIGym v2's, scores/realaigym-v2.yaml) varied alone
// over its range as one sweep (threads, MPI ranks, the journal and --resume as `underact sweep`),
// writing DIR/score.json, DIR/score.csv, DIR/cases.csv and the figures DIR/figures/score.png and
// curves.png. Bad input (the criteria file, a scenario, a value a scenario rejects, --out) is
// exit 2 with nothing written.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace underact::cli {

struct ScoreCommandOptions {
  std::vector<std::string> scenarios;
  std::string criteria;  ///< the criteria file
  std::string out_dir;   ///< default: runs/score-NAME (NAME: the criteria's)
  int threads = 0;       ///< 0: every core (under MPI: the cores / the ranks here)
  bool resume = false;
  int journal_block = 64;
  std::string gnuplot = "gnuplot";
};

/// Runs the command; prints each scenario's total and the paths to `out` (rank 0). Returns the
/// exit code.
int run_score_command(const ScoreCommandOptions& options, std::ostream& out);

}  // namespace underact::cli
