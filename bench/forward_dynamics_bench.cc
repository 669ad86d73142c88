// qdd = M^-1 (tau - b), eq. (1) solved for the accelerations, one evaluation, with each peer
// beside the others:
//
//   BM_ForwardDynamics/ROBOT/numeric          the numeric model's M and b, an Eigen LLT solve
//   BM_ForwardDynamics/ROBOT/kdl              KDL ChainFdSolver_RNE
//   BM_ForwardDynamics/ROBOT/mujoco           MuJoCo mj_forward with qfrc_applied = tau (qacc)
//   BM_ForwardDynamics/ROBOT/generated        NAME_forward_dynamics by the method chosen (the
//                                             shorter critical path: LDL^T for all three)
//   BM_ForwardDynamics/chain7/generated_aba   chain7's articulated-body form (the robot
//                                             chain7aba: chain7 generated with
//                                             --forward-dynamics=aba)
//   BM_ForwardDynamics/ROBOT/generated_batch  NAME_forward_dynamics_batch over the 64 states at
//                                             once; time_per_state is the time per state
//   BM_ForwardDynamics/ROBOT/model_batch      the same through ArmModel::evaluate_batch (what
//                                             PlantBatch and Python call)
//
// for ROBOT = uarm2, arm3 (Table 1), chain7 (7 links) and iiwa7 (robots/iiwa7.urdf: the spatial
// 7-DoF KUKA LBR iiwa; its kernels are compiled into the runtime). MuJoCo's row is its smooth
// dynamics on the same model: mj_forward, whose MJCF (description::mjcf_model) disables contacts
// and whose geoms have contype = conaffinity = 0, so the constraint stage has nothing to solve
// and qacc is M^-1 (tau - b); the row includes MuJoCo's whole mj_forward, kinematics, composite
// inertia and factorisation of M, RNE and the solve. The generated kernels are called
// through the runtime's kernel table (one indirect call). KDL and MuJoCo are proven equal to
// the numeric model in tests/bench/kdl_chain_test.cc and tests/runtime/model/. Run:
// build/bench/forward_dynamics_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_robots.h"
#include "bench/peers/kdl_chain.h"
#include "bench/peers/mujoco_chain.h"
#include "runtime/model/generated_model.h"
#include "runtime/model/numeric_model.h"

UNDERACT_DECLARE_KERNEL_TABLE(chain7)     // bench/chain7.yaml
UNDERACT_DECLARE_KERNEL_TABLE(chain7aba)  // the same, forward dynamics by ABA

namespace underact::bench {
namespace {

const model::KernelTable& table_of(const std::string& name) {
  if (name == "chain7") return model::kernel_table_chain7();
  if (name == "chain7aba") return model::kernel_table_chain7aba();
  return *model::find_compiled_robot(name);
}

/// Registers BM_ForwardDynamics/ROBOT/PEER: make(r) builds the peer (outside the timing loop)
/// as a callable fd(q, qd, tau, qdd), timed over the robot's pre-drawn states.
template <class MakePeer>
void register_fd(const BenchRobot& r, const std::string& peer, MakePeer make) {
  const std::string name = "BM_ForwardDynamics/" + r.name() + "/" + peer;
  benchmark::RegisterBenchmark(name.c_str(), [r, make](benchmark::State& st) {
    const int n = r.dof();
    const States s = random_states(n);
    auto fd = make(r);
    const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
    Eigen::VectorXd qdd(n);
    std::size_t i = 0;
    for (auto _ : st) {
      fd(s.q_at(i), s.qd_at(i), tau, qdd);
      ++i;
      benchmark::DoNotOptimize(qdd.data());
      benchmark::ClobberMemory();
    }
  });
}

void register_generated(const BenchRobot& r, const std::string& peer, const model::KernelTable& t) {
  register_fd(r, peer, [&t](const BenchRobot&) {
    std::vector<double> p(t.params_size / sizeof(double));
    t.default_params(p.data());
    return [&t, p](const auto& q, const auto& qd, const auto& tau, auto& qdd) {
      t.forward_dynamics(p.data(), q.data(), qd.data(), tau.data(), qdd.data());
    };
  });
}

/// `model`: through a generated ArmModel's evaluate_batch, else the table's pointer itself.
void register_batch(const BenchRobot& r, const model::KernelTable& t, bool model) {
  const std::string name =
      "BM_ForwardDynamics/" + r.name() + (model ? "/model_batch" : "/generated_batch");
  benchmark::RegisterBenchmark(name.c_str(), [r, &t, model](benchmark::State& st) {
    const int n = r.dof(), count = static_cast<int>(States::kCount);
    const States s = random_states(n);
    std::vector<double> p(t.params_size / sizeof(double));
    t.default_params(p.data());
    const auto arm = model::make_generated_model(t, r.spec, r.params);
    // Structure of arrays: element i of state k at [i * count + k].
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> q(n, count),
        qd(n, count), tau(n, count), qdd(n, count);
    for (int k = 0; k < count; ++k) {
      q.col(k) = s.q[k], qd.col(k) = s.qd[k];
      tau.col(k) = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
    }
    const double* in[] = {q.data(), qd.data(), tau.data()};
    double* out[] = {qdd.data()};
    for (auto _ : st) {
      if (model)
        arm->evaluate_batch(model::KernelId::forward_dynamics, count, in, out, nullptr);
      else
        t.forward_dynamics_batch(p.data(), count, q.data(), qd.data(), tau.data(), qdd.data());
      benchmark::DoNotOptimize(qdd.data());
      benchmark::ClobberMemory();
    }
    st.counters["time_per_state"] = benchmark::Counter(
        count, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  });
}

void register_all() {
  for (const char* name : {"uarm2", "arm3", "chain7", "iiwa7"}) {
    const BenchRobot r = bench_robot(name);
    register_fd(r, "numeric", [](const BenchRobot& robot) {
      const int n = robot.dof();
      return [p = robot.params, d = model::NumericData(n), M = Eigen::MatrixXd(n, n),
              b = Eigen::VectorXd(n), llt = Eigen::LLT<Eigen::MatrixXd>(n)](
                 const auto& q, const auto& qd, const auto& tau, auto& qdd) mutable {
        mass_matrix(p, d, q, M);
        bias(p, d, q, qd, b);
        llt.compute(M);
        qdd = tau - b;
        llt.solveInPlace(qdd);
      };
    });
    register_fd(r, "kdl", [](const BenchRobot& robot) {
      auto kdl = std::make_unique<peers::KdlForwardDynamics>(robot.params);
      return [kdl = std::move(kdl)](const auto& q, const auto& qd, const auto& tau, auto& qdd) {
        kdl->forward_dynamics(q, qd, tau, qdd);
      };
    });
    register_fd(r, "mujoco", [](const BenchRobot& robot) {
      auto mj = std::make_unique<peers::MujocoChain>(robot.params);
      return [mj = std::move(mj)](const auto& q, const auto& qd, const auto& tau, auto& qdd) {
        mj->forward_dynamics(q, qd, tau, qdd);
      };
    });
    const model::KernelTable& t = table_of(name);
    register_generated(r, "generated", t);
    if (r.name() == "chain7") register_generated(r, "generated_aba", table_of("chain7aba"));
    register_batch(r, t, false);
    register_batch(r, t, true);
  }
}

}  // namespace
}  // namespace underact::bench

int main(int argc, char** argv) {
  return underact::bench::run_benchmarks(argc, argv, underact::bench::register_all);
}
