#include "runtime/cli/sweep_command.h"

#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <iostream>
#include <thread>

#include "description/yaml_node.h"
#include "runtime/cli/cli_error.h"
#include "runtime/cli/out_dir.h"
#include "runtime/io/json.h"
#include "runtime/io/write_file.h"
#include "runtime/report/gnuplot.h"
#include "runtime/report/sweep_figures.h"
#include "runtime/sweep/mpi_transport.h"
#include "runtime/sweep/outputs.h"
#include "runtime/sweep/runner.h"

namespace underact::cli {

namespace fs = std::filesystem;
using io::write_atomically;

namespace {

void write_outputs(const sweep::Sweep& sw, const sweep::SweepRun& run, const fs::path& dir,
                   const std::string& gnuplot) {
  const sweep::CaseTable table = sweep::case_table(sw, run.results);
  const std::string csv = sweep::csv_text(table);
  const std::string summary = io::dump(sweep::sweep_summary(sw, run.results)) + '\n';
  write_atomically(dir / "cases.csv", [&](std::ostream& f) { f << csv; });
  write_atomically(dir / "summary.json", [&](std::ostream& f) { f << summary; });
  if (sw.figures.empty()) return;
  const fs::path figures = dir / "figures";
  std::vector<std::string> scripts;
  for (const report::Figure& fig : report::sweep_figures(sw, table, figures)) {
    scripts.push_back(fig.name + ".gp");
    write_atomically(figures / scripts.back(),
                     [&](std::ostream& f) { f << report::gnuplot_script(fig); });
  }
  report::run_gnuplot(figures, scripts, gnuplot);
}

int run(const SweepCommandOptions& o, sweep::Transport* mpi, std::ostream& out) {
  const int rank = mpi ? mpi->rank() : 0;
  check_run_options(o.threads, o.journal_block);
  const sweep::Sweep sw = sweep::load_sweep(o.sweep_path);
  const fs::path dir = o.out_dir.empty() ? check_out_dir("runs/" + sw.name, "output folder")
                                         : check_out_dir(o.out_dir, "--out");
  if (!sw.figures.empty() && rank == 0) check_gnuplot(o.gnuplot, "the sweep's figures need");
  const sweep::SweepRun result = run_cases(sw, dir, o.threads, o.resume, o.journal_block, mpi);
  if (rank != 0) return kExitOk;
  write_outputs(sw, result, dir, o.gnuplot);
  long converged = 0, failed = 0;
  for (const sweep::CaseResult& r : result.results) {
    failed += !r.ok;
    converged += r.ok && r.summary.value("converged", false);
  }
  out << fmt::format(
      "underact sweep: {} cases ({} run now, {} from the journal{}): {} converged, "
      "{} not, {} failed; cases: {}\n",
      result.results.size(), result.ran, result.resumed,
      mpi ? fmt::format(", {} ranks", mpi->size()) : "", converged,
      static_cast<long>(result.results.size()) - converged - failed, failed,
      (dir / "cases.csv").string());
  return kExitOk;
}

}  // namespace

void check_run_options(int threads, int journal_block) {
  if (threads < 0)
    throw UsageError(fmt::format("--threads: expected 0 (every core) or more, got {}", threads));
  if (journal_block < 1)
    throw UsageError(fmt::format("--journal-block: expected 1 or more, got {}", journal_block));
}

void check_gnuplot(const std::string& gnuplot, const std::string& who_needs) {
  if (report::find_program(gnuplot).empty())
    throw report::GnuplotMissing(fmt::format(  // before the cases run, not after
        "'{}' was not found on PATH: {} gnuplot (Debian: apt-get install gnuplot-nox)", gnuplot,
        who_needs));
}

sweep::SweepRun run_cases(const sweep::Sweep& sw, const fs::path& dir, int threads, bool resume,
                          int journal_block, sweep::Transport* mpi) {
  if (threads == 0 && mpi)  // the cores of this machine shared by its ranks
    threads =
        std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / sweep::local_ranks());
  sweep::check_cases(sw, threads);  // every case's scenario, before anything is written
  fs::create_directories(dir);
  sweep::RunOptions ro;
  ro.threads = threads;
  ro.journal_dir = dir;
  ro.resume = resume;
  ro.journal_block = journal_block;
  ro.transport = mpi;
  return sweep::run_sweep(sw, ro);
}

int with_ranks(const std::function<int(sweep::Transport*)>& body) {
  std::unique_ptr<sweep::Transport> mpi = sweep::launched_by_mpi() ? sweep::start_mpi() : nullptr;
  if (!mpi || mpi->size() == 1) return body(mpi.get());
  // Under MPI every rank checks the same input and fails alike on bad input (rank 0 says why);
  // any other failure ends the whole job, or the other ranks would wait for it.
  const bool quiet = mpi->rank() != 0;
  try {
    return body(mpi.get());
  } catch (const description::SpecError& e) {
    if (!quiet) std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    if (!quiet) std::cerr << "underact: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << fmt::format("underact: failure (rank {}): {}\n", mpi->rank(), e.what());
    sweep::abort_mpi(kExitFailure);
  }
}

int run_sweep_command(const SweepCommandOptions& o, std::ostream& out) {
  return with_ranks([&](sweep::Transport* mpi) { return run(o, mpi, out); });
}

}  // namespace underact::cli
