// The spatial derivation (generator/spatial_recursive_model.h), checked numerically against the
// runtime's independent spatial model (runtime/model/spatial_model.h, itself checked against
// MuJoCo and KDL in tests/runtime/model/spatial_model_test.cc): every kernel a spatial arm has,
// its straight-line program run statement by statement on numbers, before and after the
// optimiser, equals the numeric ArmModel's evaluate of the same registry kernel, on random arms
// with prismatic joints, random states and random parameters.
#include <fmt/format.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "description/rigid_body.h"
#include "generator/kernels.h"
#include "generator/optimiser.h"
#include "generator/symbols.h"
#include "runtime/model/arm_model.h"
#include "runtime/model/kernel_registry.h"
#include "tests/support/random_spatial_arm.h"

using namespace underact;
using namespace underact::gen;

namespace {

// The value of a leaf symbol from its C text ("q[2]", "p->first_moment[1][0]", ...): the
// kernel's inputs by name, the parameters from `p` (a link's first moment and inertia about its
// origin in the linear form the runtime converts them to, description::linear_inertia).
std::optional<double> leaf_value(const std::string& c,
                                 const std::map<std::string, std::vector<double>>& inputs,
                                 const model::Params& p) {
  int i = 0, k = 0;
  char field[32] = {0};
  if (std::sscanf(c.c_str(), "p->%31[a-z_][%d][%d]", field, &i, &k) == 3) {
    const std::string f = field;
    const auto com = p.com3.col(i);
    const auto I = p.inertia3.col(i);
    const description::LinearInertia l = description::linear_inertia(
        p.mass[i], {com[0], com[1], com[2]}, {I[0], I[1], I[2], I[3], I[4], I[5]});
    if (f == "first_moment") return l.first_moment[static_cast<std::size_t>(k)];
    if (f == "origin_inertia") return l.origin_inertia[static_cast<std::size_t>(k)];
  } else if (std::sscanf(c.c_str(), "p->%31[a-z][%d]", field, &i) == 2) {
    const std::string f = field;
    if (f == "mass") return p.mass[i];
    if (f == "gravity") return p.gravity3[i];
  } else if (std::sscanf(c.c_str(), "%31[a-z_][%d]", field, &i) == 2) {
    // Another kernel's input (every kernel shares the symbols): never read by this one.
    const auto it = inputs.find(field);
    if (it == inputs.end()) return std::nullopt;
    return it->second.at(static_cast<std::size_t>(i));
  }
  FAIL("a leaf of no known kind: " << c);
  return std::nullopt;
}

// Runs kernel `k` on numbers: each statement's value with everything before it substituted.
// Returns its outputs, flattened in order, and its status (1 where a guard failed).
std::pair<std::vector<double>, int> run(const Kernel& k, const ModelSymbols& sym,
                                        const std::map<std::string, std::vector<double>>& inputs,
                                        const model::Params& p) {
  GiNaC::exmap values;
  for (const auto& [s, c] : sym.c_names)
    if (const auto v = leaf_value(c, inputs, p)) values[s] = GiNaC::numeric(*v);
  auto number = [&](const ex& e) {
    const ex v = e.subs(values, GiNaC::subs_options::no_pattern).evalf();
    REQUIRE(GiNaC::is_a<GiNaC::numeric>(v));
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  };
  int status = 0;
  for (const Statement& s : k.body) {
    if (s.kind == Statement::Kind::assign)
      values[s.target] = GiNaC::numeric(number(s.value));
    else if (!(std::fabs(number(s.value)) > number(s.bound)))
      status = 1;
  }
  std::vector<double> out;
  for (const Array& a : k.outputs)
    for (const ex& e : a.elements) out.push_back(status ? 0.0 : number(e));
  return {out, status};
}

}  // namespace

TEST_CASE("the spatial kernels equal the numeric spatial model", "[generator][spatial]") {
  testing::RandomArm rnd(20261217);
  for (int trial = 0; trial < 6; ++trial) {
    const int n = 2 + trial % 4;  // 2..5 joints, joint 2 passive
    description::RobotSpec spec = testing::random_spatial_arm(rnd, n);
    description::read_control(spec, nullptr);
    INFO("trial " << trial << ", n = " << n);
    const ModelSymbols sym = make_symbols(spec, false);
    // forward_dynamics both ways (LDL^T, then the articulated bodies), each checked below;
    // generate() emits the one with the shorter critical path.
    const std::vector<Kernel> kernels = derive_kernels(spec, sym);
    std::vector<Kernel> emitted;
    std::vector<std::string> methods;
    for (const Kernel& k : kernels) {
      if (k.name == "forward_dynamics") methods.push_back(k.method);
      if (emitted.empty() || emitted.back().name != k.name) emitted.push_back(k);
    }
    CHECK(methods == std::vector<std::string>{"LDL^T", "ABA"});
    CHECK_NOTHROW(check_against_registry(spec, emitted));
    // The model's own parameters differ from the spec's: they are run-time inputs.
    model::Params p = model::Params::from_spec(spec).scaled(rnd.uniform(0.5, 1.5));
    p.gravity3 = {rnd.uniform(-9, 9), rnd.uniform(-9, 9), rnd.uniform(-9, 9)};
    const auto model = model::make_numeric_model(spec, p);
    for (const Kernel& raw : kernels) {
      const model::KernelInfo& e = model::kKernels[static_cast<int>([&] {
        for (const model::KernelInfo& x : model::kKernels)
          if (raw.name == x.name) return x.id;
        FAIL("not a registry kernel: " << raw.name);
        return model::KernelId::mass_matrix;
      }())];
      INFO(e.name);
      // Random inputs of the registry's shapes (q's slides within ±0.5 m).
      std::map<std::string, std::vector<double>> inputs;
      std::vector<const double*> in;
      const int ins = model::array_count(e.inputs), outs = model::array_count(e.outputs);
      for (int i = 0; i < ins; ++i) {
        const std::string name(model::array_name(e.inputs, i));
        std::vector<double>& v = inputs[name];
        if (name == "q") {
          const Eigen::VectorXd q = testing::random_positions(rnd, spec);
          v.assign(q.data(), q.data() + n);
        } else {
          for (int j = 0; j < model->array_shape(e.id, i).size(); ++j)
            v.push_back(rnd.uniform(-2, 2));
        }
        in.push_back(v.data());
      }
      std::vector<std::vector<double>> expected(static_cast<std::size_t>(outs));
      std::vector<double*> out;
      for (int i = 0; i < outs; ++i) {
        expected[static_cast<std::size_t>(i)].resize(
            static_cast<std::size_t>(model->array_shape(e.id, ins + i).size()));
        out.push_back(expected[static_cast<std::size_t>(i)].data());
      }
      const int expected_status = model->evaluate(e.id, in.data(), out.data());
      std::vector<double> flat;
      for (const auto& v : expected) flat.insert(flat.end(), v.begin(), v.end());
      double scale = 1e-300;
      for (double x : flat) scale = std::max(scale, std::fabs(x));
      for (const Kernel* k : std::array<const Kernel*, 2>{&raw, nullptr}) {
        const Kernel opt = k ? Kernel{} : optimise(raw);
        const auto [got, status] = run(k ? *k : opt, sym, inputs, p);
        INFO((k ? "as derived" : "optimised"));
        CHECK(status == expected_status);
        REQUIRE(got.size() == flat.size());
        for (std::size_t j = 0; j < got.size(); ++j) {
          INFO("output element " << j << ": " << got[j] << " vs " << flat[j]);
          CHECK(std::fabs(got[j] - flat[j]) <= 1e-10 * scale);
        }
      }
    }
  }
}

TEST_CASE("a spatial arm's M does not read joint 1, and a coordinate axis costs less",
          "[generator][spatial]") {
  testing::RandomArm rnd(7);
  description::RobotSpec spec = testing::random_spatial_arm(rnd, 3, {.prismatic = 0.0});
  description::read_control(spec, nullptr);
  auto mass_matrix_ops = [](const description::RobotSpec& s) {
    const ModelSymbols sym = make_symbols(s, false);
    for (const Kernel& k : derive_kernels(s, sym))
      if (k.name == "mass_matrix") {
        const Kernel opt = optimise(k);
        for (const Statement& st : opt.body) CHECK(!st.value.has(sym.q[0]));
        for (const Array& a : opt.outputs)
          for (const ex& x : a.elements) CHECK(!x.has(sym.q[0]));
        const OpCount c = count_ops(opt);
        return c.add + c.mul;
      }
    FAIL("no mass_matrix kernel");
    return 0;
  };
  const int general = mass_matrix_ops(spec);
  // Joint 2 about its frame's z axis at an rpy of (90°, 0, 0): the exact zeros and ones the
  // description gives it (description/rigid_body.h) fold away.
  spec.joints[1].spatial.axis = {0.0, 0.0, 1.0};
  spec.joints[1].spatial.origin.rotation = description::rpy_rotation(kPi / 2, 0.0, 0.0);
  CHECK(mass_matrix_ops(spec) < general);
}
