#include "runtime/cli/score_command.h"

#include <fmt/format.h>

#include <filesystem>

#include "runtime/cli/cli_error.h"
#include "runtime/cli/out_dir.h"
#include "runtime/cli/sweep_command.h"
#include "runtime/io/write_file.h"
#include "runtime/report/score_figures.h"
#include "runtime/sweep/outputs.h"
#include "runtime/sweep/score.h"

namespace underact::cli {

namespace fs = std::filesystem;
using io::write_atomically;

namespace {

int run(const ScoreCommandOptions& o, sweep::Transport* mpi, std::ostream& out) {
  const int rank = mpi ? mpi->rank() : 0;
  check_run_options(o.threads, o.journal_block);
  if (o.scenarios.empty()) throw UsageError("give at least one scenario");
  const sweep::Score sc = sweep::load_score(o.scenarios, o.criteria);
  const fs::path dir = o.out_dir.empty() ? check_out_dir("runs/score-" + sc.name, "output folder")
                                         : check_out_dir(o.out_dir, "--out");
  if (rank == 0) check_gnuplot(o.gnuplot, "the score's figures need");
  const sweep::SweepRun run = run_cases(sc.sweep, dir, o.threads, o.resume, o.journal_block, mpi);
  if (rank != 0) return kExitOk;
  const io::Json score = sweep::score_json(sc, run.results);
  const std::string json = io::dump(score) + '\n', csv = sweep::score_csv(score);
  const std::string cases = sweep::csv_text(sweep::case_table(sc.sweep, run.results));
  write_atomically(dir / "cases.csv", [&](std::ostream& f) { f << cases; });
  write_atomically(dir / "score.csv", [&](std::ostream& f) { f << csv; });
  write_atomically(dir / "score.json", [&](std::ostream& f) { f << json; });
  const fs::path figures = dir / "figures";
  std::vector<std::string> scripts;
  for (const report::Figure& fig : report::score_figures(score, figures)) {
    scripts.push_back(fig.name + ".gp");
    write_atomically(figures / scripts.back(),
                     [&](std::ostream& f) { f << report::gnuplot_script(fig); });
  }
  report::run_gnuplot(figures, scripts, o.gnuplot);
  std::string totals;
  for (const io::Json& s : score["scenarios"])
    totals += fmt::format("{}{} {:.3f}", totals.empty() ? "" : ", ", s["name"].get<std::string>(),
                          s["total"].get<double>());
  out << fmt::format("underact score: {} runs ({} run now, {} from the journal{}): {}; score: {}\n",
                     run.results.size(), run.ran, run.resumed,
                     mpi ? fmt::format(", {} ranks", mpi->size()) : "", totals,
                     (dir / "score.json").string());
  return kExitOk;
}

}  // namespace

int run_score_command(const ScoreCommandOptions& o, std::ostream& out) {
  return with_ranks([&](sweep::Transport* mpi) { return run(o, mpi, out); });
}

}  // namespace underact::cli
