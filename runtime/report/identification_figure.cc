#include "runtime/report/identification_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "runtime/io/write_file.h"

namespace underact::report {

namespace fs = std::filesystem;

namespace {

void check_lengths(const IdentificationFigureData& d) {
  for (const TorqueTrace& j : d.torques)
    if (j.logged.size() != d.t.size() || j.predicted.size() != d.t.size())
      throw std::invalid_argument(fmt::format(
          "identification figure: joint '{}' has {} logged and {} predicted torques for {} times",
          j.joint, j.logged.size(), j.predicted.size(), d.t.size()));
  const std::size_t b = d.names.size();
  if (d.estimate.size() != b || d.deviation.size() != b || d.reference.size() != b)
    throw std::invalid_argument(
        fmt::format("identification figure: {} names, {} estimates, {} deviations, {} references",
                    b, d.estimate.size(), d.deviation.size(), d.reference.size()));
}

// The torque panels: per actuated joint, logged and predicted over time.
std::vector<PlotPanel> torque_panels(const IdentificationFigureData& d, const fs::path& dir) {
  const std::string file = "data/torques.csv";
  io::write_atomically(dir / file, [&](std::ostream& o) {
    o << "t";
    for (std::size_t j = 0; j < d.torques.size(); ++j) o << ",logged_" << j << ",predicted_" << j;
    o << "\n";
    for (std::size_t k = 0; k < d.t.size(); ++k) {
      o << fmt::format("{}", d.t[k]);
      for (const TorqueTrace& j : d.torques)
        o << fmt::format(",{},{}", j.logged[k], j.predicted[k]);
      o << "\n";
    }
  });
  std::vector<PlotPanel> panels;
  for (std::size_t j = 0; j < d.torques.size(); ++j) {
    const std::string joint = gnuplot_literal(d.torques[j].joint);
    PlotPanel p{
        fmt::format("(a) {}: torque as logged and as the identified model predicts it", joint),
        "t (s)",
        fmt::format("torque of {} (N·m)", joint),
        {{file, "\"t\"", fmt::format("\"logged_{}\"", j), "logged",
          "lines lw 2 lc rgb \"#a0a0a0\""},
         {file, "\"t\"", fmt::format("\"predicted_{}\"", j), "predicted",
          "lines lw 1.2 lc rgb \"#c0392b\""}},
        {},
        {},
        "top right"};
    panels.push_back(std::move(p));
  }
  return panels;
}

// The parameters panel: each base parameter's relative error against the reference, in % of the
// reference's magnitude, with ±2 sigma scaled alike; a zero reference's parameter as text.
PlotPanel parameter_panel(const IdentificationFigureData& d, const fs::path& dir) {
  const std::size_t b = d.names.size();
  double largest = 0;
  for (double r : d.reference) largest = std::max(largest, std::abs(r));
  const std::string file = "data/parameters.csv";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> settings;
  const std::string quoted_label = gnuplot_string(d.reference_label);  // its quotes escaped
  io::write_atomically(dir / file, [&](std::ostream& o) {
    o << "k,estimate,deviation,reference,error_pct,two_sigma_pct\n";
    for (std::size_t k = 0; k < b; ++k) {
      const double ref = d.reference[k];
      const bool zero = !(std::abs(ref) > kZeroReference * largest);
      const double error = zero ? nan : 100.0 * (d.estimate[k] - ref) / std::abs(ref);
      const double band = zero ? nan : 200.0 * d.deviation[k] / std::abs(ref);
      o << fmt::format("{},{},{},{},{},{}\n", k, d.estimate[k], d.deviation[k], ref, error, band);
      if (zero)  // three short lines in the bar's place (the label is a number and a word)
        settings.push_back(fmt::format(
            "set label \"{:.3g}\\n± {:.2g}\\n({} 0)\" at {}, graph 0.5 center "
            "font \",9\"",
            d.estimate[k], 2 * d.deviation[k], quoted_label.substr(1, quoted_label.size() - 2), k));
    }
  });
  std::string tics = "set xtics (";
  for (std::size_t k = 0; k < b; ++k)
    tics += fmt::format("{}{} {}", k ? ", " : "", gnuplot_string(gnuplot_literal(d.names[k])), k);
  settings.insert(settings.begin(),
                  {tics + ") rotate by -30 font \",10\"",
                   fmt::format("set xrange [-0.6:{}]", static_cast<double>(b) - 0.4),
                   "set yrange [*<0:0<*]",  // autoscaled, 0 within: the bars start at it
                   "set xzeroaxis lt -1 lw 1", "set boxwidth 0.6",
                   "set style fill solid 0.7 border -1", "set grid noxtics ytics"});
  const std::string label = d.reference_label;
  return {fmt::format("(b) base parameters: estimate against the {0}, in % of the {0}'s value "
                      "(bars: ±2σ)",
                      label),
          "",
          fmt::format("(estimate − {0}) / |{0}| (%)", label),
          {{file, "\"k\"", "\"error_pct\"", "estimate", "boxes lc rgb \"#2e86c1\""},
           {file, "\"k\"", "\"error_pct\":\"two_sigma_pct\"", "±2σ",
            "yerrorbars pt 7 ps 0.5 lw 1.5 lc rgb \"black\""}},
          {},
          settings,
          "top right"};
}

}  // namespace

Figure identification_figure(const IdentificationFigureData& data, const fs::path& dir,
                             const std::string& name) {
  check_lengths(data);
  fs::create_directories(dir / "data");
  Figure f{
      name,
      fmt::format("{} identified: torques on {}, base parameters against the {}",
                  gnuplot_literal(data.robot), gnuplot_literal(data.log), data.reference_label),
      torque_panels(data, dir),
      1,
      1000,
      0,
      data.source};
  f.panels.push_back(parameter_panel(data, dir));
  f.height = 300 * static_cast<int>(f.panels.size());
  return f;
}

}  // namespace underact::report
