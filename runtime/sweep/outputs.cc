#include "runtime/sweep/outputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace underact::sweep {

namespace {

constexpr int kWorstCases = 10;
constexpr int kRandomBins = 10;

/// `j` as columns: a scalar one, an array one per entry (`name[k]`), an object one per field.
void flatten(const io::Json& j, const std::string& name,
             std::vector<std::pair<std::string, io::Json>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(it.value(), name.empty() ? it.key() : name + "." + it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k) flatten(j[k], fmt::format("{}[{}]", name, k), out);
  } else {
    out.emplace_back(name, j);
  }
}

io::Json value_cell(const AxisValue& v) {
  if (v.text.empty()) return nullptr;
  if (std::isfinite(v.number)) return io::number(v.number);
  return v.text;
}

bool converged(const CaseResult& r) {
  return r.ok && r.summary.contains("converged") && r.summary["converged"] == true;
}

/// Counts of a set of cases.
struct Tally {
  long cases = 0, converged = 0, failed = 0;
  void add(const CaseResult& r) {
    ++cases;
    converged += sweep::converged(r);
    failed += !r.ok;
  }
  io::Json json() const {
    io::Json j;
    j["cases"] = cases;
    j["converged"] = converged;
    j["failed"] = failed;
    j["success_rate"] =
        cases ? io::number(static_cast<double>(converged) / cases) : io::Json(nullptr);
    return j;
  }
};

io::Json axis_json(const Sweep& sw, std::size_t a, const std::vector<CaseInputs>& inputs,
                   const std::vector<CaseResult>& results) {
  const Axis& axis = sw.axes[a];
  io::Json j;
  j["label"] = axis.label;
  j["keys"] = axis.keys;
  j["kind"] = axis_kind_name(axis.kind);
  io::Json success = io::Json::object();
  if (!axis.random()) {
    io::Json values = io::Json::array();
    for (const AxisValue& v : axis.values) values.push_back(value_cell(v));
    j["values"] = values;
    for (std::size_t s = 0; s < sw.scenarios.size(); ++s) {
      std::vector<Tally> t(axis.values.size());
      for (std::size_t i = 0; i < results.size(); ++i)
        if (inputs[i].scenario == static_cast<int>(s) && inputs[i].value_index[a] >= 0)
          t[inputs[i].value_index[a]].add(results[i]);
      io::Json rows = io::Json::array();
      for (std::size_t k = 0; k < t.size(); ++k) {
        io::Json row;
        row["value"] = value_cell(axis.values[k]);
        row.update(t[k].json());
        rows.push_back(row);
      }
      success[sw.scenarios[s].name] = rows;
    }
  } else {
    if (axis.kind == AxisKind::uniform)
      j["uniform"] = {io::number(axis.a), io::number(axis.b)};
    else
      j["normal"] = {{"mean", io::number(axis.a)}, {"sd", io::number(axis.b)}};
    // Equal bins between the smallest and largest draw.
    double lo = INFINITY, hi = -INFINITY;
    for (const CaseInputs& in : inputs)
      lo = std::min(lo, in.values[a].number), hi = std::max(hi, in.values[a].number);
    const double width = hi > lo ? (hi - lo) / kRandomBins : 1.0;
    for (std::size_t s = 0; s < sw.scenarios.size(); ++s) {
      std::vector<Tally> t(kRandomBins);
      for (std::size_t i = 0; i < results.size(); ++i) {
        if (inputs[i].scenario != static_cast<int>(s)) continue;
        const int bin =
            std::min(kRandomBins - 1, static_cast<int>((inputs[i].values[a].number - lo) / width));
        t[bin].add(results[i]);
      }
      io::Json rows = io::Json::array();
      for (int k = 0; k < kRandomBins; ++k) {
        io::Json row;
        row["from"] = io::number(lo + k * width);
        row["to"] = io::number(k + 1 == kRandomBins ? hi : lo + (k + 1) * width);
        row.update(t[k].json());
        rows.push_back(row);
      }
      success[sw.scenarios[s].name] = rows;
    }
  }
  j["success"] = success;
  return j;
}

}  // namespace

int CaseTable::column(const std::string& name) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return static_cast<int>(k);
  return -1;
}

double cell_number(const io::Json& c) {
  if (c.is_boolean()) return c.get<bool>() ? 1.0 : 0.0;
  if (c.is_number()) return c.get<double>();
  return NAN;
}

CaseTable case_table(const Sweep& sw, const std::vector<CaseResult>& results) {
  CaseTable t;
  t.columns = {"case", "scenario"};
  for (const Axis& a : sw.axes) t.columns.push_back(a.label);
  if (sw.samples > 0) t.columns.push_back("sample");
  t.columns.insert(t.columns.end(), {"status", "error"});
  const std::size_t inputs = t.columns.size();
  // The summary's columns: grouped by top-level field in first-seen order, each group's columns
  // in first-seen order (array widths may differ between scenarios).
  std::vector<std::vector<std::pair<std::string, io::Json>>> flat(results.size());
  std::vector<std::string> groups;
  std::map<std::string, std::vector<std::string>> group_columns;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!results[i].ok) continue;
    for (auto it = results[i].summary.begin(); it != results[i].summary.end(); ++it) {
      std::vector<std::pair<std::string, io::Json>> cols;
      flatten(it.value(), it.key(), cols);
      if (!group_columns.count(it.key())) groups.push_back(it.key());
      std::vector<std::string>& g = group_columns[it.key()];
      for (auto& c : cols) {
        if (std::find(g.begin(), g.end(), c.first) == g.end()) g.push_back(c.first);
        flat[i].push_back(std::move(c));
      }
    }
  }
  for (const std::string& g : groups) {
    const std::vector<std::string>& cols = group_columns[g];
    for (const std::string& c : cols) {
      // A field null in one scenario and an array in another: its entries' columns suffice.
      if (c == g && cols.size() > 1) continue;
      if (std::find(t.columns.begin(), t.columns.begin() + inputs, c) != t.columns.begin() + inputs)
        continue;  // repeats an input (the scenario's name, an axis labelled like a field)
      t.columns.push_back(c);
    }
  }
  std::unordered_map<std::string, std::size_t> at;
  for (std::size_t k = inputs; k < t.columns.size(); ++k) at[t.columns[k]] = k;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const CaseInputs in = sw.inputs(static_cast<long>(i));
    std::vector<io::Json> row(t.columns.size(), nullptr);
    row[0] = static_cast<long>(i);
    row[1] = sw.scenarios[in.scenario].name;
    for (std::size_t a = 0; a < sw.axes.size(); ++a) row[2 + a] = value_cell(in.values[a]);
    std::size_t k = 2 + sw.axes.size();
    if (sw.samples > 0) row[k++] = in.sample;
    row[k++] = results[i].ok ? "ok" : "failed";
    if (!results[i].ok) row[k] = results[i].error;
    for (const auto& [name, value] : flat[i]) {
      const auto it = at.find(name);
      if (it != at.end()) row[it->second] = value;
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string csv_text(const CaseTable& t) {
  auto cell = [](const io::Json& c) -> std::string {
    if (c.is_null()) return "";
    if (!c.is_string()) return io::dump(c, -1);
    const std::string s = c.get<std::string>();
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
  };
  std::string out;
  for (std::size_t k = 0; k < t.columns.size(); ++k) out += (k ? "," : "") + cell(t.columns[k]);
  out += '\n';
  for (const auto& row : t.rows) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      if (k) out += ',';
      out += cell(row[k]);
    }
    out += '\n';
  }
  return out;
}

io::Json sweep_summary(const Sweep& sw, const std::vector<CaseResult>& results) {
  std::vector<CaseInputs> inputs;
  inputs.reserve(results.size());
  for (std::size_t i = 0; i < results.size(); ++i)
    inputs.push_back(sw.inputs(static_cast<long>(i)));
  Tally all;
  std::vector<Tally> per(sw.scenarios.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    all.add(results[i]);
    per[inputs[i].scenario].add(results[i]);
  }
  io::Json j;
  j["sweep"] = sw.name;
  j["file"] = sw.file;
  j["fingerprint"] = sw.fingerprint;
  j["combine"] = combine_name(sw.combine);
  j.update(all.json());
  if (sw.samples > 0) {
    j["samples"] = sw.samples;
    j["seed"] = sw.seed;
  }
  io::Json scenarios = io::Json::array();
  for (std::size_t s = 0; s < sw.scenarios.size(); ++s) {
    io::Json e;
    e["name"] = sw.scenarios[s].name;
    e["file"] = sw.scenarios[s].file;
    e.update(per[s].json());
    scenarios.push_back(e);
  }
  j["scenarios"] = scenarios;
  io::Json axes = io::Json::array();
  for (std::size_t a = 0; a < sw.axes.size(); ++a)
    axes.push_back(axis_json(sw, a, inputs, results));
  j["axes"] = axes;
  // The worst cases: failed ones first, then those that did not converge (both in case order),
  // then the slowest to settle.
  std::vector<long> order(results.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<long>(i);
  auto rank = [&](long i) { return !results[i].ok ? 0 : !converged(results[i]) ? 1 : 2; };
  auto settle = [&](long i) {
    return cell_number(results[i].summary.value("settle_time_s", io::Json()));
  };
  std::stable_sort(order.begin(), order.end(), [&](long a, long b) {
    if (rank(a) != rank(b)) return rank(a) < rank(b);
    return rank(a) == 2 && settle(a) > settle(b);
  });
  io::Json worst = io::Json::array();
  for (std::size_t k = 0; k < order.size() && k < kWorstCases; ++k) {
    const long i = order[k];
    const CaseResult& r = results[i];
    io::Json w;
    w["case"] = i;
    w["scenario"] = sw.scenarios[inputs[i].scenario].name;
    io::Json in = io::Json::object();
    for (std::size_t a = 0; a < sw.axes.size(); ++a)
      if (!inputs[i].values[a].text.empty()) in[sw.axes[a].label] = value_cell(inputs[i].values[a]);
    w["inputs"] = in;
    w["status"] = r.ok ? "ok" : "failed";
    if (r.ok) {
      w["converged"] = converged(r);
      w["settle_time_s"] = r.summary.value("settle_time_s", io::Json());
    } else {
      w["error"] = r.error;
    }
    worst.push_back(w);
  }
  j["worst"] = worst;
  return j;
}

}  // namespace underact::sweep
