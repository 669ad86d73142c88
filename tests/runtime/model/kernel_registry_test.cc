// ArmModel over the kernel registry (runtime/model/kernel_registry.h), for both backends:
// evaluate gives what the typed methods give on the C ABI's row-major arrays; evaluate_batch
// over structure-of-arrays states gives what evaluate gives state by state (to 1e-12), runs the
// generated batched kernel exactly where the registry has one, and allocates nothing; the
// Cartesian law's kernel is refused on an arm without it, the derivatives on generated kernels
// without them.
#include "runtime/model/kernel_registry.h"

#include <catch2/catch.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "description/robot_description.h"
#include "runtime/model/generated_model.h"
#include "tests/support/heap_counter.h"
#include "tests/support/random_arm.h"
#include "tests/support/test_robots.h"

using namespace underact;
using underact::testing::HeapCounter;

namespace {

// uarm2 and arm3 (robots/, Cartesian law), tchain5 and tgeom4 (tests/specs/, n > 3; tgeom4 with
// the general geometry), the spatial spatial4 (robots/), each by both backends on random
// parameters. The robots of robots/ have the derivative kernels, tchain5 and tgeom4 not.
std::vector<std::unique_ptr<model::ArmModel>> models() {
  underact::testing::RandomArm rnd(77);
  std::vector<std::unique_ptr<model::ArmModel>> out;
  const std::pair<const char*, const model::KernelTable*> robots[] = {
      {UNDERACT_SOURCE_DIR "/robots/uarm2.yaml", model::find_compiled_robot("uarm2")},
      {UNDERACT_SOURCE_DIR "/robots/arm3.yaml", model::find_compiled_robot("arm3")},
      {UNDERACT_SOURCE_DIR "/tests/specs/tchain5.yaml", &model::kernel_table_tchain5()},
      {UNDERACT_SOURCE_DIR "/tests/specs/tgeom4.yaml", &model::kernel_table_tgeom4()},
      {UNDERACT_SOURCE_DIR "/robots/spatial4.urdf", model::find_compiled_robot("spatial4")}};
  for (const auto& [file, table] : robots) {
    const auto spec = description::load_robot_description(file);
    REQUIRE(table != nullptr);
    model::Params p = rnd.params(spec);
    out.push_back(model::make_generated_model(*table, spec, p));
    out.push_back(model::make_numeric_model(spec, p));
  }
  return out;
}

bool has(const model::ArmModel& m, const model::KernelInfo& e) { return m.has_kernel(e.id); }

// Random values for kernel k's inputs over `count` states (structure of arrays), and room for
// its outputs: arrays[i] is array i of the registry's list, inputs then outputs.
struct States {
  std::vector<std::vector<double>> arrays;
  std::vector<const double*> in;
  std::vector<double*> out;
  std::vector<int> status;
  States(const model::ArmModel& m, model::KernelId k, int count, std::mt19937& rng)
      : status(count, -1) {
    const model::KernelInfo& e = model::kernel_info(k);
    const int inputs = model::array_count(e.inputs), outputs = model::array_count(e.outputs);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int i = 0; i < inputs + outputs; ++i) {
      std::vector<double> a(static_cast<std::size_t>(m.array_shape(k, i).size() * count), -7.0);
      if (i < inputs)
        for (double& x : a) x = u(rng);
      arrays.push_back(std::move(a));
    }
    for (int i = 0; i < inputs; ++i) in.push_back(arrays[i].data());
    for (int i = 0; i < outputs; ++i) out.push_back(arrays[inputs + i].data());
  }
};

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

TEST_CASE("the registry: one entry per kernel, known arrays, the laws cite their equations",
          "[registry]") {
  for (int i = 0; i < model::kKernelCount; ++i) {
    const model::KernelInfo& e = model::kKernels[i];
    INFO(e.name);
    CHECK(static_cast<int>(e.id) == i);
    CHECK(&model::kernel_info(e.id) == &e);
    for (int j = 0; j < i; ++j) CHECK(std::string(model::kKernels[j].name) != e.name);
    CHECK(model::array_count(e.inputs) >= 1);
    CHECK(model::array_count(e.inputs) <= model::kMaxKernelInputs);
    CHECK(model::array_count(e.outputs) >= 1);
    CHECK(model::array_count(e.outputs) <= model::kMaxKernelOutputs);
    CHECK(model::array_name(e.inputs, 0) == "q");
    for (const char* list : {e.inputs, e.outputs})
      for (int a = 0; a < model::array_count(list); ++a) {
        INFO(model::array_name(list, a));
        CHECK(model::array_shape(model::array_name(list, a), 5, 2, 3, false).rows > 0);
        CHECK(model::array_shape(model::array_name(list, a), 5, 2, 3, true).rows > 0);
      }
    if (e.status) CHECK(std::string(e.equation).size() > 2);
    CHECK(std::string(e.doc).size() > 10);
  }
  CHECK(model::array_shape("M", 4, 2, 2, false).size() == 16);
  CHECK(model::array_shape("J", 4, 2, 2, false).cols == 4);
  CHECK(model::array_shape("J", 4, 2, 2, false).rows == 3);
  CHECK(model::array_shape("J", 4, 2, 2, true).rows == 6);  // linear, then angular
  CHECK(model::array_shape("a", 4, 2, 2, true).rows == 6);
  CHECK(model::array_shape("R", 4, 2, 2, true).size() == 9);
  CHECK(model::array_shape("x", 4, 2, 2, true).rows == 3);
  CHECK(model::array_shape("hold", 4, 3, 1, false).rows == 1);
  CHECK(model::array_shape("nothing", 4, 2, 2, false).rows == -1);
  CHECK(model::array_count("q qd  tau") == 3);
  CHECK(model::array_name("q qd tau", 2) == "tau");
  CHECK(model::array_name("q qd tau", 3).empty());
}

TEST_CASE("evaluate gives the typed methods' results on row-major arrays, both backends",
          "[registry]") {
  std::mt19937 rng(5);
  for (const auto& m : models()) {
    INFO(m->backend() << " n = " << m->dof());
    const int n = m->dof(), r = m->partition().r();
    States s(*m, model::KernelId::jacobian, 1, rng);  // J is not symmetric: its layout shows
    REQUIRE(m->evaluate(model::KernelId::jacobian, s.in.data(), s.out.data()) == 0);
    Eigen::MatrixXd J(m->task_rows(), n);
    m->jacobian(Eigen::Map<const Eigen::VectorXd>(s.in[0], n), J);
    for (int i = 0; i < m->task_rows(); ++i)
      for (int j = 0; j < n; ++j) CHECK(s.out[0][i * n + j] == J(i, j));

    States d(*m, model::KernelId::dynamics, 1, rng);
    m->evaluate(model::KernelId::dynamics, d.in.data(), d.out.data());
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd b(n);
    m->dynamics(Eigen::Map<const Eigen::VectorXd>(d.in[0], n),
                Eigen::Map<const Eigen::VectorXd>(d.in[1], n), M, b);
    for (int i = 0; i < n; ++i) {
      CHECK(d.out[1][i] == b[i]);
      for (int j = 0; j < n; ++j) CHECK(d.out[0][i * n + j] == M(i, j));
    }

    States t(*m, model::KernelId::joint_torque, 1, rng);
    Eigen::VectorXd tau(r);
    const int status = m->joint_torque(Eigen::Map<const Eigen::VectorXd>(t.in[0], n),
                                       Eigen::Map<const Eigen::VectorXd>(t.in[1], n),
                                       Eigen::Map<const Eigen::VectorXd>(t.in[2], r), tau);
    CHECK(m->evaluate(model::KernelId::joint_torque, t.in.data(), t.out.data()) == status);
    for (int i = 0; i < r; ++i) CHECK(t.out[0][i] == tau[i]);
  }
}

TEST_CASE("evaluate_batch agrees with evaluate state by state for every kernel, both backends",
          "[registry]") {
  std::mt19937 rng(11);
  for (const auto& m : models()) {
    const bool generated = std::string(m->backend()) == "generated";
    for (const model::KernelInfo& e : model::kKernels) {
      INFO(m->backend() << " n = " << m->dof() << ": " << e.name);
      CHECK(m->batched(e.id) == (generated && e.batch && has(*m, e)));
      if (!has(*m, e)) continue;
      const int count = 7;
      States batch(*m, e.id, count, rng);
      const int failed =
          m->evaluate_batch(e.id, count, batch.in.data(), batch.out.data(), batch.status.data());
      const int inputs = model::array_count(e.inputs), outputs = model::array_count(e.outputs);
      int expected_failed = 0;
      for (int k = 0; k < count; ++k) {  // state k alone
        std::vector<std::vector<double>> one(static_cast<std::size_t>(inputs + outputs));
        std::vector<const double*> in;
        std::vector<double*> out;
        for (int i = 0; i < inputs + outputs; ++i) {
          const int size = m->array_shape(e.id, i).size();
          for (int j = 0; j < size; ++j)
            one[i].push_back(i < inputs ? batch.in[i][j * count + k] : 0.0);
        }
        for (int i = 0; i < inputs; ++i) in.push_back(one[i].data());
        for (int i = 0; i < outputs; ++i) out.push_back(one[inputs + i].data());
        const int status = m->evaluate(e.id, in.data(), out.data());
        expected_failed += status;
        if (e.status) CHECK(batch.status[k] == status);
        for (int i = 0; i < outputs; ++i) {
          const int size = m->array_shape(e.id, inputs + i).size();
          std::vector<double> diff(static_cast<std::size_t>(size));
          for (int j = 0; j < size; ++j) diff[j] = batch.out[i][j * count + k] - out[i][j];
          CHECK(max_abs(diff) <= 1e-12 * (1.0 + max_abs(one[inputs + i])));
        }
      }
      CHECK(failed == (e.status ? expected_failed : 0));
    }
  }
}

TEST_CASE("evaluate and evaluate_batch allocate nothing, both backends", "[registry][alloc]") {
  std::mt19937 rng(3);
  for (const auto& m : models()) {
    for (const model::KernelInfo& e : model::kKernels) {
      if (!has(*m, e)) continue;
      States one(*m, e.id, 1, rng), many(*m, e.id, 300, rng);
      HeapCounter heap;
      m->evaluate(e.id, one.in.data(), one.out.data());
      m->evaluate_batch(e.id, 300, many.in.data(), many.out.data(), many.status.data());
      const std::size_t calls = heap.calls();  // before INFO, which allocates
      INFO(m->backend() << " n = " << m->dof() << ": " << e.name);
      CHECK(calls == 0);
    }
  }
}

TEST_CASE("the Cartesian law's kernel is refused on an arm without it, both backends",
          "[registry]") {
  std::mt19937 rng(9);
  for (const auto& m : models()) {
    if (m->partition().has_cartesian()) continue;
    INFO(m->backend() << " n = " << m->dof());
    States s(*m, model::KernelId::cartesian_torque, 4, rng);
    CHECK_FALSE(m->batched(model::KernelId::cartesian_torque));
    CHECK_THROWS_WITH(m->evaluate(model::KernelId::cartesian_torque, s.in.data(), s.out.data()),
                      Catch::Contains("has no Cartesian law"));
    CHECK_THROWS_AS(m->evaluate_batch(model::KernelId::cartesian_torque, 4, s.in.data(),
                                      s.out.data(), s.status.data()),
                    std::logic_error);
  }
}

TEST_CASE("the derivative kernels are refused by generated kernels without them",
          "[registry][derivatives]") {
  std::mt19937 rng(13);
  for (const auto& m : models()) {
    const bool generated = std::string(m->backend()) == "generated";
    // robots/'s planar arms have them (uarm2, arm3); spatial4, tchain5 and tgeom4 not.
    const bool derivatives = !generated || (m->dof() <= 3 && !m->partition().spatial);
    INFO(m->backend() << " n = " << m->dof());
    CHECK(m->has_derivatives() == derivatives);
    if (derivatives) continue;
    for (model::KernelId k : {model::KernelId::inverse_dynamics_derivatives,
                              model::KernelId::forward_dynamics_derivatives}) {
      CHECK_FALSE(m->has_kernel(k));
      States s(*m, k, 2, rng);
      CHECK_THROWS_WITH(m->evaluate(k, s.in.data(), s.out.data()),
                        Catch::Contains("generated without their derivatives") &&
                            Catch::Contains("--derivatives"));
      CHECK_THROWS_AS(m->evaluate_batch(k, 2, s.in.data(), s.out.data(), nullptr),
                      std::logic_error);
    }
  }
}

TEST_CASE("the regressor kernel is refused by generated kernels without it", "[registry]") {
  std::mt19937 rng(17);
  for (const auto& m : models()) {
    const bool generated = std::string(m->backend()) == "generated";
    // robots/'s planar arms have it (uarm2, arm3); spatial4, tchain5 and tgeom4 not.
    const bool regressor = !generated || (m->dof() <= 3 && !m->partition().spatial);
    INFO(m->backend() << " n = " << m->dof());
    CHECK(m->has_regressor() == regressor);
    CHECK(m->has_kernel(model::KernelId::regressor) == regressor);
    if (regressor) continue;
    States s(*m, model::KernelId::regressor, 2, rng);
    CHECK_THROWS_WITH(
        m->evaluate(model::KernelId::regressor, s.in.data(), s.out.data()),
        Catch::Contains("generated without their regressor") && Catch::Contains("--regressor"));
  }
}
