// M(q) and b(q, qd) of eq. (1), one evaluation of both, with each peer beside the others:
//
//   BM_MassBias/ROBOT/numeric            underact::model::mass_matrix + underact::model::bias
//   (NumericData) BM_MassBias/ROBOT/numeric_arm_model  the same through ArmModel (virtual calls)
//   BM_MassBias/ROBOT/kdl                KDL ChainDynParam: JntToMass, JntToCoriolis, JntToGravity
//   BM_MassBias/ROBOT/generated          the generated NAME_mass_matrix + NAME_bias
//   BM_MassBias/ROBOT/generated_dynamics the generated NAME_dynamics (M and b in one kernel)
//   BM_MassBias/ROBOT/generated_batch    NAME_dynamics_batch over the 64 states at once;
//                                        time_per_state is the time per state
//   BM_MassMatrix/ROBOT/generated        the generated NAME_mass_matrix alone (M without b: the
//                                        kernel of underact.Robot.mass_matrix,
//                                        bench/python_overhead.py)
//   BM_MassMatrix/ROBOT/generated_stream, BM_MassBias/ROBOT/generated_dynamics_stream
//                                        the same kernels over 10^5 distinct states in a row;
//                                        time_per_state is the time per state
//
// for ROBOT = uarm2, arm3 (Table 1), chain7 (7 links) and iiwa7 (robots/iiwa7.urdf: the spatial
// 7-DoF KUKA LBR iiwa). KDL is proven equal to the numeric model in
// tests/bench/kdl_chain_test.cc. Run: build/bench/dynamics_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "arm3.h"
#include "bench/bench_robots.h"
#include "bench/peers/kdl_chain.h"
#include "chain7.h"
#include "description/units.h"
#include "iiwa7.h"
#include "runtime/model/arm_model.h"
#include "runtime/model/numeric_model.h"
#include "uarm2.h"

namespace underact::bench {
namespace {

/// Registers BENCHMARK/ROBOT/PEER: make(r) builds the peer and its workspace (outside the
/// timing loop) as a callable mass_bias(q, qd, M, b), timed over the robot's pre-drawn states.
template <class MakePeer>
void register_mass_bias(const BenchRobot& r, const std::string& peer, MakePeer make,
                        const std::string& benchmark = "BM_MassBias") {
  const std::string name = benchmark + "/" + r.name() + "/" + peer;
  benchmark::RegisterBenchmark(name.c_str(), [r, make](benchmark::State& st) {
    const int n = r.dof();
    const States s = random_states(n);
    auto mass_bias = make(r);
    Eigen::MatrixXd M(n, n);  // symmetric: the C ABI's row-major M fills it alike
    Eigen::VectorXd b(n);
    std::size_t i = 0;
    for (auto _ : st) {
      mass_bias(s.q_at(i), s.qd_at(i), M, b);
      ++i;
      benchmark::DoNotOptimize(M.data());
      benchmark::DoNotOptimize(b.data());
      benchmark::ClobberMemory();
    }
  });
}

// ---- Generated kernels ------------------------------------------------------------------------
// The C ABI (docs/abi.md), called directly with the robot's default parameters.
template <class P>
void register_generated(const BenchRobot& r, void (*default_params)(P*),
                        void (*mass_matrix)(const P*, const double*, double*),
                        void (*bias)(const P*, const double*, const double*, double*),
                        void (*dynamics)(const P*, const double*, const double*, double*,
                                         double*)) {
  register_mass_bias(r, "generated", [=](const BenchRobot&) {
    P p;
    default_params(&p);
    return [=](const auto& q, const auto& qd, auto& M, auto& b) {
      mass_matrix(&p, q.data(), M.data());
      bias(&p, q.data(), qd.data(), b.data());
    };
  });
  register_mass_bias(
      r, "generated",
      [=](const BenchRobot&) {
        P p;
        default_params(&p);
        return [=](const auto& q, const auto&, auto& M, auto&) {
          mass_matrix(&p, q.data(), M.data());
        };
      },
      "BM_MassMatrix");
  register_mass_bias(r, "generated_dynamics", [=](const BenchRobot&) {
    P p;
    default_params(&p);
    return [=](const auto& q, const auto& qd, auto& M, auto& b) {
      dynamics(&p, q.data(), qd.data(), M.data(), b.data());
    };
  });
}

// NAME_dynamics_batch over the pre-drawn states in one call, structure of arrays (element i of
// state k at [i * count + k]).
template <class P>
void register_batch(const BenchRobot& r, void (*default_params)(P*),
                    void (*dynamics_batch)(const P*, int, const double*, const double*, double*,
                                           double*)) {
  const std::string name = "BM_MassBias/" + r.name() + "/generated_batch";
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
    const int n = r.dof(), count = static_cast<int>(States::kCount);
    const States s = random_states(n);
    P p;
    default_params(&p);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> q(n, count),
        qd(n, count), M(n * n, count), b(n, count);
    for (int k = 0; k < count; ++k) q.col(k) = s.q[k], qd.col(k) = s.qd[k];
    for (auto _ : st) {
      dynamics_batch(&p, count, q.data(), qd.data(), M.data(), b.data());
      benchmark::DoNotOptimize(M.data());
      benchmark::DoNotOptimize(b.data());
      benchmark::ClobberMemory();
    }
    st.counters["time_per_state"] = benchmark::Counter(
        count, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  });
}

// NAME_mass_matrix and NAME_dynamics over 10^5 distinct random states stored one after another
// (row-major, as NumPy holds an (N, n) array) into preallocated results: the kernels' time per
// state without the warm caches and the trained branch predictor of 64 cycled states, the
// baseline of underact.Robot's batched calls (bench/python_overhead.py).
template <class P>
void register_stream(const BenchRobot& r, void (*default_params)(P*),
                     void (*mass_matrix)(const P*, const double*, double*),
                     void (*dynamics)(const P*, const double*, const double*, double*, double*)) {
  constexpr int kStates = 100000;
  auto add = [=](const std::string& name, bool with_b) {
    benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
      const int n = r.dof();
      std::mt19937_64 rng(2024);
      std::uniform_real_distribution<double> angle(-kPi, kPi);
      std::uniform_real_distribution<double> rate(-3.0, 3.0);
      std::vector<double> q(kStates * n), qd(kStates * n), M(kStates * n * n), b(kStates * n);
      for (double& v : q) v = angle(rng);
      for (double& v : qd) v = rate(rng);
      P p;
      default_params(&p);
      for (auto _ : st) {
        for (int k = 0; k < kStates; ++k) {
          if (with_b)
            dynamics(&p, &q[k * n], &qd[k * n], &M[k * n * n], &b[k * n]);
          else
            mass_matrix(&p, &q[k * n], &M[k * n * n]);
        }
        benchmark::DoNotOptimize(M.data());
        benchmark::DoNotOptimize(b.data());
        benchmark::ClobberMemory();
      }
      st.counters["time_per_state"] = benchmark::Counter(
          kStates, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    });
  };
  add("BM_MassMatrix/" + r.name() + "/generated_stream", false);
  add("BM_MassBias/" + r.name() + "/generated_dynamics_stream", true);
}

#define UNDERACT_REGISTER_GENERATED(NAME, robot)                                        \
  if (robot.name() == #NAME) {                                                          \
    register_generated<NAME##_params>(robot, NAME##_default_params, NAME##_mass_matrix, \
                                      NAME##_bias, NAME##_dynamics);                    \
    register_batch<NAME##_params>(robot, NAME##_default_params, NAME##_dynamics_batch); \
    register_stream<NAME##_params>(robot, NAME##_default_params, NAME##_mass_matrix,    \
                                   NAME##_dynamics);                                    \
  }

void register_all() {
  for (const char* name : {"uarm2", "arm3", "chain7", "iiwa7"}) {
    const BenchRobot r = bench_robot(name);

    register_mass_bias(r, "numeric", [](const BenchRobot& robot) {
      return [p = robot.params, d = model::NumericData(robot.dof())](const auto& q, const auto& qd,
                                                                     auto& M, auto& b) mutable {
        mass_matrix(p, d, q, M);
        bias(p, d, q, qd, b);
      };
    });

    register_mass_bias(r, "numeric_arm_model", [](const BenchRobot& robot) {
      // Backend::numeric, not best: once generated kernels are compiled in, best picks them.
      auto model = model::make_model(robot.spec, robot.params, model::Backend::numeric);
      return [model = std::move(model)](const auto& q, const auto& qd, auto& M, auto& b) {
        model->mass_matrix(q, M);
        model->bias(q, qd, b);
      };
    });

    register_mass_bias(r, "kdl", [](const BenchRobot& robot) {
      auto kdl = std::make_unique<peers::KdlDynamics>(robot.params);
      return [kdl = std::move(kdl)](const auto& q, const auto& qd, auto& M, auto& b) {
        kdl->mass_matrix(q, M);
        kdl->bias(q, qd, b);
      };
    });

    UNDERACT_REGISTER_GENERATED(uarm2, r);
    UNDERACT_REGISTER_GENERATED(arm3, r);
    UNDERACT_REGISTER_GENERATED(chain7, r);
    UNDERACT_REGISTER_GENERATED(iiwa7, r);
  }
}

}  // namespace
}  // namespace underact::bench

int main(int argc, char** argv) {
  return underact::bench::run_benchmarks(argc, argv, underact::bench::register_all);
}
