// The generated derivative kernels (inverse_dynamics_derivatives, forward_dynamics_derivatives:
// docs/abi.md, "Derivative kernels") on the robots of robots/, the test robots generated with
// them and random planar (general geometry) and spatial arms generated at run time: against
// central differences of the numeric model (its inverse and its forward dynamics), M^-1 M = I,
// against central differences of MuJoCo's own forward dynamics, and without a heap call.
// (The batched forms against the scalar ones, and both backends' evaluate without a heap call:
// kernel_registry_test.cc, for every kernel of the registry.)
#include <fmt/format.h>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/peers/mujoco_chain.h"
#include "description/robot_description.h"
#include "runtime/model/generated_model.h"
#include "runtime/model/numeric_model.h"
#include "tests/support/heap_counter.h"
#include "tests/support/random_spatial_arm.h"
#include "tests/support/random_spec.h"
#include "tests/support/run_time_kernels.h"
#include "tests/support/test_robots.h"

using namespace underact;
using underact::testing::RandomArm;
using underact::testing::TestRobot;

namespace {

// The robots of robots/ with them (uarm2, arm3: robots/CMakeLists.txt), tchain3, tgeom3 (the
// general geometry) and tspatial3 (spatial, a prismatic joint), and random arms with their
// derivative kernels generated at run time: planar with the general geometry (n = 2, 4) and
// spatial with prismatic joints (n = 3).
const std::vector<TestRobot>& derivative_robots() {
  static const std::vector<TestRobot> robots = [] {
    std::vector<TestRobot> out;
    for (const char* name : {"uarm2", "arm3"}) {
      const std::string yaml = fmt::format("{}/robots/{}.yaml", UNDERACT_SOURCE_DIR, name);
      out.push_back({model::find_compiled_robot(name),
                     description::load_robot_description(
                         std::filesystem::exists(yaml)
                             ? yaml
                             : fmt::format("{}/robots/{}.urdf", UNDERACT_SOURCE_DIR, name))});
    }
    for (const model::KernelTable* t :
         {&model::kernel_table_tchain3(), &model::kernel_table_tgeom3(),
          &model::kernel_table_tspatial3()})
      out.push_back({t, description::load_robot_spec(
                            fmt::format("{}/tests/specs/{}.yaml", UNDERACT_SOURCE_DIR, t->name))});
    RandomArm rnd(50);
    for (auto& r : underact::testing::generated_at_run_time(
             "dgeom", {2, 4},
             [&](int n) { return underact::testing::random_spec(rnd, n, 1, true); },
             [&](const description::RobotSpec& s) {
               return underact::testing::spec_yaml(
                   underact::testing::with_values(s, rnd.params(s)));
             },
             [](const description::RobotSpec& s) { return s.has_general_geometry(); }, true))
      out.push_back(std::move(r));
    for (auto& r : underact::testing::generated_at_run_time(
             "dspatial", {3},
             [&](int n) {
               return underact::testing::random_spatial_arm(rnd, n, {.prismatic = 0.4});
             },
             underact::testing::spatial_spec_yaml,
             [](const description::RobotSpec& s) { return s.spatial; }, true))
      out.push_back(std::move(r));
    return out;
  }();
  return robots;
}

double deriv_max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// max |a - b| / max |b|: relative to the matrix's scale (single entries may be zero).
double deriv_gap(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return deriv_max_abs(a - b) / deriv_max_abs(b);
}

// d f / d x at x by numeric_model.h's five-point central differences, f(x) -> dim rows.
template <class F>
Eigen::MatrixXd deriv_central(const Eigen::VectorXd& x0, int rows, F f) {
  Eigen::MatrixXd D(rows, x0.size());
  Eigen::VectorXd x = x0, up(rows), down(rows);
  model::central_differences(x, f, D, up, down);
  return D;
}

}  // namespace

TEST_CASE("every robot under test has its derivative kernels, and the numeric backend too",
          "[generated][derivatives]") {
  for (const TestRobot& r : derivative_robots()) {
    INFO(r.spec.name);
    REQUIRE(r.table != nullptr);
    CHECK(model::kernel_mismatch(*r.table, r.spec).empty());
    CHECK(r.table->inverse_dynamics_derivatives_batch != nullptr);
    CHECK(model::make_generated_model(*r.table, r.spec, model::Params::from_spec(r.spec))
              ->has_derivatives());
    CHECK(model::make_numeric_model(r.spec, model::Params::from_spec(r.spec))->has_derivatives());
  }
}

TEST_CASE("generated derivatives equal central differences of the numeric model",
          "[generated][derivatives]") {
  // The numeric model's inverse_dynamics_derivatives are central differences of its own
  // inverse dynamics (five-point, numeric_model.h: about 1e-13 of the scale off the exact
  // derivative); the forward dynamics' derivatives are checked against central differences of
  // its forward dynamics itself, which also witnesses the identity d qdd / dx = -M^-1 d tau / dx
  // the kernel is built on (their rounding error is M's condition, up to about 1e5 on iiwa7,
  // times that). Relative 1e-6 of each matrix's scale.
  RandomArm rnd(51);
  for (const TestRobot& r : derivative_robots()) {
    const int n = r.spec.dof();
    for (int set = 0; set < 3; ++set) {
      const model::Params p = rnd.params(r.spec);
      auto gen = model::make_generated_model(*r.table, r.spec, p);
      auto num = model::make_numeric_model(r.spec, p);
      Eigen::MatrixXd dq(n, n), dqd(n, n), num_dq(n, n), num_dqd(n, n), Minv(n, n), M(n, n);
      for (int k = 0; k < 5; ++k) {
        const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n), qdd = rnd.vector(n, 5),
                              tau = rnd.vector(n, 5);
        INFO(r.spec.name << " set " << set << " state " << k);
        gen->inverse_dynamics_derivatives(q, qd, qdd, dq, dqd);
        num->inverse_dynamics_derivatives(q, qd, qdd, num_dq, num_dqd);
        CHECK(deriv_gap(dq, num_dq) <= 1e-6);
        CHECK(deriv_gap(dqd, num_dqd) <= 1e-6);

        gen->forward_dynamics_derivatives(q, qd, tau, dq, dqd, Minv);
        auto fd_in_q = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) {
          num->forward_dynamics(x, qd, tau, out);
        };
        auto fd_in_qd = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) {
          num->forward_dynamics(q, x, tau, out);
        };
        CHECK(deriv_gap(dq, deriv_central(q, n, fd_in_q)) <= 1e-6);
        CHECK(deriv_gap(dqd, deriv_central(qd, n, fd_in_qd)) <= 1e-6);
        num->mass_matrix(q, M);
        CHECK(deriv_max_abs(Minv * M - Eigen::MatrixXd::Identity(n, n)) <= 1e-9);
        CHECK(deriv_max_abs(Minv - Minv.transpose()) <= 1e-12 * deriv_max_abs(Minv));
        // The numeric backend's forward derivatives (by its inverse dynamics' differences).
        Eigen::MatrixXd ndq(n, n), ndqd(n, n), nMinv(n, n);
        num->forward_dynamics_derivatives(q, qd, tau, ndq, ndqd, nMinv);
        CHECK(deriv_gap(dq, ndq) <= 1e-6);
        CHECK(deriv_gap(dqd, ndqd) <= 1e-6);
        CHECK(deriv_gap(Minv, nMinv) <= 1e-10);
      }
    }
  }
}

TEST_CASE("generated d qdd / dq and d qdd / dqd equal central differences of MuJoCo's qdd",
          "[generated][derivatives][mujoco]") {
  // MuJoCo's own model of the arm (bench/peers: no friction, damping or limits), mj_forward at
  // q and qd moved by +-h and +-2h along each coordinate (numeric_model.h's five-point central
  // differences, h about 1e-3 max(1, |x_j|)). Its qacc agrees with ours to about 1e-10
  // relative (generated_model_test.cc checks 1e-9): its rounding, about eps times M's condition
  // (up to 1e5 on iiwa7), 2e-11 |qdd|, becomes about 1.5 * 2e-11 / h = 3e-8 of the derivative's
  // scale, and the truncation error h^4 / 30 times the fifth derivative about 1e-13; 1e-6 of
  // the matrix's scale leaves a factor of 30 (the planar arm3 and the spatial tspatial3, with a
  // prismatic joint; robots/'s spatial arms are compiled without their derivatives).
  RandomArm rnd(52);
  for (const TestRobot& r : derivative_robots()) {
    const std::string name = r.spec.name;
    if (name != "arm3" && name != "tspatial3") continue;
    const int n = r.spec.dof();
    for (int set = 0; set < 2; ++set) {
      const model::Params p = rnd.params(r.spec);
      auto gen = model::make_generated_model(*r.table, r.spec, p);
      peers::MujocoChain mj(p);
      Eigen::MatrixXd dq(n, n), dqd(n, n), Minv(n, n);
      for (int k = 0; k < 5; ++k) {
        const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n), tau = rnd.vector(n, 5);
        gen->forward_dynamics_derivatives(q, qd, tau, dq, dqd, Minv);
        auto mj_in_q = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) {
          mj.forward_dynamics(x, qd, tau, out);
        };
        auto mj_in_qd = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) {
          mj.forward_dynamics(q, x, tau, out);
        };
        INFO(name << " set " << set << " state " << k);
        CHECK(deriv_gap(dq, deriv_central(q, n, mj_in_q)) <= 1e-6);
        CHECK(deriv_gap(dqd, deriv_central(qd, n, mj_in_qd)) <= 1e-6);
      }
    }
  }
}

TEST_CASE("the derivative kernels call the heap nowhere, scalar or batched, typed or not",
          "[generated][derivatives][alloc]") {
  for (const TestRobot& r : derivative_robots()) {
    const int n = r.spec.dof(), count = 50;
    auto gen = model::make_generated_model(*r.table, r.spec, model::Params::from_spec(r.spec));
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.3), qd = q, x = q;
    Eigen::MatrixXd A(n, n), B(n, n), C(n, n);
    std::vector<double> in(static_cast<std::size_t>(3 * n * count), 0.2),
        out(static_cast<std::size_t>(3 * n * n * count));
    const double* ins[] = {in.data(), in.data() + n * count, in.data() + 2 * n * count};
    double* outs[] = {out.data(), out.data() + n * n * count, out.data() + 2 * n * n * count};
    underact::testing::HeapCounter heap;
    gen->inverse_dynamics_derivatives(q, qd, x, A, B);
    gen->forward_dynamics_derivatives(q, qd, x, A, B, C);
    gen->evaluate_batch(model::KernelId::inverse_dynamics_derivatives, count, ins, outs, nullptr);
    gen->evaluate_batch(model::KernelId::forward_dynamics_derivatives, count, ins, outs, nullptr);
    const std::size_t calls = heap.calls();  // before INFO, which allocates
    INFO(r.spec.name);
    CHECK(calls == 0);
  }
}
