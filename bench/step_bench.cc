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
// for ROBOT = uarm2 (Table 1) and chain7 (7 links), and whole runs of a scenario (10 s at 1 kHz,
// 4 RK4 substeps a period):
//
//   BM_Run/J1                 J1 (uarm2) as sim::Simulation::run does it: the reset (the plant's
//                             state, a new controller), then per period the controller, the
//                             brakes, the metrics, the tip, the plant's step with friction and
//                             the log row
//   BM_Run/F1/generated       the same for F1 (iiwa7, joint 4 failed), generated kernels
//   BM_Run/F1/numeric         the same on the numeric model (plant and controller)
//   BM_Run/F1/mujoco_rk4      MuJoCo stepping F1's plant (bench/peers/mujoco_run.h: delta 1.3 on
//                             the masses and inertias, the URDF's damping) for the same 10 s:
//                             mj_resetData, then 40,000 mj_steps of 0.25 ms (RK4), each period's
//                             torques (those one generated run applied, recorded before the loop)
//                             set as qfrc_applied every 4 steps; no controller, no brake, no log
//
// The MuJoCo step is proven to be classical RK4 of the numeric model in
// tests/bench/mujoco_step_test.cc, F1's MuJoCo plant to step as the numeric plant does in
// tests/bench/mujoco_run_test.cc. In the BM_Step rows the arm swings freely under gravity
// from a pre-drawn state (zero torque); the cost of a step does not depend on the state. After
// F1's brake (1.418 s) our plant holds joint 4; MuJoCo has no brake and steps it as a free
// joint with zero torque: the same model and number of steps, not the same trajectory.
// Run: build/bench/step_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_robots.h"
#include "bench/peers/mujoco_run.h"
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
std::unique_ptr<model::ArmModel> generated_model(const BenchRobot& r) {
  if (r.name() == "chain7")
    return model::make_generated_model(model::kernel_table_chain7(), r.spec, r.params);
  if (r.name() == "chain7aba")
    return model::make_generated_model(model::kernel_table_chain7aba(), r.spec, r.params);
  return model::make_model(r.spec, r.params, model::Backend::generated);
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

sim::Scenario scenario(const std::string& name, model::Backend backend) {
  sim::Scenario sc =
      sim::load_scenario(std::string(UNDERACT_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  sc.backend = backend;
  return sc;
}

// The whole run as sim::Simulation::run does it; brake_s: the first passive joint's brake time.
void register_run(const std::string& name, const sim::Scenario& sc) {
  benchmark::RegisterBenchmark(name.c_str(), [sc](benchmark::State& st) {
    sim::Simulation simulation(sc);
    for (auto _ : st) {
      simulation.run();
      benchmark::DoNotOptimize(simulation.plant().q().data());
    }
    const std::vector<double> brakes = simulation.summary().brake_times_s;
    if (!brakes.empty()) st.counters["brake_s"] = brakes.front();
  })->Unit(benchmark::kMillisecond);
}

// The scenario's plant in MuJoCo, stepped through the torques one run of it applied (recorded
// on first use, before the timing loop).
void register_mujoco_run(const std::string& name, const sim::Scenario& sc) {
  auto recorded = std::make_shared<Eigen::MatrixXd>();  // n x periods
  benchmark::RegisterBenchmark(name.c_str(), [sc, recorded](benchmark::State& st) {
    if (recorded->size() == 0) {
      sim::Simulation run(sc);
      run.run();
      *recorded = peers::applied_joint_torques(run);
    }
    const Eigen::MatrixXd& tau = *recorded;
    const std::unique_ptr<peers::MujocoStep> mj = peers::mujoco_plant(sc);
    for (auto _ : st) {
      mj->reset(sc.q0, sc.qd0);
      for (Eigen::Index k = 0; k < tau.cols(); ++k) mj->hold(tau.col(k), sc.substeps);
      benchmark::DoNotOptimize(mj->q().data());
      benchmark::ClobberMemory();
    }
    if (mj->warnings() > 0) st.SkipWithError("MuJoCo raised warnings (it reset a bad state)");
    st.counters["mj_steps"] = static_cast<double>(tau.cols() * sc.substeps);
  })->Unit(benchmark::kMillisecond);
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
  register_run("BM_Run/J1", scenario("J1", model::Backend::best));
  const sim::Scenario f1 = scenario("F1", model::Backend::generated);
  register_run("BM_Run/F1/generated", f1);
  register_run("BM_Run/F1/numeric", scenario("F1", model::Backend::numeric));
  register_mujoco_run("BM_Run/F1/mujoco_rk4", f1);
}

}  // namespace
}  // namespace underact::bench

int main(int argc, char** argv) {
  return underact::bench::run_benchmarks(argc, argv, underact::bench::register_all);
}
