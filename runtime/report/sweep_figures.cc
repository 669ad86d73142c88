#include "runtime/report/sweep_figures.h"

#include <fmt/format.h>

#include <cmath>

#include "runtime/io/write_file.h"

namespace underact::report {

namespace fs = std::filesystem;
using sweep::CaseTable;
using sweep::Sweep;

namespace {

/// A file-name-safe form of a label: `friction.viscous` -> `friction_viscous`.
std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  return out;
}

/// `s` as literal text in gnuplot's enhanced mode (`_` and `^` would start a sub/superscript).
std::string literal(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '^' || c == '@' || c == '&' || c == '{' || c == '}') out += '\\';
    out += c;
  }
  return out;
}

/// The inside of a gnuplot double-quoted string.
std::string in_quotes(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

/// The values of an axis (or the scenarios) as tic labels and numbers.
struct AxisTics {
  std::vector<std::string> labels;
  std::vector<double> numbers;  ///< NaN where a value is not a number
  bool numeric() const {
    for (double v : numbers)
      if (!std::isfinite(v)) return false;
    return !numbers.empty();
  }
};

AxisTics tics(const Sweep& sw, const std::string& label) {
  AxisTics t;
  if (label == "scenario") {
    for (const auto& s : sw.scenarios) t.labels.push_back(s.name), t.numbers.push_back(NAN);
    return t;
  }
  for (const sweep::AxisValue& v : sw.axes[sw.axis_index(label)].values)
    t.labels.push_back(v.text), t.numbers.push_back(v.number);
  return t;
}

/// The index of case row `row`'s value on axis `label` (-1: not varied in this case).
int value_index(const Sweep& sw, std::size_t row, const std::string& label) {
  const sweep::CaseInputs in = sw.inputs(static_cast<long>(row));
  if (label == "scenario") return in.scenario;
  return in.value_index[sw.axis_index(label)];
}

/// `set xtics ("a" 0, "b" 1, …)`, every k-th label so that at most about 12 show.
std::string index_tics(const char* axis, const AxisTics& t) {
  const std::size_t every = (t.labels.size() + 11) / 12;
  std::string s = fmt::format("set {}tics (", axis);
  for (std::size_t k = 0; k < t.labels.size(); k += every)
    s += fmt::format("{}\"{}\" {}", k ? ", " : "", in_quotes(literal(t.labels[k])), k);
  return s + ")";
}

/// The mean of `value` over a set of cases; `converged`: failed cases count as 0.
struct Mean {
  double sum = 0;
  long count = 0;
  void add(const io::Json& cell, bool failed, bool is_converged) {
    if (failed && is_converged) return (void)++count;
    const double v = sweep::cell_number(cell);
    if (std::isfinite(v)) sum += v, ++count;
  }
  double value() const { return count ? sum / count : NAN; }
};

Figure heatmap(const Sweep& sw, const CaseTable& t, const sweep::FigureSpec& f,
               const fs::path& dir) {
  const AxisTics xt = tics(sw, f.x), yt = tics(sw, f.y);
  const int value_col = t.column(f.value), status_col = t.column("status");
  const bool rate = f.value == "converged";
  Figure fig{fmt::format("heatmap_{}_{}_{}", slug(f.x), slug(f.y), slug(f.value)),
             literal(fmt::format("{}: {} over {} and {}", sw.name,
                                 rate ? "share converged" : f.value, f.x, f.y)),
             {},
             static_cast<int>(std::min<std::size_t>(sw.scenarios.size(), 2)),
             0,
             0,
             "underact sweep"};
  const bool by_scenario = f.x != "scenario" && f.y != "scenario";
  const std::size_t panels = by_scenario ? sw.scenarios.size() : 1;
  fig.width = 650 * fig.columns;
  fig.height = 520 * static_cast<int>((panels + fig.columns - 1) / fig.columns);
  for (std::size_t s = 0; s < panels; ++s) {
    std::vector<Mean> cells(xt.labels.size() * yt.labels.size());
    for (std::size_t row = 0; row < t.rows.size(); ++row) {
      if (by_scenario && sw.inputs(static_cast<long>(row)).scenario != static_cast<int>(s))
        continue;
      const int ix = value_index(sw, row, f.x), iy = value_index(sw, row, f.y);
      if (ix < 0 || iy < 0) continue;
      const bool failed = t.rows[row][status_col] == "failed";
      cells[iy * xt.labels.size() + ix].add(value_col >= 0 ? t.rows[row][value_col] : io::Json(),
                                            failed, rate);
    }
    const std::string stem =
        by_scenario ? fmt::format("{}_{}", fig.name, slug(sw.scenarios[s].name)) : fig.name;
    const std::string file = "data/" + stem + ".csv";
    io::write_atomically(dir / file, [&](std::ostream& o) {
      o << "ix,iy,value\n";
      for (std::size_t iy = 0; iy < yt.labels.size(); ++iy)
        for (std::size_t ix = 0; ix < xt.labels.size(); ++ix) {
          const double v = cells[iy * xt.labels.size() + ix].value();
          o << fmt::format("{},{},{}\n", ix, iy, std::isfinite(v) ? fmt::format("{}", v) : "NaN");
        }
    });
    PlotPanel p{literal(by_scenario ? sw.scenarios[s].name : sw.name),
                literal(f.x),
                literal(f.y),
                {},
                {},
                {},
                "off"};
    p.settings = {
        index_tics("x", xt), index_tics("y", yt), "unset grid",
        fmt::format("set xrange [-0.5:{}]", xt.labels.size() - 0.5),
        fmt::format("set yrange [-0.5:{}]", yt.labels.size() - 0.5),
        // The share converged red to blue; other fields a sequential scale with no white, so
        // that an empty cell (blank) stands out.
        rate ? "set palette defined (0 \"#b2182b\", 0.5 \"#f7f7f7\", 1 \"#2166ac\")"
             : "set palette defined (0 \"#fde725\", 0.5 \"#21918c\", 1 \"#440154\")",
        fmt::format("set cblabel \"{}\"", in_quotes(literal(rate ? "share converged" : f.value)))};
    if (rate) p.settings.push_back("set cbrange [0:1]");
    p.series.push_back({file, "\"ix\"", "\"iy\":\"value\"", "", "image"});
    fig.panels.push_back(std::move(p));
  }
  return fig;
}

Figure success(const Sweep& sw, const CaseTable& t, const sweep::FigureSpec& f,
               const fs::path& dir) {
  const AxisTics xt = tics(sw, f.x);
  const int conv_col = t.column("converged"), status_col = t.column("status");
  Figure fig{fmt::format("success_{}", slug(f.x)),
             literal(fmt::format("{}: share converged against {}", sw.name, f.x)),
             {},
             1,
             900,
             600,
             "underact sweep"};
  const std::size_t series = f.x == "scenario" ? 1 : sw.scenarios.size();
  std::vector<std::vector<Mean>> m(series, std::vector<Mean>(xt.labels.size()));
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    const int ix = value_index(sw, row, f.x);
    if (ix < 0) continue;
    const std::size_t s = series == 1 ? 0 : sw.inputs(static_cast<long>(row)).scenario;
    m[s][ix].add(conv_col >= 0 ? t.rows[row][conv_col] : io::Json(),
                 t.rows[row][status_col] == "failed", true);
  }
  const std::string file = "data/" + fig.name + ".csv";
  const bool numeric = xt.numeric();
  io::write_atomically(dir / file, [&](std::ostream& o) {
    o << "x";
    for (std::size_t s = 0; s < series; ++s) o << ",s" << s;
    o << "\n";
    for (std::size_t k = 0; k < xt.labels.size(); ++k) {
      o << (numeric ? fmt::format("{}", xt.numbers[k]) : fmt::format("{}", k));
      for (std::size_t s = 0; s < series; ++s) {
        const double v = m[s][k].value();
        o << "," << (std::isfinite(v) ? fmt::format("{}", v) : "NaN");
      }
      o << "\n";
    }
  });
  PlotPanel p{"",
              literal(f.x),
              "share converged",
              {},
              {},
              {"set yrange [-0.05:1.05]"},
              "outside right top"};
  if (!numeric) p.settings.push_back(index_tics("x", xt));
  for (std::size_t s = 0; s < series; ++s)
    p.series.push_back({file, "\"x\"", fmt::format("\"s{}\"", s),
                        literal(series == 1 ? std::string("all") : sw.scenarios[s].name),
                        "linespoints lw 2 pt 7 ps 1.2"});
  fig.panels.push_back(std::move(p));
  return fig;
}

}  // namespace

std::vector<Figure> sweep_figures(const Sweep& sw, const CaseTable& table, const fs::path& dir) {
  fs::create_directories(dir / "data");
  std::vector<Figure> figs;
  for (const sweep::FigureSpec& f : sw.figures)
    figs.push_back(f.kind == sweep::FigureSpec::heatmap ? heatmap(sw, table, f, dir)
                                                        : success(sw, table, f, dir));
  return figs;
}

}  // namespace underact::report
