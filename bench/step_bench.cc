// One simulation step of the arm (dt = 1 ms, joint torques held), with each peer beside the
// others:
//
//   BM_Step/ROBOT/mujoco_rk4  MuJoCo's mj_step with its RK4 integrator (bench/peers/mujoco_step.h)
//   BM_Step/ROBOT/plant       (to come, the lead) the runtime plant's RK4 step, registered in
//                             register_all() beside mujoco_rk4
//
// for ROBOT = uarm2 (Table 1) and chain7 (7 links). The MuJoCo step is proven to be classical
// RK4 of the numeric model in tests/bench/mujoco_step_test.cc. The arm swings freely under
// gravity from a pre-drawn state (zero torque); the cost of a step does not depend on the state.
// Run: build/bench/step_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <string>

#include "bench/bench_robots.h"
#include "bench/peers/mujoco_step.h"

namespace underact::bench {
namespace {

constexpr double kDt = 0.001;  // s: the plant's 1 kHz

void register_all() {
  for (const char* name : {"uarm2", "chain7"}) {
    const BenchRobot r = bench_robot(name);
    const std::string bm = "BM_Step/" + r.name() + "/mujoco_rk4";
    benchmark::RegisterBenchmark(bm.c_str(), [r](benchmark::State& st) {
      const States s = random_states(r.dof());
      peers::MujocoStep mj(r.params, kDt);
      mj.set_state(s.q_at(0), s.qd_at(0));
      const Eigen::VectorXd tau = Eigen::VectorXd::Zero(r.dof());
      for (auto _ : st) {
        mj.step(tau);
        benchmark::DoNotOptimize(mj.q().data());
        benchmark::ClobberMemory();
      }
    });
    // BM_Step/NAME/plant: the lead registers the plant's step here.
  }
}

}  // namespace
}  // namespace underact::bench

int main(int argc, char** argv) {
  return underact::bench::run_benchmarks(argc, argv, underact::bench::register_all);
}
