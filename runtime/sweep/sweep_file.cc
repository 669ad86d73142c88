#include "runtime/sweep/sweep_file.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "description/structure_hash.h"
#include "description/yaml_node.h"
#include "runtime/sim/run_summary.h"
#include "runtime/sweep/key_path.h"

namespace underact::sweep {

namespace {

namespace fs = std::filesystem;
using description::Node;

// Work limits (docs/sweep.md): each an error at its key.
constexpr long kMaxCases = 100'000'000;
constexpr long kMaxSteps = 1'000'000;

using description::fnv1a;

AxisValue scalar_value(const Node& n) {
  if (!n.is_scalar()) n.fail(fmt::format("expected a number or a word, got {}", n.describe()));
  AxisValue v{n.as_string(), std::numeric_limits<double>::quiet_NaN()};
  const std::optional<double> d = description::parse_number(v.text);
  if (d && std::isfinite(*d)) v.number = *d;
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
    a.values = range_values(from, to, count);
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
      // A field of summary.json (run_summary.h), or one entry of an array field (`name[k]`).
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
  const std::string file = scenario_path(n, o);
  std::string text;
  if (o.scenarios_dir)
    text = description::read_text_file(file);  // its own error
  else
    n.read_named_file("scenario", text);
  return base_scenario(file, text);
}

}  // namespace

std::vector<AxisValue> range_values(double from, double to, long count) {
  // Rounded to 15 significant digits, so that 0.6 ... 1.7 in 12 steps holds 1.2, not
  // 1.2000000000000002; the last value is `to` exactly.
  std::vector<AxisValue> values;
  for (long k = 0; k < count; ++k) {
    const double v = k + 1 == count ? to : from + (to - from) * k / (count - 1);
    values.push_back(number_value(std::stod(fmt::format("{:.15g}", v))));
  }
  return values;
}

BaseScenario base_scenario(const std::string& file, const std::string& text) {
  BaseScenario b;
  b.file = file;
  const sim::Scenario sc = sim::read_scenario(description::parse_yaml(text, b.file));
  b.name = sc.name;
  b.doc = YAML::Load(text);
  if (sc.match_peak_torque) {
    b.matched_file = sc.match_peak_torque->file;
    b.matched_doc = YAML::Load(description::read_text_file(b.matched_file));
  }
  return b;
}

std::uint64_t add_scenario(Sweep& sw, BaseScenario base, const description::Node& where,
                           std::uint64_t h) {
  sw.scenarios.push_back(std::move(base));
  for (std::size_t k = 0; k + 1 < sw.scenarios.size(); ++k)
    if (sw.scenarios[k].name == sw.scenarios.back().name)
      where.fail(fmt::format("a second scenario named '{}' (cases are told apart by name)",
                             sw.scenarios.back().name));
  h = fnv1a(YAML::Dump(sw.scenarios.back().doc), h);
  if (!sw.scenarios.back().matched_file.empty())
    h = fnv1a(YAML::Dump(sw.scenarios.back().matched_doc), h);
  return h;
}

Sweep load_sweep(const std::string& path, const SweepOptions& options) {
  const std::string text = description::read_text_file(path);
  const Node root = description::parse_yaml(text, path);
  root.expect_map({"axes"},
                  {"name", "scenario", "scenarios", "combine", "samples", "seed", "figures"});
  Sweep sw;
  sw.file = path;
  sw.name = root.has("name") ? root["name"].as_folder_name() : fs::path(path).stem().string();
  std::uint64_t h = fnv1a(text);
  for (const Node& n : one_or_list(root, "scenario", "scenarios"))
    h = add_scenario(sw, read_base(n, options), n, h);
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
  if (root.has("figures")) {
    const Node fs_ = root["figures"];
    fs_.expect_sequence();
    for (int k = 0; k < fs_.size(); ++k) sw.figures.push_back(read_figure(fs_.at(k), sw));
  }
  seal_sweep(sw, h, axes);
  return sw;
}

void seal_sweep(Sweep& sw, std::uint64_t h, const description::Node& axes) {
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
  // The cases themselves too (the values a range generates, the draws' parameters), so that a
  // journal written by another version of the value generation is not taken for this sweep's.
  for (const Axis& a : sw.axes) {
    h = fnv1a(fmt::format("{}|{}|{}|{:a}|{:a}", a.label, fmt::join(a.keys, ","),
                          axis_kind_name(a.kind), a.a, a.b),
              h);
    for (const AxisValue& v : a.values) h = fnv1a(v.text + "\n", h);
    for (const auto& [key, text] : a.with) h = fnv1a(key + "=" + text + "\n", h);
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
    read_by(build_case(sw, in, -1));
    for (std::size_t i = 0; i < sw.axes.size(); ++i)
      for (std::size_t k = 0; k < sw.axes[i].values.size(); ++k) {
        in.value_index.assign(sw.axes.size(), -1);
        in.values.assign(sw.axes.size(), AxisValue{});
        in.value_index[i] = static_cast<int>(k);
        in.values[i] = sw.axes[i].values[k];
        read_by(build_case(sw, in, static_cast<int>(i)));
      }
  }
  // Their text, in the order of their canonical paths (the same from any working folder).
  std::set<std::string> canonical;
  for (const std::string& f : sources) canonical.insert(fs::weakly_canonical(f).string());
  for (const std::string& f : canonical) h = fnv1a(description::read_text_file(f), h);
  sw.fingerprint = fmt::format("{:016x}", h);
}

}  // namespace underact::sweep
