#include "runtime/sweep/sweep_file.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <random>
#include <regex>
#include <set>

#include "description/structure_hash.h"
#include "description/units.h"
#include "runtime/sim/run_metrics.h"

namespace underact::sweep {

namespace {

namespace fs = std::filesystem;
using description::Node;
using description::SpecError;

// Work limits (docs/sweep.md): each an error at its key.
constexpr long kMaxCases = 100'000'000;
constexpr long kMaxSteps = 1'000'000;

/// One step of a key path: a map key and the sequence indices after it (`initial_deg[1]`).
struct PathStep {
  std::string key;
  std::vector<int> indices;
};

/// `a.b[1].c` as steps; empty if it is not a key path.
std::vector<PathStep> parse_key_path(const std::string& path) {
  static const std::regex whole(
      R"(^[A-Za-z_][A-Za-z0-9_]*(\[[0-9]{1,6}\])*(\.[A-Za-z_][A-Za-z0-9_]*(\[[0-9]{1,6}\])*)*$)");
  if (!std::regex_match(path, whole)) return {};
  std::vector<PathStep> steps;
  std::size_t pos = 0;
  while (pos <= path.size()) {
    const std::size_t dot = std::min(path.find('.', pos), path.size());
    const std::string part = path.substr(pos, dot - pos);
    const std::size_t bracket = std::min(part.find('['), part.size());
    PathStep s{part.substr(0, bracket), {}};
    for (std::size_t b = bracket; b < part.size();) {
      const std::size_t close = part.find(']', b);
      s.indices.push_back(std::stoi(part.substr(b + 1, close - b - 1)));
      b = close + 1;
    }
    steps.push_back(std::move(s));
    pos = dot + 1;
  }
  return steps;
}

/// A number in a plain YAML scalar, or nullopt.
std::optional<double> scalar_number(const YAML::Node& n) {
  if (!n.IsScalar() || n.Tag() == "!") return std::nullopt;
  const std::string& s = n.Scalar();
  const char* first = s.data() + (!s.empty() && s[0] == '+');
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || first == ptr || !std::isfinite(v))
    return std::nullopt;
  return v;
}

/// The shortest text that reads back to `v` (as io::number prints it).
std::string number_text(double v) { return fmt::format("{}", v); }

/// Thrown by set_key: the reason, without a location (the caller adds the sweep file's).
struct KeyError {
  std::string message;
};

/// The node at `path` in `doc`, or an undefined node; throws KeyError where the path runs through
/// something that is not a map or a sequence long enough. `create`: missing map keys on the way
/// are made (maps), so that e.g. `tolerance.angle_deg` can be set in a scenario without
/// `tolerance`.
YAML::Node walk(YAML::Node doc, const std::string& path, bool create) {
  const std::vector<PathStep> steps = parse_key_path(path);
  YAML::Node cur = doc;
  std::string where;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const PathStep& step = steps[s];
    if (!cur.IsMap()) throw KeyError{fmt::format("'{}' is not a map in the scenario", where)};
    where += (where.empty() ? "" : ".") + step.key;
    YAML::Node child = cur[step.key];
    if (!child.IsDefined() || child.IsNull()) {
      if (!step.indices.empty())
        throw KeyError{fmt::format("the scenario has no '{}' to index", where)};
      if (!create) return YAML::Node(YAML::NodeType::Undefined);
      cur[step.key] = YAML::Node(YAML::NodeType::Map);
      child.reset(cur[step.key]);
    }
    for (int k : step.indices) {
      if (!child.IsSequence())
        throw KeyError{fmt::format("'{}' is not a sequence in the scenario", where)};
      if (k >= static_cast<int>(child.size()))
        throw KeyError{
            fmt::format("'{}' has {} values in the scenario, so no [{}]", where, child.size(), k)};
      where += fmt::format("[{}]", k);
      YAML::Node element = child[static_cast<std::size_t>(k)];
      child.reset(element);
    }
    cur.reset(child);
  }
  return cur;
}

/// Writes the text `value` at `path` (the value of a list, range or random axis).
void set_key(YAML::Node doc, const std::string& path, const std::string& value) {
  const std::vector<PathStep> steps = parse_key_path(path);
  if (steps.back().indices.empty()) {  // a map key: set through its parent, so it may be new
    YAML::Node parent = doc;
    if (steps.size() > 1) {
      const std::size_t dot = path.rfind('.');
      parent.reset(walk(doc, path.substr(0, dot), true));
      if (!parent.IsMap())
        throw KeyError{fmt::format("'{}' is not a map in the scenario", path.substr(0, dot))};
    }
    parent[steps.back().key] = value;
    return;
  }
  YAML::Node target = walk(doc, path, true);
  target = value;
}

/// Multiplies the number(s) at `path` by `factor` (a scale axis).
void scale_key(YAML::Node doc, const std::string& path, double factor) {
  YAML::Node target = walk(doc, path, false);
  if (!target.IsDefined())
    throw KeyError{fmt::format("a scale axis needs '{}' in the scenario", path)};
  auto scaled = [&](const YAML::Node& n) {
    const std::optional<double> v = scalar_number(n);
    if (!v)
      throw KeyError{
          fmt::format("'{}' is not a number or a list of numbers in the scenario", path)};
    return number_text(*v * factor);
  };
  if (target.IsSequence()) {
    for (std::size_t k = 0; k < target.size(); ++k) {
      YAML::Node element = target[k];
      element = scaled(element);
    }
  } else {
    target = scaled(target);
  }
}

void apply(YAML::Node doc, const Axis& axis, const AxisValue& v) {
  for (const std::string& key : axis.keys) {
    if (axis.kind == AxisKind::scale)
      scale_key(doc, key, v.number);
    else
      set_key(doc, key, v.text);
  }
}

Node root_node(YAML::Node doc, const std::string& file) {
  YAML::Mark start;
  start.line = 0;
  start.column = 0;
  return Node(std::move(doc), std::make_shared<const std::string>(file), "", start);
}

using description::fnv1a;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// A double in [0, 1) from the top 53 bits.
double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1p-53; }

AxisValue number_value(double v) { return {number_text(v), v}; }

AxisValue scalar_value(const Node& n) {
  if (!n.is_scalar()) n.fail(fmt::format("expected a number or a word, got {}", n.describe()));
  AxisValue v{n.as_string(), std::numeric_limits<double>::quiet_NaN()};
  const char* first = v.text.data() + (!v.text.empty() && v.text[0] == '+');
  double d = 0.0;
  const auto [ptr, ec] = std::from_chars(first, v.text.data() + v.text.size(), d);
  if (ec == std::errc() && ptr == v.text.data() + v.text.size() && ptr != first && std::isfinite(d))
    v.number = d;
  return v;
}

/// The value of key `one`, or each of the list under `many` (a map has exactly one of the two).
std::vector<Node> one_or_list(const Node& n, const char* one, const char* many) {
  if (n.has(one) == n.has(many))
    n.fail(fmt::format("give exactly one of '{}' and '{}'", one, many));
  if (n.has(one)) return {n[one]};
  const Node list = n[many];
  list.expect_sequence();
  if (list.size() < 1) list.fail("expected at least one entry");
  std::vector<Node> out;
  for (int k = 0; k < list.size(); ++k) out.push_back(list.at(k));
  return out;
}

Axis read_axis(const Node& n) {
  Axis a;
  a.node = n;
  n.expect_map({}, {"key", "keys", "label", "values", "range", "scale", "uniform", "normal"});
  for (const Node& k : one_or_list(n, "key", "keys")) {
    const std::string path = k.as_string();
    if (parse_key_path(path).empty())
      k.fail(
          fmt::format("expected a scenario key path like 'delta', 'friction.viscous' or "
                      "'initial_deg[1]', got {}",
                      k.describe()));
    a.keys.push_back(path);
  }
  if (n.has("label"))
    a.label = n["label"].as_folder_name();
  else if (a.keys.size() == 1)
    a.label = a.keys[0];
  else
    n.fail("an axis of several keys needs a 'label'");
  const int kinds =
      n.has("values") + n.has("range") + n.has("scale") + n.has("uniform") + n.has("normal");
  if (kinds != 1) n.fail("give exactly one of 'values', 'range', 'scale', 'uniform', 'normal'");
  if (n.has("values") || n.has("scale")) {
    a.kind = n.has("values") ? AxisKind::list : AxisKind::scale;
    const Node vs = n[a.kind == AxisKind::list ? "values" : "scale"];
    vs.expect_sequence();
    if (vs.size() < 1) vs.fail("expected at least one value");
    for (int k = 0; k < vs.size(); ++k) {
      const Node v = vs.at(k);
      if (a.kind == AxisKind::scale)
        a.values.push_back({v.as_string(), v.as_double()});
      else
        a.values.push_back(scalar_value(v));
      a.value_nodes.push_back(v);
    }
  } else if (n.has("range")) {
    a.kind = AxisKind::range;
    const Node r = n["range"];
    r.expect_map({"from", "to", "steps"}, {});
    const double from = r["from"].as_double(), to = r["to"].as_double();
    const Node st = r["steps"];
    const double steps = st.as_positive(static_cast<double>(kMaxSteps));
    if (steps != std::floor(steps))
      st.fail(fmt::format("expected a whole number, got {}", st.describe()));
    const long count = static_cast<long>(steps);
    if (count == 1 && from != to) st.fail("one step needs 'from' equal to 'to'");
    // Rounded to 15 significant digits, so that 0.6 ... 1.7 in 12 steps holds 1.2, not
    // 1.2000000000000002; the last value is `to` exactly.
    for (long k = 0; k < count; ++k) {
      const double v = k + 1 == count ? to : from + (to - from) * k / (count - 1);
      a.values.push_back(number_value(std::stod(fmt::format("{:.15g}", v))));
    }
    a.value_nodes.push_back(r);
  } else if (n.has("uniform")) {
    a.kind = AxisKind::uniform;
    const Node u = n["uniform"];
    u.expect_sequence(2);
    a.a = u.at(0).as_double();
    a.b = u.at(1).as_double();
    if (!(a.a < a.b)) u.fail(fmt::format("expected [a, b] with a < b, got [{}, {}]", a.a, a.b));
    a.value_nodes.push_back(u);
  } else {
    a.kind = AxisKind::normal;
    const Node g = n["normal"];
    g.expect_map({"mean", "sd"}, {});
    a.a = g["mean"].as_double();
    a.b = g["sd"].as_positive();
    a.value_nodes.push_back(g);
  }
  return a;
}

FigureSpec read_figure(const Node& n, const Sweep& sw) {
  FigureSpec f;
  f.node = n;
  n.expect_map({}, {"heatmap", "success", "value"});
  if (n.has("heatmap") == n.has("success")) n.fail("give exactly one of 'heatmap' and 'success'");
  auto axis_label = [&](const Node& a) {
    const std::string label = a.as_string();
    const int k = sw.axis_index(label);
    if (k < 0 && label != "scenario") a.fail(fmt::format("no axis is labelled '{}'", label));
    if (k >= 0 && sw.axes[k].random())
      a.fail(fmt::format("'{}' is a random axis; figures take the axes of the grid", label));
    if (k >= 0 && sw.combine == Combine::one_at_a_time && f.kind == FigureSpec::heatmap)
      a.fail("a heat map needs a grid (combine: grid): one axis at a time varies one at once");
    return label;
  };
  if (n.has("heatmap")) {
    f.kind = FigureSpec::heatmap;
    const Node xy = n["heatmap"];
    xy.expect_sequence(2);
    f.x = axis_label(xy.at(0));
    f.y = axis_label(xy.at(1));
    if (f.x == f.y) xy.fail("expected two different axes");
    if (n.has("value")) {
      const Node v = n["value"];
      f.value = v.as_string();
      // A field of summary.json (run_metrics.h), or one entry of an array field (`name[k]`).
      const std::string base = f.value.substr(0, f.value.find('['));
      const io::Json keys = sim::to_json(sim::RunSummary{});
      if (!keys.contains(base))
        v.fail(fmt::format("'{}' is not a field of a run's summary", f.value));
    }
  } else {
    f.kind = FigureSpec::success;
    if (n.has("value")) n["value"].fail_at_key("a success figure plots the converged share");
    f.x = axis_label(n["success"]);
  }
  return f;
}

std::string scenario_path(const Node& n, const SweepOptions& o) {
  const std::string listed = n.as_path();
  if (!o.scenarios_dir) return listed;
  return (fs::path(*o.scenarios_dir) / fs::path(listed).filename()).string();
}

BaseScenario read_base(const Node& n, const SweepOptions& o) {
  BaseScenario b;
  b.file = scenario_path(n, o);
  std::string text;
  if (o.scenarios_dir)
    text = description::read_text_file(b.file);  // its own error
  else
    n.read_named_file("scenario", text);
  const sim::Scenario sc = sim::read_scenario(description::parse_yaml(text, b.file));
  b.name = sc.name;
  b.doc = YAML::Load(text);
  if (sc.match_peak_torque) {
    b.matched_file = sc.match_peak_torque->file;
    b.matched_doc = YAML::Load(description::read_text_file(b.matched_file));
  }
  return b;
}

}  // namespace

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
        c.values[i] = number_value(a.a + (a.b - a.a) * unit(g));
      } else if (a.kind == AxisKind::normal) {  // Box-Muller
        const double u1 = 1.0 - unit(g), u2 = unit(g);
        c.values[i] =
            number_value(a.a + a.b * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2));
      }
    }
  }
  return c;
}

namespace {

/// The scenario of one base under the values of `inputs` (axes with empty text are left alone);
/// errors point at axis `blame` (-1: the case as a whole, at the `axes` key).
sim::Scenario build(const Sweep& sw, const CaseInputs& in, int blame) {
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

}  // namespace

sim::Scenario Sweep::scenario(const CaseInputs& in) const { return build(*this, in, -1); }

Sweep load_sweep(const std::string& path, const SweepOptions& options) {
  const std::string text = description::read_text_file(path);
  const Node root = description::parse_yaml(text, path);
  root.expect_map({"axes"},
                  {"name", "scenario", "scenarios", "combine", "samples", "seed", "figures"});
  Sweep sw;
  sw.file = path;
  sw.name = root.has("name") ? root["name"].as_folder_name() : fs::path(path).stem().string();
  std::uint64_t h = fnv1a(text);
  for (const Node& n : one_or_list(root, "scenario", "scenarios")) {
    sw.scenarios.push_back(read_base(n, options));
    for (std::size_t k = 0; k + 1 < sw.scenarios.size(); ++k)
      if (sw.scenarios[k].name == sw.scenarios.back().name)
        n.fail(fmt::format("a second scenario named '{}' (cases are told apart by name)",
                           sw.scenarios.back().name));
    h = fnv1a(YAML::Dump(sw.scenarios.back().doc), h);
    if (!sw.scenarios.back().matched_file.empty())
      h = fnv1a(YAML::Dump(sw.scenarios.back().matched_doc), h);
  }
  if (root.has("combine")) {
    const Node c = root["combine"];
    const std::string v = c.as_string();
    if (v == "grid")
      sw.combine = Combine::grid;
    else if (v == "one_at_a_time")
      sw.combine = Combine::one_at_a_time;
    else
      c.fail(fmt::format("expected grid or one_at_a_time, got {}", c.describe()));
  }
  const Node axes = root["axes"];
  axes.expect_sequence();
  if (axes.size() < 1) axes.fail("expected at least one axis");
  bool any_random = false;
  for (int k = 0; k < axes.size(); ++k) {
    Axis a = read_axis(axes.at(k));
    if (a.label == "scenario" || a.label == "case" || a.label == "sample" || a.label == "status" ||
        a.label == "error")
      axes.at(k).fail(fmt::format("the label '{}' is a column of its own in cases.csv", a.label));
    if (sw.axis_index(a.label) >= 0)
      axes.at(k).fail(fmt::format("a second axis labelled '{}'", a.label));
    if (a.random() && sw.combine == Combine::one_at_a_time)
      axes.at(k).fail("random axes need combine: grid (one at a time varies listed values)");
    any_random = any_random || a.random();
    sw.axes.push_back(std::move(a));
  }
  if (root.has("samples")) {
    const Node s = root["samples"];
    if (!any_random) s.fail_at_key("samples needs a random axis (uniform or normal)");
    const double v = s.as_positive(static_cast<double>(kMaxCases));
    if (v != std::floor(v)) s.fail(fmt::format("expected a whole number, got {}", s.describe()));
    sw.samples = static_cast<long>(v);
  } else if (any_random) {
    root.fail("missing key 'samples' (the draws of the random axes)");
  }
  if (root.has("seed")) {
    const Node s = root["seed"];
    const double v = s.as_non_negative(9007199254740992.0);  // 2^53: every integer exact
    if (v != std::floor(v)) s.fail(fmt::format("expected a whole number, got {}", s.describe()));
    sw.seed = static_cast<std::uint64_t>(v);
  }
  // The case count, guarded against overflow.
  double count = static_cast<double>(sw.scenarios.size());
  if (sw.combine == Combine::one_at_a_time) {
    double sum = 0;
    for (const Axis& a : sw.axes) sum += static_cast<double>(a.values.size());
    count *= sum;
  } else {
    for (const Axis& a : sw.axes)
      if (!a.random()) count *= static_cast<double>(a.values.size());
    if (sw.samples > 0) count *= static_cast<double>(sw.samples);
  }
  if (count > static_cast<double>(kMaxCases))
    axes.fail(fmt::format("the sweep has {:g} cases, more than the limit of {}", count, kMaxCases));
  if (root.has("figures")) {
    const Node fs_ = root["figures"];
    fs_.expect_sequence();
    for (int k = 0; k < fs_.size(); ++k) sw.figures.push_back(read_figure(fs_.at(k), sw));
  }
  // The cases themselves too (the values a range generates, the draws' parameters), so that a
  // journal written by another version of the value generation is not taken for this sweep's.
  for (const Axis& a : sw.axes) {
    h = fnv1a(fmt::format("{}|{}|{}|{:a}|{:a}", a.label, fmt::join(a.keys, ","),
                          axis_kind_name(a.kind), a.a, a.b),
              h);
    for (const AxisValue& v : a.values) h = fnv1a(v.text + "\n", h);
  }
  h = fnv1a(
      fmt::format("{}|{}|{}|{}", combine_name(sw.combine), sw.samples, sw.seed, sw.case_count()),
      h);
  // Every listed value on every base scenario, alone, so that an error names the value's line;
  // and the robot files each of them reads go into the fingerprint, so that a journal of the
  // sweep run on another arm (a robot spec or URDF edited since) is not taken for this sweep's.
  std::set<std::string> sources;
  auto read_by = [&](const sim::Scenario& sc) {
    sources.insert(sc.robot.sources.begin(), sc.robot.sources.end());
    if (sc.match_peak_torque)
      sources.insert(sc.match_peak_torque->robot.sources.begin(),
                     sc.match_peak_torque->robot.sources.end());
  };
  for (std::size_t s = 0; s < sw.scenarios.size(); ++s) {
    CaseInputs in;
    in.scenario = static_cast<int>(s);
    in.value_index.assign(sw.axes.size(), -1);
    in.values.assign(sw.axes.size(), AxisValue{});
    read_by(build(sw, in, -1));
    for (std::size_t i = 0; i < sw.axes.size(); ++i)
      for (std::size_t k = 0; k < sw.axes[i].values.size(); ++k) {
        in.value_index.assign(sw.axes.size(), -1);
        in.values.assign(sw.axes.size(), AxisValue{});
        in.value_index[i] = static_cast<int>(k);
        in.values[i] = sw.axes[i].values[k];
        read_by(build(sw, in, static_cast<int>(i)));
      }
  }
  // Their text, in the order of their canonical paths (the same from any working folder).
  std::set<std::string> canonical;
  for (const std::string& f : sources) canonical.insert(fs::weakly_canonical(f).string());
  for (const std::string& f : canonical) h = fnv1a(description::read_text_file(f), h);
  sw.fingerprint = fmt::format("{:016x}", h);
  return sw;
}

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
