// underact sweep's speed (runtime/sweep/): J1-sized cases (J1, 10 s at 1 kHz, 4 RK4 substeps).
//
//   BM_Simulation/J1        one J1 run alone (Simulation::run on a loaded scenario): the floor
//   BM_Case/J1              one case as a sweep runs it: the scenario built from the sweep's YAML
//                           copy, validated, run, its summary as JSON (run_case)
//   BM_Sweep/threads:N      a 16-case J1 sweep (delta x friction) on N threads (run_sweep, no
//                           journal); items_per_second = cases per second, wall clock
//   BM_SweepJournal/threads:2  the same with the journal (blocks of 4 cases, fsync per block)
//
// Ratios to read: BM_Case / BM_Simulation - 1 is the sweep's overhead per case; cases/s at 2
// threads over 1 thread is the scaling. Wall time (UseRealTime) is what counts for threads, so
// run on an otherwise idle machine:
//   build/bench/sweep_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "runtime/sim/scenario.h"
#include "runtime/sim/simulation.h"
#include "runtime/sweep/runner.h"

namespace underact::bench {
namespace {

namespace fs = std::filesystem;
const std::string kJ1 = UNDERACT_SOURCE_DIR "/scenarios/J1.yaml";

/// A 4 x 4 sweep of J1 over delta and friction (all cases converge or not, all run 10 s).
const sweep::Sweep& j1_sweep() {
  static const sweep::Sweep sw = [] {
    const fs::path dir =
        fs::temp_directory_path() / fmt::format("underact_sweep_bench_{}", ::getpid());
    fs::create_directories(dir);
    const fs::path file = dir / "j1.yaml";
    std::ofstream(file)
        << "scenario: " << kJ1 << "\n"
        << "axes:\n"
           "  - {key: delta, values: [0.9, 1.0, 1.1, 1.2]}\n"
           "  - {keys: [friction.viscous, friction.coulomb], label: friction_scale, "
           "scale: [0.5, 1, 2, 4]}\n";
    sweep::Sweep s = sweep::load_sweep(file.string());
    fs::remove_all(dir);
    return s;
  }();
  return sw;
}

void BM_Simulation(benchmark::State& state) {
  const sim::Scenario sc = sim::load_scenario(kJ1);
  sim::Simulation sim(sc);
  for (auto _ : state) {
    sim.run();
    benchmark::DoNotOptimize(sim.summary().converged);
  }
}
BENCHMARK(BM_Simulation)->Name("BM_Simulation/J1")->Unit(benchmark::kMillisecond);

void BM_Case(benchmark::State& state) {
  const sweep::Sweep& sw = j1_sweep();
  const long index = 5;  // delta 1.0, friction x1: J1 itself
  for (auto _ : state) benchmark::DoNotOptimize(sweep::run_case(sw, index).ok);
}
BENCHMARK(BM_Case)->Name("BM_Case/J1")->Unit(benchmark::kMillisecond);

void BM_Sweep(benchmark::State& state) {
  const sweep::Sweep& sw = j1_sweep();
  sweep::RunOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(sweep::run_sweep(sw, o).ran);
  state.SetItemsProcessed(state.iterations() * sw.case_count());
}
BENCHMARK(BM_Sweep)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(
    benchmark::kMillisecond);

void BM_SweepJournal(benchmark::State& state) {
  const sweep::Sweep& sw = j1_sweep();
  const fs::path dir =
      fs::temp_directory_path() / fmt::format("underact_sweep_journal_{}", ::getpid());
  fs::create_directories(dir);
  sweep::RunOptions o;
  o.threads = static_cast<int>(state.range(0));
  o.journal_dir = dir;
  o.journal_block = 4;
  for (auto _ : state) benchmark::DoNotOptimize(sweep::run_sweep(sw, o).ran);
  state.SetItemsProcessed(state.iterations() * sw.case_count());
  fs::remove_all(dir);
}
BENCHMARK(BM_SweepJournal)
    ->ArgName("threads")
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace underact::bench

BENCHMARK_MAIN();
