// One simulation step of the arm (dt = 1 ms, joint torques held), with each peer beside the
// others:
//
//   BM_Step/ROBOT/mujoco_rk4  MuJoCo's mj_step with its RK4 integrator (bench/peers/mujoco_step.h)
//   BM_Step/ROBOT/plant       the runtime plant's step (runtime/sim/plant.h): one RK4 step of
//                             dt through ArmModel (generated kernels for uarm2 and chain7),
//                             no friction, no brake engaged
//   BM_Step/chain7/plant_aba  the same with chain7's forward dynamics by articulated bodies
//                             (the robot chain7aba) instead of LDL^T, the one chosen
//   BM_StepBatch/ROBOT/64     the batched plant (runtime/sim/plant_batch.h) stepping 64 such
//                             arms at once through NAME_forward_dynamics_batch; its counter
//                             time_per_arm (CPU time / 64) compares with the plant row
//
// and BM_Run/J1: the whole 10 s J1 scenario at 1 kHz (4 RK4 substeps, controller, log).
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
#include "runtime/model/generated_model.h"
#include "runtime/sim/plant.h"
#include "runtime/sim/plant_batch.h"
#include "runtime/sim/scenario.h"
#include "runtime/sim/simulation.h"

UNDERACT_DECLARE_KERNEL_TABLE(chain7)     // bench/chain7.yaml, generated for the benchmarks
UNDERACT_DECLARE_KERNEL_TABLE(chain7aba)  // the same, forward dynamics by ABA

namespace underact::bench {
namespace {

// The generated kernels: compiled into the runtime (uarm2) or for the benchmarks (chain7).
std::unique_ptr<ArmModel> generated_model(const BenchRobot& r) {
  if (r.name() == "chain7") return make_generated_model(kernel_table_chain7(), r.spec, r.params);
  if (r.name() == "chain7aba")
    return make_generated_model(kernel_table_chain7aba(), r.spec, r.params);
  return make_model(r.spec, r.params, Backend::generated);
}

constexpr double kDt = 0.001;  // s: the plant's 1 kHz

// No friction, no torque limit, one RK4 step a period.
sim::PlantConfig bare_config(const BenchRobot& r) {
  sim::PlantConfig config;
  config.friction.joints.resize(static_cast<std::size_t>(r.dof()));  // zero friction
  config.disturbance = sim::Disturbance::none(r.dof());
  config.torque_limit =
      Eigen::VectorXd::Constant(r.spec.actuated_count(), std::numeric_limits<double>::infinity());
  config.substeps = 1;
  return config;
}

constexpr int kBatchArms = 64;

void register_plant_batch(const BenchRobot& r) {
  const std::string name = "BM_StepBatch/" + r.name() + "/" + std::to_string(kBatchArms);
  benchmark::RegisterBenchmark(name.c_str(), [r](benchmark::State& st) {
    const States s = random_states(r.dof());
    const int n = r.dof();
    sim::PlantBatch plant(generated_model(r), bare_config(r), kBatchArms);
    Eigen::VectorXd q(n * kBatchArms), qd(n * kBatchArms);
    for (int a = 0; a < kBatchArms; ++a)
      for (int i = 0; i < n; ++i) {
        q[i * kBatchArms + a] = s.q_at(a)[i];
        qd[i * kBatchArms + a] = s.qd_at(a)[i];
      }
    plant.reset(0.0, q, qd);
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(r.spec.actuated_count() * kBatchArms);
    for (auto _ : st) {
      plant.step(tau, kDt);
      benchmark::DoNotOptimize(plant.q().data());
      benchmark::ClobberMemory();
    }
    st.counters["time_per_arm"] = benchmark::Counter(
        kBatchArms, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  });
}

void register_plant(const BenchRobot& r, const std::string& name) {
  benchmark::RegisterBenchmark(name.c_str(), [r](benchmark::State& st) {
    const States s = random_states(r.dof());
    sim::Plant plant(generated_model(r), bare_config(r));
    plant.reset(0.0, s.q_at(0), s.qd_at(0));
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(r.spec.actuated_count());
    for (auto _ : st) {
      plant.step(tau, kDt);
      benchmark::DoNotOptimize(plant.q().data());
      benchmark::ClobberMemory();
    }
  });
}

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
    register_plant(r, "BM_Step/" + r.name() + "/plant");
    register_plant_batch(r);
    if (r.name() == "chain7") {
      BenchRobot aba = r;
      aba.spec.name = "chain7aba";
      register_plant(aba, "BM_Step/chain7/plant_aba");
    }
  }
  benchmark::RegisterBenchmark("BM_Run/J1", [](benchmark::State& st) {
    sim::Simulation simulation(
        sim::load_scenario(std::string(UNDERACT_SOURCE_DIR) + "/scenarios/J1.yaml"));
    for (auto _ : st) {
      simulation.run();
      benchmark::DoNotOptimize(simulation.plant().q().data());
    }
  })->Unit(benchmark::kMillisecond);
}

}  // namespace
}  // namespace underact::bench

int main(int argc, char** argv) {
  return underact::bench::run_benchmarks(argc, argv, underact::bench::register_all);
}
