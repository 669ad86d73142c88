// Kernels loaded at run time (runtime/model/kernel_cache.h) against the same kernels compiled
// into the program, both called through their kernel tables in one run:
//
//   BM_LoadedMassBias/ROBOT/compiled_in   NAME_dynamics of the kernels built with underact
//   BM_LoadedMassBias/ROBOT/loaded        the same kernel from the object underact-gen --shared
//                                         built (cc -O3) into a fresh cache at start-up
//
// for ROBOT = uarm2, arm3, chain7. Run: build/bench/loaded_kernels_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_robots.h"
#include "runtime/model/generated_model.h"
#include "runtime/model/kernel_cache.h"

UNDERACT_DECLARE_KERNEL_TABLE(chain7)  // bench/chain7.yaml, generated for the benchmarks

namespace underact::bench {
namespace {

void register_table(const BenchRobot& r, const std::string& kind, const model::KernelTable& t,
                    std::shared_ptr<const void> keep) {
  const std::string name = "BM_LoadedMassBias/" + r.name() + "/" + kind;
  benchmark::RegisterBenchmark(name.c_str(), [r, &t, keep](benchmark::State& st) {
    const int n = r.dof();
    const States s = random_states(n);
    std::vector<double> p((t.params_size + sizeof(double) - 1) / sizeof(double));
    t.default_params(p.data());
    std::vector<double> M(n * n), b(n);
    std::size_t i = 0;
    for (auto _ : st) {
      t.dynamics(p.data(), s.q_at(i).data(), s.qd_at(i).data(), M.data(), b.data());
      ++i;
      benchmark::DoNotOptimize(M.data());
      benchmark::DoNotOptimize(b.data());
      benchmark::ClobberMemory();
    }
  });
}

void register_all() {
  const std::string cache =
      (std::filesystem::temp_directory_path() / "underact-loaded-bench-cache").string();
  std::filesystem::remove_all(cache);
  model::set_kernel_options({true, "", cache});
  for (const char* name : {"uarm2", "arm3", "chain7"}) {
    const BenchRobot r = bench_robot(name);
    const model::KernelTable* compiled =
        r.name() == "chain7" ? &model::kernel_table_chain7() : model::find_compiled_robot(r.name());
    register_table(r, "compiled_in", *compiled, nullptr);
    const std::shared_ptr<const model::LoadedKernels> loaded = model::cached_kernels(r.spec);
    register_table(r, "loaded", loaded->table(), loaded);
  }
}

}  // namespace
}  // namespace underact::bench

int main(int argc, char** argv) {
  return underact::bench::run_benchmarks(argc, argv, underact::bench::register_all);
}
