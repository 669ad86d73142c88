#include "runtime/sweep/case_space.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <random>

#include "description/units.h"
#include "runtime/sim/random.h"
#include "runtime/sweep/key_path.h"

namespace underact::sweep {

namespace {

using description::Node;
using description::SpecError;

void apply(YAML::Node doc, const Axis& axis, const AxisValue& v) {
  for (const std::string& key : axis.keys) {
    if (axis.kind == AxisKind::scale)
      scale_key(doc, key, v.number);
    else
      set_key(doc, key, v.text);
  }
  for (const auto& [key, text] : axis.with) set_key(doc, key, text);
}

Node root_node(YAML::Node doc, const std::string& file) {
  YAML::Mark start;
  start.line = 0;
  start.column = 0;
  return Node(std::move(doc), std::make_shared<const std::string>(file), "", start);
}

using sim::splitmix64;

}  // namespace

AxisValue number_value(double v) { return {number_text(v), v}; }

const char* axis_kind_name(AxisKind kind) {
  switch (kind) {
    case AxisKind::list:
      return "list";
    case AxisKind::range:
      return "range";
    case AxisKind::scale:
      return "scale";
    case AxisKind::uniform:
      return "uniform";
    case AxisKind::normal:
      return "normal";
  }
  return "?";
}

const char* combine_name(Combine c) { return c == Combine::grid ? "grid" : "one_at_a_time"; }

const Node& Axis::where(int k) const {
  return value_nodes[k >= 0 && k < static_cast<int>(value_nodes.size()) ? k : 0];
}

int Sweep::axis_index(const std::string& label) const {
  for (std::size_t k = 0; k < axes.size(); ++k)
    if (axes[k].label == label) return static_cast<int>(k);
  return -1;
}

long Sweep::case_count() const {
  long n = static_cast<long>(scenarios.size());
  if (combine == Combine::one_at_a_time) {
    long sum = 0;
    for (const Axis& a : axes) sum += static_cast<long>(a.values.size());
    return n * sum;
  }
  for (const Axis& a : axes)
    if (!a.random()) n *= static_cast<long>(a.values.size());
  return samples > 0 ? n * samples : n;
}

std::uint64_t sample_seed(std::uint64_t seed, long sample) {
  return splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(sample));
}

CaseInputs Sweep::inputs(long index) const {
  CaseInputs c;
  c.index = index;
  c.value_index.assign(axes.size(), -1);
  c.values.assign(axes.size(), AxisValue{});
  if (combine == Combine::one_at_a_time) {
    long per_scenario = 0;
    for (const Axis& a : axes) per_scenario += static_cast<long>(a.values.size());
    c.scenario = static_cast<int>(index / per_scenario);
    long k = index % per_scenario;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const long size = static_cast<long>(axes[i].values.size());
      if (k < size) {
        c.value_index[i] = static_cast<int>(k);
        c.values[i] = axes[i].values[k];
        break;
      }
      k -= size;
    }
    return c;
  }
  // Mixed radix: the scenario slowest, then the axes in file order, the random draw fastest.
  long rest = index;
  if (samples > 0) {
    c.sample = rest % samples;
    rest /= samples;
  }
  for (std::size_t i = axes.size(); i-- > 0;) {
    if (axes[i].random()) continue;
    const long size = static_cast<long>(axes[i].values.size());
    c.value_index[i] = static_cast<int>(rest % size);
    c.values[i] = axes[i].values[rest % size];
    rest /= size;
  }
  c.scenario = static_cast<int>(rest);
  if (c.sample >= 0) {
    // One generator per draw, seeded from (seed, sample): the same draws at every grid point
    // (common random numbers), whatever runs them.
    std::mt19937_64 g(sample_seed(seed, c.sample));
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const Axis& a = axes[i];
      if (a.kind == AxisKind::uniform) {
        c.values[i] = number_value(a.a + (a.b - a.a) * sim::unit_uniform(g));
      } else if (a.kind == AxisKind::normal) {  // Box-Muller
        c.values[i] = number_value(a.a + a.b * sim::standard_normal(g));
      }
    }
  }
  return c;
}

sim::Scenario build_case(const Sweep& sw, const CaseInputs& in, int blame) {
  const BaseScenario& base = sw.scenarios[in.scenario];
  auto where = [&](int axis) -> const Node& { return sw.axes[axis].where(in.value_index[axis]); };
  auto values_text = [&] {
    std::string s;
    for (std::size_t i = 0; i < sw.axes.size(); ++i)
      if (!in.values[i].text.empty())
        s += fmt::format("{}{} = {}", s.empty() ? "" : ", ", sw.axes[i].label, in.values[i].text);
    return s;
  };
  auto fail = [&](int axis, const std::string& file, const std::string& message) {
    if (axis >= 0)
      where(axis).fail(fmt::format("{} = {} in {}: {}", sw.axes[axis].label, in.values[axis].text,
                                   file, message));
    sw.axes.front().node->fail(
        fmt::format("case {} ({}) in {}: {}", in.index, values_text(), file, message));
  };
  YAML::Node doc = YAML::Clone(base.doc);
  YAML::Node matched = base.matched_file.empty() ? YAML::Node() : YAML::Clone(base.matched_doc);
  for (std::size_t i = 0; i < sw.axes.size(); ++i) {
    if (in.values[i].text.empty()) continue;
    try {
      apply(doc, sw.axes[i], in.values[i]);
      // The matched VSC shares the case's conditions, not the PID's own controller keys.
      bool conditions = true;
      for (const std::string& k : sw.axes[i].keys)
        conditions = conditions && k.rfind("controller", 0) != 0;
      if (!base.matched_file.empty() && conditions) apply(matched, sw.axes[i], in.values[i]);
    } catch (const KeyError& e) {
      fail(static_cast<int>(i), base.file, e.message);
      throw;  // not reached: fail throws
    }
  }
  try {
    sim::Scenario sc = sim::read_scenario(root_node(doc, base.file));
    if (!base.matched_file.empty())
      sc.match_peak_torque = std::make_shared<const sim::Scenario>(
          sim::read_scenario(root_node(matched, base.matched_file)));
    return sc;
  } catch (const SpecError& e) {
    fail(blame, e.file(), e.message());
    throw;  // not reached: fail throws
  }
}

sim::Scenario Sweep::scenario(const CaseInputs& in) const { return build_case(*this, in, -1); }

void check_cases(const Sweep& sw, int threads) {
  const long n = sw.case_count();
  std::atomic<long> first_bad{n};
  std::mutex m;
  std::optional<SpecError> error;
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<long>(0, n, 64), [&](const tbb::blocked_range<long>& r) {
      for (long i = r.begin(); i != r.end() && i < first_bad.load(); ++i) {
        try {
          (void)sw.scenario(sw.inputs(i));
        } catch (const SpecError& e) {
          std::lock_guard<std::mutex> lock(m);
          if (i < first_bad.load()) {
            first_bad = i;
            error.emplace(e);
          }
          return;
        }
      }
    });
  });
  if (error) throw *error;
}

}  // namespace underact::sweep
