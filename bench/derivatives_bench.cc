// The derivatives of the forward dynamics qdd = M^-1 (tau - b), eq. (1) solved: d qdd / dq,
// d qdd / dqd and M^-1 (= d qdd / d tau), all three at one state, with each peer beside the
// others:
//
//   BM_ForwardDynamicsDerivatives/ROBOT/generated
//       NAME_forward_dynamics_derivatives (underact-gen --derivatives): the three n x n
//       matrices, exact, in one kernel
//   BM_ForwardDynamicsDerivatives/ROBOT/generated_batch
//       NAME_forward_dynamics_derivatives_batch over the 64 states at once; time_per_state is
//       the time per state
//   BM_ForwardDynamicsDerivatives/ROBOT/central_differences
//       the same three matrices by finite differences of our own generated NAME_forward_dynamics:
//       central differences in q and qd (4n evaluations, step 1e-6) and one-sided ones in tau
//       (n more and the unperturbed one: qdd is linear in tau, so they are exact): 5n + 1
//       evaluations of the fastest forward dynamics we have
//   BM_ForwardDynamicsDerivatives/ROBOT/mujoco_transition_fd
//       MuJoCo's mjd_transitionFD (centred, eps 1e-6) on the same model: A (2n x 2n) and B
//       (2n x r, the motors of the actuated joints) of one explicit-Euler step of mj_step, by
//       finite differences (each perturbation one mj_step; MuJoCo skips the position stage
//       where only velocities or controls are perturbed). Euler is MuJoCo's cheapest
//       integrator, so this is its fastest way to the same information: A_euler = I + h F with
//       F the continuous-time Jacobian the rows above give, B_euler = h [0; M^-1 S_a].
//   BM_Linearize/ROBOT/kernels
//       underact::model::linearize (runtime/model/linearization.h): the continuous-time A and B of
//       the actuated inputs from the derivative kernels, as `underact linearize` and an LQR
//       design call it (allocates: it is not a control-cycle call)
//
// for ROBOT = arm3 (Table 1; its kernels in the runtime are generated with the derivatives),
// chain7 (7 links, bench/chain7.yaml, generated with them for this program) and iiwa7
// (robots/iiwa7.urdf, the spatial 7-DoF KUKA LBR iiwa: its compiled-in kernels carry no
// derivatives, to keep the build short, so this program builds them at start-up with
// underact-gen --shared --derivatives into a fresh cache; about a minute, once). The peers'
// results are proven equal in tests/runtime/model/derivatives_test.cc (the numeric model's
// differences and MuJoCo's dynamics differenced at perturbed states). Run:
// build/bench/derivatives_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_robots.h"
#include "bench/peers/mujoco_chain.h"
#include "runtime/model/generated_model.h"
#include "runtime/model/kernel_cache.h"
#include "runtime/model/linearization.h"

UNDERACT_DECLARE_KERNEL_TABLE(chain7)  // bench/chain7.yaml, with its derivatives

namespace underact::bench {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The benchmark's name for a robot and peer.
std::string row(const char* what, const BenchRobot& r, const char* peer) {
  return std::string(what) + "/" + r.name() + "/" + peer;
}

std::vector<double> default_params(const model::KernelTable& t) {
  std::vector<double> p((t.params_size + sizeof(double) - 1) / sizeof(double));
  t.default_params(p.data());
  return p;
}

/// A torque for every joint: the actuated ones' spread over [-1, 1], zero on the passive ones.
Eigen::VectorXd joint_torques(const BenchRobot& r) {
  Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(r.dof(), -1.0, 1.0);
  for (int i = 0; i < r.dof(); ++i)
    if (!r.spec.joints[i].actuated) tau[i] = 0.0;
  return tau;
}

void register_generated(const BenchRobot& r, const model::KernelTable& t,
                        std::shared_ptr<const void> keep) {
  benchmark::RegisterBenchmark(row("BM_ForwardDynamicsDerivatives", r, "generated").c_str(),
                               [r, &t, keep](benchmark::State& st) {
                                 const int n = r.dof();
                                 const States s = random_states(n);
                                 const std::vector<double> p = default_params(t);
                                 const Eigen::VectorXd tau = joint_torques(r);
                                 RowMatrix dq(n, n), dqd(n, n), Minv(n, n);
                                 std::size_t i = 0;
                                 for (auto _ : st) {
                                   t.forward_dynamics_derivatives(
                                       p.data(), s.q_at(i).data(), s.qd_at(i).data(), tau.data(),
                                       dq.data(), dqd.data(), Minv.data());
                                   ++i;
                                   benchmark::DoNotOptimize(dq.data());
                                   benchmark::DoNotOptimize(dqd.data());
                                   benchmark::DoNotOptimize(Minv.data());
                                   benchmark::ClobberMemory();
                                 }
                               });
  benchmark::RegisterBenchmark(
      row("BM_ForwardDynamicsDerivatives", r, "generated_batch").c_str(),
      [r, &t, keep](benchmark::State& st) {
        const int n = r.dof(), count = static_cast<int>(States::kCount);
        const States s = random_states(n);
        const std::vector<double> p = default_params(t);
        // Structure of arrays: element i of state k at [i * count + k].
        RowMatrix q(n, count), qd(n, count), tau(n, count), dq(n * n, count), dqd(n * n, count),
            Minv(n * n, count);
        for (int k = 0; k < count; ++k) {
          q.col(k) = s.q[k], qd.col(k) = s.qd[k];
          tau.col(k) = joint_torques(r);
        }
        for (auto _ : st) {
          t.forward_dynamics_derivatives_batch(p.data(), count, q.data(), qd.data(), tau.data(),
                                               dq.data(), dqd.data(), Minv.data());
          benchmark::DoNotOptimize(dq.data());
          benchmark::DoNotOptimize(dqd.data());
          benchmark::DoNotOptimize(Minv.data());
          benchmark::ClobberMemory();
        }
        st.counters["time_per_state"] = benchmark::Counter(
            count, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
      });
  benchmark::RegisterBenchmark(
      row("BM_ForwardDynamicsDerivatives", r, "central_differences").c_str(),
      [r, &t, keep](benchmark::State& st) {
        const int n = r.dof();
        const States s = random_states(n);
        const std::vector<double> p = default_params(t);
        const Eigen::VectorXd tau0 = joint_torques(r);
        constexpr double h = 1e-6;
        Eigen::VectorXd q(n), qd(n), tau(n), plus(n), minus(n), base(n);
        Eigen::MatrixXd dq(n, n), dqd(n, n), Minv(n, n);
        auto fd = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
                      Eigen::VectorXd& qdd) {
          t.forward_dynamics(p.data(), a.data(), b.data(), c.data(), qdd.data());
        };
        std::size_t i = 0;
        for (auto _ : st) {
          q = s.q_at(i), qd = s.qd_at(i), tau = tau0;
          ++i;
          for (int j = 0; j < n; ++j) {
            q[j] += h, fd(q, qd, tau, plus);
            q[j] -= 2 * h, fd(q, qd, tau, minus);
            q[j] += h;
            dq.col(j) = (plus - minus) / (2 * h);
            qd[j] += h, fd(q, qd, tau, plus);
            qd[j] -= 2 * h, fd(q, qd, tau, minus);
            qd[j] += h;
            dqd.col(j) = (plus - minus) / (2 * h);
          }
          fd(q, qd, tau, base);
          for (int j = 0; j < n; ++j) {  // linear in tau: a unit step is exact
            tau[j] += 1.0, fd(q, qd, tau, plus);
            tau[j] -= 1.0;
            Minv.col(j) = plus - base;
          }
          benchmark::DoNotOptimize(dq.data());
          benchmark::DoNotOptimize(dqd.data());
          benchmark::DoNotOptimize(Minv.data());
          benchmark::ClobberMemory();
        }
        st.counters["evaluations"] = 5 * n + 1;
      });
}

void register_mujoco(const BenchRobot& r) {
  benchmark::RegisterBenchmark(
      row("BM_ForwardDynamicsDerivatives", r, "mujoco_transition_fd").c_str(),
      [r](benchmark::State& st) {
        const int n = r.dof();
        const States s = random_states(n);
        peers::MujocoChain mj(r.params);
        mjModel* m = mj.model();
        mjData* d = mj.data();
        m->opt.integrator = mjINT_EULER;
        const int nx = 2 * m->nv + m->na;
        std::vector<mjtNum> A(static_cast<std::size_t>(nx * nx)),
            B(static_cast<std::size_t>(nx * m->nu));
        const Eigen::VectorXd tau = joint_torques(r);
        int k = 0;
        for (int j = 0; j < n; ++j)
          if (r.spec.joints[j].actuated) d->ctrl[k++] = tau[j];
        std::size_t i = 0;
        for (auto _ : st) {
          for (int j = 0; j < n; ++j) d->qpos[j] = s.q_at(i)[j], d->qvel[j] = s.qd_at(i)[j];
          ++i;
          mjd_transitionFD(m, d, 1e-6, 1, A.data(), m->nu ? B.data() : nullptr, nullptr, nullptr);
          benchmark::DoNotOptimize(A.data());
          benchmark::DoNotOptimize(B.data());
          benchmark::ClobberMemory();
        }
      });
}

void register_linearize(const BenchRobot& r, const model::KernelTable& t,
                        std::shared_ptr<const void> keep) {
  benchmark::RegisterBenchmark(
      row("BM_Linearize", r, "kernels").c_str(), [r, &t, keep](benchmark::State& st) {
        const States s = random_states(r.dof());
        const auto model = model::make_generated_model(t, r.spec, r.params);
        const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(r.spec.actuated_count(), -1, 1);
        std::size_t i = 0;
        for (auto _ : st) {
          const model::LinearModel lin = linearize(*model, s.q_at(i), s.qd_at(i), tau, {});
          ++i;
          benchmark::DoNotOptimize(lin.A.data());
        }
      });
}

void register_all() {
  // iiwa7's kernels with their derivatives, built once into a fresh cache.
  const std::string cache =
      (std::filesystem::temp_directory_path() / "underact-derivatives-bench-cache").string();
  std::filesystem::remove_all(cache);
  model::set_kernel_options({true, "", cache, true});
  for (const char* name : {"arm3", "chain7", "iiwa7"}) {
    const BenchRobot r = bench_robot(name);
    std::shared_ptr<const model::LoadedKernels> loaded;
    const model::KernelTable* t = nullptr;
    if (r.name() == "chain7") {
      t = &model::kernel_table_chain7();
    } else if (r.name() == "iiwa7") {
      std::fprintf(stderr,
                   "derivatives_bench: generating iiwa7's kernels with derivatives "
                   "into %s ...\n",
                   cache.c_str());
      loaded = model::cached_kernels(r.spec);
      t = &loaded->table();
    } else {
      t = model::find_compiled_robot(r.name());
    }
    register_generated(r, *t, loaded);
    register_mujoco(r);
    register_linearize(r, *t, loaded);
  }
}

}  // namespace
}  // namespace underact::bench

int main(int argc, char** argv) {
  return underact::bench::run_benchmarks(argc, argv, underact::bench::register_all);
}
