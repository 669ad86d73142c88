#include "generator/generate.h"

#include <fmt/format.h>

#include <chrono>
#include <utility>

#include "generator/kernels.h"

namespace underact::gen {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Generated generate(const description::RobotSpec& spec, const GenerateOptions& options) {
  Generated g;
  auto t0 = std::chrono::steady_clock::now();
  const ModelSymbols sym = make_symbols(spec, options.bake);
  std::vector<Kernel> kernels =
      derive_kernels(spec, sym, options.forward_dynamics, options.derivatives);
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
  check_against_registry(spec, optimised, options.derivatives);

  t0 = std::chrono::steady_clock::now();
  std::vector<OpCount> ops;  // of the emitted kernels, in their order
  for (const auto& k : g.kernels)
    if (k.emitted) ops.push_back(k.ops);
  g.files = emit(spec, sym, optimised, ops, options.derivatives);
  g.emit_s = seconds_since(t0);
  return g;
}

std::string format_stats(const description::RobotSpec& spec, const Generated& g) {
  std::string s = fmt::format("{} (n = {}, r = {}){}\n", spec.name, spec.dof(),
                              spec.actuated_count(), "");
  s += fmt::format("  {:<40} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6}\n", "kernel", "add", "mul",
                   "div", "arith", "trig", "other", "path");
  for (const auto& k : g.kernels) {
    const std::string name =
        k.method.empty() ? k.name : fmt::format("{} ({}{})", k.name, k.method, k.emitted ? "" : ", not emitted");
    s += fmt::format("  {:<40} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6}\n", name, k.ops.add,
                     k.ops.mul, k.ops.div, k.ops.arithmetic(), k.ops.trig, k.ops.other, k.ops.path);
  }
  s += fmt::format("  time: derive {:.3f} s, optimise {:.3f} s, emit {:.3f} s, total {:.3f} s\n",
                   g.derive_s, g.optimise_s, g.emit_s, g.derive_s + g.optimise_s + g.emit_s);
  return s;
}

}  // namespace underact::gen
