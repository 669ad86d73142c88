// The torque laws of the paper, one evaluation each, with each peer beside the others:
//
//   BM_JointTorque/ROBOT/PEER       eq. (20), qdrive_dd from eq. (17)
//   BM_BrakedTorque/ROBOT/PEER      eq. (21), passive joints braked
//   BM_CartesianTorque/ROBOT/PEER   eq. (12) (n <= 3)
//
// PEER: generated (the generated kernel through ArmModel), numeric (the numeric reference model
// and runtime/model/torque_laws.h), kdl (M and b from KDL's ChainDynParam, then the same law
// algebra as numeric; for eq. (12) J and Jdot qd from the numeric model, KDL has no Jdot qd),
// generated_batch (the law's NAME_*_batch kernel over the 64 states at once; time_per_state is
// the time per state).
// Run: build/bench/torque_law_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_robots.h"
#include "bench/peers/kdl_chain.h"
#include "runtime/model/generated_model.h"
#include "runtime/model/numeric_model.h"
#include "runtime/model/torque_laws.h"

UNDERACT_DECLARE_KERNEL_TABLE(chain7)  // bench/chain7.yaml, generated for the benchmarks

namespace underact::bench {
namespace {

enum class Law { joint, braked, cartesian };
const char* law_name(Law l) {
  return l == Law::joint    ? "BM_JointTorque"
         : l == Law::braked ? "BM_BrakedTorque"
                            : "BM_CartesianTorque";
}

using LawFn = std::function<int(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& acc, Eigen::VectorXd& tau)>;

void register_law(const BenchRobot& r, Law law, const std::string& peer,
                  std::function<LawFn(const BenchRobot&)> make) {
  const std::string name = std::string(law_name(law)) + "/" + r.name() + "/" + peer;
  benchmark::RegisterBenchmark(name.c_str(), [r, make](benchmark::State& st) {
    const States s = random_states(r.dof());
    const int nr = r.spec.actuated_count();
    const Eigen::VectorXd acc = Eigen::VectorXd::Constant(nr, 0.5);
    Eigen::VectorXd tau(nr);
    LawFn f = make(r);
    std::size_t i = 0;
    for (auto _ : st) {
      benchmark::DoNotOptimize(f(s.q_at(i), s.qd_at(i), acc, tau));
      ++i;
      benchmark::DoNotOptimize(tau.data());
      benchmark::ClobberMemory();
    }
  });
}

LawFn through_model(std::shared_ptr<model::ArmModel> m, Law law) {
  return [m, law](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& acc,
                  Eigen::VectorXd& tau) {
    switch (law) {
      case Law::joint:
        return m->joint_torque(q, qd, acc, tau);
      case Law::braked:
        return m->braked_torque(q, qd, acc, tau);
      default:
        return m->cartesian_torque(q, qd, acc, tau);
    }
  };
}

// KDL computes M and b; the partition algebra is the numeric law's.
LawFn through_kdl(const BenchRobot& r, Law law) {
  struct State {
    State(const BenchRobot& r)
        : kdl(r.params), part(model::Partition::from_spec(r.spec)), d(part), p(r.params) {}
    peers::KdlDynamics kdl;
    model::Partition part;
    model::TorqueLawData d;
    model::Params p;
    Eigen::VectorXd locked;
  };
  auto s = std::make_shared<State>(r);
  return [s, law](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& acc,
                  Eigen::VectorXd& tau) {
    s->kdl.mass_matrix(q, s->d.M);
    switch (law) {
      case Law::joint:
        s->kdl.bias(q, qd, s->d.b);
        return model::joint_torque_law(s->part, s->d, acc, tau);
      case Law::braked:
        s->d.qd_locked = qd;
        for (int j : s->part.passive) s->d.qd_locked[j] = 0.0;
        s->kdl.bias(q, s->d.qd_locked, s->d.b);
        return model::braked_torque_law(s->part, s->d, acc, tau);
      default:
        s->kdl.bias(q, qd, s->d.b);
        jacobian(s->p, s->d.model, q, s->d.J);
        jacobian_dot_qd(s->p, s->d.model, q, qd, s->d.a);
        return model::cartesian_torque_law(s->part, s->d, acc, tau);
    }
  };
}

std::shared_ptr<model::ArmModel> generated(const BenchRobot& r) {
  if (r.name() == "chain7")
    return model::make_generated_model(model::kernel_table_chain7(), r.spec, r.params);
  return model::make_model(r.spec, r.params, model::Backend::generated);
}

const model::KernelTable& table_of(const BenchRobot& r) {
  return r.name() == "chain7" ? model::kernel_table_chain7()
                              : *model::find_compiled_robot(r.name());
}

void register_batch(const BenchRobot& r, Law law) {
  const std::string name = std::string(law_name(law)) + "/" + r.name() + "/generated_batch";
  benchmark::RegisterBenchmark(name.c_str(), [r, law](benchmark::State& st) {
    const model::KernelTable& t = table_of(r);
    const auto batch = law == Law::joint    ? t.joint_torque_batch
                       : law == Law::braked ? t.braked_torque_batch
                                            : t.cartesian_torque_batch;
    const int n = r.dof(), nr = r.spec.actuated_count(), count = static_cast<int>(States::kCount);
    const States s = random_states(n);
    std::vector<double> p(t.params_size / sizeof(double));
    t.default_params(p.data());
    // Structure of arrays: element i of state k at [i * count + k].
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> q(n, count),
        qd(n, count), tau(nr, count);
    for (int k = 0; k < count; ++k) q.col(k) = s.q[k], qd.col(k) = s.qd[k];
    const Eigen::VectorXd acc = Eigen::VectorXd::Constant(nr * count, 0.5);
    std::vector<int> status(static_cast<std::size_t>(count));
    for (auto _ : st) {
      benchmark::DoNotOptimize(
          batch(p.data(), count, q.data(), qd.data(), acc.data(), tau.data(), status.data()));
      benchmark::DoNotOptimize(tau.data());
      benchmark::ClobberMemory();
    }
    st.counters["time_per_state"] = benchmark::Counter(
        count, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  });
}

void register_all() {
  for (const char* name : {"uarm2", "arm3", "chain7"}) {
    const BenchRobot r = bench_robot(name);
    for (Law law : {Law::joint, Law::braked, Law::cartesian}) {
      if (law == Law::cartesian && !r.spec.has_cartesian()) continue;
      register_law(r, law, "generated",
                   [law](const BenchRobot& b) { return through_model(generated(b), law); });
      register_law(r, law, "numeric", [law](const BenchRobot& b) {
        return through_model(model::make_model(b.spec, b.params, model::Backend::numeric), law);
      });
      register_law(r, law, "kdl", [law](const BenchRobot& b) { return through_kdl(b, law); });
      register_batch(r, law);
    }
  }
}

}  // namespace
}  // namespace underact::bench

int main(int argc, char** argv) {
  return underact::bench::run_benchmarks(argc, argv, underact::bench::register_all);
}
