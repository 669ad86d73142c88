#include "generator/generate.h"

#include <fmt/format.h>

#include <chrono>
#include <utility>

#include "generator/kernels.h"
#include "runtime/coupling/base_parameters.h"
#include "runtime/coupling/configuration_sampler.h"
#include "runtime/model/kernel_registry.h"

namespace underact::gen {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Eigen::MatrixXd stacked_regressor(const description::RobotSpec& spec, int states,
                                  std::uint64_t seed) {
  const ModelSymbols sym = make_symbols(spec, true);  // the spec's values
  Builder B;
  const ExMatrix Y = derive_regressor(B, sym);
  Kernel k;
  k.name = "regressor";
  k.inputs = {{"q", sym.q}, {"qd", sym.qd}, {"qdd", sym.qdd}};
  k.body = B.take();
  k.outputs = {{"Y", Y.data}};
  const Kernel o = optimise(k);
  const int n = sym.n, cols = Y.cols;
  // q in [-pi, pi), qd in [-2, 2), qdd in [-5, 5) (rad or m, per s, per s²).
  std::vector<std::array<double, 2>> ranges;
  for (double r : {3.141592653589793, 2.0, 5.0})
    for (int i = 0; i < n; ++i) ranges.push_back({-r, r});
  coupling::ConfigurationSampler sampler(ranges, seed);
  Eigen::VectorXd x(3 * n);
  Eigen::MatrixXd W(static_cast<Eigen::Index>(states) * n, cols);
  for (int s = 0; s < states; ++s) {
    sampler.next(x);
    GiNaC::exmap env;
    for (int i = 0; i < n; ++i) {
      env[sym.q[i]] = GiNaC::numeric(x[i]);
      env[sym.qd[i]] = GiNaC::numeric(x[n + i]);
      env[sym.qdd[i]] = GiNaC::numeric(x[2 * n + i]);
    }
    auto value = [&](const ex& e) {
      const ex v = e.subs(env, GiNaC::subs_options::no_pattern).evalf();
      if (!GiNaC::is_a<GiNaC::numeric>(v))
        throw std::logic_error("stacked_regressor: the regressor reads more than q, qd, qdd");
      return v;
    };
    for (const Statement& st : o.body)
      if (st.kind == Statement::Kind::assign) env[st.target] = value(st.value);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < cols; ++c)
        W(static_cast<Eigen::Index>(s) * n + i, c) =
            GiNaC::ex_to<GiNaC::numeric>(
                value(o.outputs[0].elements[static_cast<std::size_t>(i * cols + c)]))
                .to_double();
  }
  return W;
}

std::string base_parameters_text(const description::RobotSpec& spec) {
  const int n = spec.dof(), per = model::regressor_columns_per_joint(spec.spatial);
  const int states = 4 * per;  // 4 P / n states: 4 P rows
  const Eigen::MatrixXd W = stacked_regressor(spec, states, coupling::kDefaultSeed);
  const coupling::BaseParameters b =
      coupling::base_parameters(W, coupling::regressor_priority(n, spec.spatial));
  return fmt::format(
             "  base parameters: {} of {} (numerically: the regressors of {} random states "
             "stacked, columns kept greedily; docs/identification.md)\n",
             b.base.size(), b.columns, states) +
         coupling::format_base_parameters(b, coupling::regressor_parameter_names(n, spec.spatial));
}

Generated generate(const description::RobotSpec& spec, const GenerateOptions& options) {
  Generated g;
  auto t0 = std::chrono::steady_clock::now();
  const ModelSymbols sym = make_symbols(spec, options.bake);
  std::vector<Kernel> kernels =
      derive_kernels(spec, sym, options.forward_dynamics, options.derivatives, options.regressor);
  if (options.lagrangian) {
    std::vector<Kernel> textbook = derive_lagrangian_kernels(sym);
    for (auto& k : kernels)
      for (auto& t : textbook)
        if (t.name == k.name) k = std::move(t);
  }
  g.derive_s = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  std::vector<Kernel> optimised;
  for (const auto& k : kernels) {
    Kernel o = optimise(k);
    const OpCount ops = count_ops(o);
    // A kernel derived two ways (forward_dynamics): the one with the shorter critical path is
    // emitted, or with fewer operations where the paths are equal. (By operations alone the
    // articulated bodies would win from n = 6, but measured they are slower up to n = 10: their
    // recursion is one long chain of dependent operations; docs/generator.md, "Forward dynamics in
    // O(n)".)
    if (!optimised.empty() && optimised.back().name == o.name) {
      KernelStats& before = g.kernels.back();
      const bool cheaper = std::pair(ops.path, ops.arithmetic()) <
                           std::pair(before.ops.path, before.ops.arithmetic());
      if (cheaper) before.emitted = false;
      g.kernels.push_back({o.name, ops, o.method, cheaper});
      if (cheaper) optimised.back() = std::move(o);
      continue;
    }
    g.kernels.push_back({o.name, ops, o.method, true});
    optimised.push_back(std::move(o));
  }
  g.optimise_s = seconds_since(t0);
  check_against_registry(spec, optimised, options.derivatives, options.regressor);

  t0 = std::chrono::steady_clock::now();
  std::vector<OpCount> ops;  // of the emitted kernels, in their order
  for (const auto& k : g.kernels)
    if (k.emitted) ops.push_back(k.ops);
  g.files = emit(spec, sym, optimised, ops, options.derivatives, options.regressor);
  g.emit_s = seconds_since(t0);
  if (options.regressor) g.base_parameters = base_parameters_text(spec);
  return g;
}

std::string format_stats(const description::RobotSpec& spec, const Generated& g) {
  std::string s =
      fmt::format("{} (n = {}, r = {}){}\n", spec.name, spec.dof(), spec.actuated_count(), "");
  s += fmt::format("  {:<40} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6}\n", "kernel", "add", "mul",
                   "div", "arith", "trig", "other", "path");
  for (const auto& k : g.kernels) {
    const std::string name = k.method.empty() ? k.name
                                              : fmt::format("{} ({}{})", k.name, k.method,
                                                            k.emitted ? "" : ", not emitted");
    s += fmt::format("  {:<40} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6}\n", name, k.ops.add,
                     k.ops.mul, k.ops.div, k.ops.arithmetic(), k.ops.trig, k.ops.other, k.ops.path);
  }
  s += fmt::format("  time: derive {:.3f} s, optimise {:.3f} s, emit {:.3f} s, total {:.3f} s\n",
                   g.derive_s, g.optimise_s, g.emit_s, g.derive_s + g.optimise_s + g.emit_s);
  return s + g.base_parameters;
}

}  // namespace underact::gen
