#include "runtime/cli/simulate_command.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "runtime/sim/scenario.h"
#include "runtime/sim/simulation.h"

namespace underact::cli {

namespace {

namespace fs = std::filesystem;

/// Writes `path` through `path.tmp` and a rename, so that it is either whole or absent.
void write_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(fmt::format("cannot write '{}'", tmp.string()));
    write(f);
    f.flush();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(fmt::format("cannot write '{}'", tmp.string()));
    }
  }
  fs::rename(tmp, path);
}

}  // namespace

void run_simulate(const SimulateOptions& o, std::ostream& out) {
  const sim::Scenario sc = sim::load_scenario(o.scenario_path);
  const std::unique_ptr<sim::Simulation> run = sim::run_scenario(sc);
  const sim::RunSummary summary = run->summary();
  // Only now, with the run done, touch the output folder.
  const fs::path dir = o.out_dir.empty() ? fs::path("runs") / sc.name : fs::path(o.out_dir);
  fs::create_directories(dir);
  write_atomically(dir / "trajectory.csv",
                   [&](std::ostream& f) { sim::write_trajectory_csv(f, run->trajectory()); });
  write_atomically(dir / "summary.json",
                   [&](std::ostream& f) { sim::write_summary_json(f, summary); });
  sim::write_summary_json(out, summary);
}

}  // namespace underact::cli
