// The regressor Y(q, qd, qdd) of eq. (1) with friction (docs/identification.md) per state,
// beside the inverse dynamics it is linear in the parameters of, and identification's cost:
//
//   BM_Regressor/ROBOT/generated         NAME_regressor through ArmModel::evaluate (the table)
//   BM_Regressor/ROBOT/numeric           the numeric backend's (its inverse dynamics at
//                                        parameter sets that single out each column)
//   BM_InverseDynamics/ROBOT/numeric     tau = M qdd + b by the numeric Newton-Euler
//   BM_InverseDynamics/ROBOT/generated   the generated NAME_dynamics, then M qdd + b
//   BM_Identify/uarm2/100000             identify() on 10^5 samples of a 2-link log in memory
//                                        (filter, differences, rows, weighted least squares;
//                                        without reading the CSV)
//
// for ROBOT = uarm2, arm3 (Table 1) and chain7 (7 links, generated with its regressor for the
// benchmarks). Run: build/bench/regressor_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_robots.h"
#include "runtime/ident/identification.h"
#include "runtime/model/generated_model.h"
#include "runtime/model/numeric_model.h"

UNDERACT_DECLARE_KERNEL_TABLE(chain7)  // bench/chain7.yaml

namespace underact::bench {
namespace {

const model::KernelTable& robot_table(const std::string& name) {
  return name == "chain7" ? model::kernel_table_chain7() : *model::find_compiled_robot(name);
}

void register_regressor(const BenchRobot& r, bool generated) {
  const std::string name = "BM_Regressor/" + r.name() + (generated ? "/generated" : "/numeric");
  benchmark::RegisterBenchmark(name.c_str(), [r, generated](benchmark::State& st) {
    const int n = r.dof();
    const States s = random_states(n);
    std::shared_ptr<model::ArmModel> m(
        generated ? model::make_generated_model(robot_table(r.name()), r.spec, r.params)
                  : model::make_numeric_model(r.spec, r.params));
    std::vector<double> Y(static_cast<std::size_t>(n * m->regressor_columns()));
    std::size_t i = 0;
    for (auto _ : st) {
      // qdd: the next state's velocities (any numbers do).
      const double* in[] = {s.q_at(i).data(), s.qd_at(i).data(), s.qd_at(i + 1).data()};
      double* out[] = {Y.data()};
      m->evaluate(model::KernelId::regressor, in, out);
      ++i;
      benchmark::DoNotOptimize(Y.data());
      benchmark::ClobberMemory();
    }
  });
}

void register_inverse_dynamics(const BenchRobot& r, bool generated) {
  const std::string name =
      "BM_InverseDynamics/" + r.name() + (generated ? "/generated" : "/numeric");
  benchmark::RegisterBenchmark(name.c_str(), [r, generated](benchmark::State& st) {
    const int n = r.dof();
    const States s = random_states(n);
    std::shared_ptr<model::ArmModel> m(
        generated ? model::make_generated_model(robot_table(r.name()), r.spec, r.params) : nullptr);
    model::NumericData d(n);
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd b(n), tau(n);
    std::size_t i = 0;
    for (auto _ : st) {
      if (generated) {
        m->dynamics(s.q_at(i), s.qd_at(i), M, b);
        tau.noalias() = M * s.qd_at(i + 1);
        tau += b;
      } else {
        inverse_dynamics(r.params, d, s.q_at(i), s.qd_at(i), s.qd_at(i + 1), tau);
      }
      ++i;
      benchmark::DoNotOptimize(tau.data());
      benchmark::ClobberMemory();
    }
  });
}

// 10^5 samples at 1 kHz of uarm2 moving by sums of sines, its torques the spec's inverse
// dynamics (the passive joint's rows then do not fit: only the cost is measured).
void register_identify() {
  benchmark::RegisterBenchmark("BM_Identify/uarm2/100000", [](benchmark::State& st) {
    const BenchRobot r = bench_robot("uarm2");
    auto m = model::make_generated_model(robot_table("uarm2"), r.spec, r.params);
    const int samples = 100000;
    ident::LogSamples log;
    log.file = "memory";
    log.dt = 1e-3;
    log.q.resize(samples, 2);
    log.qd.resize(samples, 2);
    log.tau = Eigen::MatrixXd::Zero(samples, 2);
    log.braked = Eigen::MatrixXd::Zero(samples, 2);
    Eigen::MatrixXd M(2, 2);
    Eigen::VectorXd b(2);
    for (int k = 0; k < samples; ++k) {
      const double t = k * 1e-3;
      const Eigen::Vector2d q(std::sin(1.1 * t) + 0.5 * std::sin(3.7 * t),
                              1.2 * std::sin(0.7 * t + 1) + 0.3 * std::sin(5.3 * t)),
          qd(1.1 * std::cos(1.1 * t) + 1.85 * std::cos(3.7 * t),
             0.84 * std::cos(0.7 * t + 1) + 1.59 * std::cos(5.3 * t)),
          qdd(-1.21 * std::sin(1.1 * t) - 6.845 * std::sin(3.7 * t),
              -0.588 * std::sin(0.7 * t + 1) - 8.427 * std::sin(5.3 * t));
      m->dynamics(q, qd, M, b);
      log.q.row(k) = q.transpose();
      log.qd.row(k) = qd.transpose();
      log.tau(k, 0) = (M * qdd + b)[0];
    }
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
    for (auto _ : st) {
      const ident::Identification id = ident::identify(*m, {log}, nullptr, {}, zero, zero);
      benchmark::DoNotOptimize(id.estimate.data());
    }
  });
}

void register_all() {
  for (const char* name : {"uarm2", "arm3", "chain7"}) {
    const BenchRobot r = bench_robot(name);
    for (bool generated : {true, false}) {
      register_regressor(r, generated);
      register_inverse_dynamics(r, generated);
    }
  }
  register_identify();
}

}  // namespace
}  // namespace underact::bench

int main(int argc, char** argv) {
  return underact::bench::run_benchmarks(argc, argv, underact::bench::register_all);
}
