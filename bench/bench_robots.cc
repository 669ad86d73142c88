#include "bench/bench_robots.h"

#include <benchmark/benchmark.h>

#include <exception>
#include <filesystem>
#include <iostream>
#include <random>

#include "description/robot_description.h"
#include "description/units.h"

namespace underact::bench {

BenchRobot bench_robot(const std::string& name) {
  const std::string source = UNDERACT_SOURCE_DIR;
  std::string path = source + (name == "chain7" ? "/bench/" : "/robots/") + name + ".yaml";
  if (!std::filesystem::exists(path)) path = source + "/robots/" + name + ".urdf";
  BenchRobot r;
  r.spec = description::load_robot_description(path);
  r.params = model::Params::from_spec(r.spec);
  return r;
}

States random_states(int n) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> rate(-3.0, 3.0);
  States s;
  for (std::size_t k = 0; k < States::kCount; ++k) {
    Eigen::VectorXd q(n), qd(n);
    for (int i = 0; i < n; ++i) q[i] = angle(rng), qd[i] = rate(rng);
    s.q.push_back(q);
    s.qd.push_back(qd);
  }
  return s;
}

int run_benchmarks(int argc, char** argv, void (*register_all)()) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    register_all();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace underact::bench
