#include "runtime/report/figures.h"

#include <fmt/format.h>

#include <cmath>

#include "runtime/io/write_file.h"
#include "runtime/report/paper_values.h"

namespace underact::report {

namespace fs = std::filesystem;

namespace {

const char* kDashed = "lines lw 1.5 dt 2";
const char* kPoints = "linespoints lw 2 pt 7 ps 1.2";

std::string data(const std::string& stem) { return "data/" + stem + ".csv"; }
/// A column in degrees (the logs hold radians).
std::string deg(const std::string& column) {
  return fmt::format("(column(\"{}\")*180/pi)", column);
}
/// The tracking error x~_a = x_a^d - x_a (eq. 13) in micrometres.
const char* kTaskErrorUm = "((column(\"ref_x\")-column(\"x\"))*1e6)";

void write_log(const fs::path& path, const sim::TrajectoryLog& log) {
  io::write_atomically(path, [&](std::ostream& f) { sim::write_trajectory_csv(f, log); });
}

/// Every `stride`-th row of `log`, and its last.
sim::TrajectoryLog thinned(const sim::TrajectoryLog& log, int stride) {
  sim::TrajectoryLog out;
  out.columns = log.columns;
  const int n = log.count;
  out.rows.resize((n + stride - 1) / stride + 1, log.rows.cols());
  for (int i = 0; i < n; ++i)
    if (i % stride == 0 || i == n - 1) out.rows.row(out.count++) = log.rows.row(i);
  return out;
}

std::vector<PlotMark> brake_marks(const ReproducedRun& r) {
  std::vector<PlotMark> marks;
  const auto& passive = r.simulation->plant().model().partition().passive;
  for (std::size_t k = 0; k < r.summary.brake_times_s.size(); ++k)
    marks.push_back({r.summary.brake_times_s[k],
                     fmt::format("{} braked, {:.3f} s",
                                 gnuplot_literal(r.scenario.robot.joints[passive[k]].name),
                                 r.summary.brake_times_s[k])});
  return marks;
}

/// Figures 3-5 (and F1's): the joint angles with their set-points, and the torques, against time.
Figure joint_response(const ReproducedRun& r, std::string name, std::string title) {
  PlotPanel angles{"Joint angles (solid) and set-points (dashed)",
                   "t (s)",
                   "angle (deg)",
                   {},
                   brake_marks(r),
                   {},
                   "outside right top"};
  PlotPanel torques{"Torque at the active joints",
                    "t (s)",
                    "torque (N·m)",
                    {},
                    brake_marks(r),
                    {},
                    "outside right top"};
  const auto& robot = r.scenario.robot;
  for (int k = 0; k < robot.dof(); ++k) {  // a joint and its set-point in one colour
    const std::string& j = robot.joints[k].name;
    const std::string shown = gnuplot_literal(j);
    angles.series.push_back(
        {data(r.scenario.name), "\"t\"", deg(j), shown, fmt::format("lines lw 2 lc {}", k + 1)});
    angles.series.push_back({data(r.scenario.name), "\"t\"", deg("ref_" + j), shown + " set-point",
                             fmt::format("{} lc {}", kDashed, k + 1)});
  }
  for (int k : r.simulation->plant().model().partition().actuated)
    torques.series.push_back({data(r.scenario.name), "\"t\"",
                              "\"tau_" + robot.joints[k].name + "\"",
                              "{/Symbol t} at " + gnuplot_literal(robot.joints[k].name)});
  return {std::move(name), std::move(title), {angles, torques}, 1, 1000, 750};
}

Figure joint_response(const ReproducedRun& r, int number) {
  return joint_response(r, fmt::format("fig{}", number),
                        fmt::format("Figure {}: simulation {} (δ = {}), joint space VSC", number,
                                    r.scenario.name, r.scenario.delta));
}

/// A run beyond the paper in Cartesian space: each coordinate of x_a and its reference, and
/// the tracking errors.
Figure task_response(const ReproducedRun& r, std::string name, std::string title) {
  const std::string d = data(r.scenario.name);
  PlotPanel x{"Active task coordinates (solid) and references (dashed)",
              "t (s)",
              "(m)",
              {},
              {},
              {},
              "outside right top"};
  PlotPanel e{"Tracking errors", "t (s)", "x_a^d - x_a (µm)", {}, {}, {}, "outside right top"};
  const model::Partition& part = r.simulation->plant().model().partition();
  for (std::size_t k = 0; k < part.cartesian.size(); ++k) {
    const std::string c = description::task_coordinate_name(part.cartesian[k], part.spatial);
    const std::string style = fmt::format("lines lw 2 lc {}", k + 1);
    x.series.push_back({d, "\"t\"", fmt::format("\"{}\"", c), c, style});
    x.series.push_back({d, "\"t\"", fmt::format("\"ref_{}\"", c), c + "^d",
                        fmt::format("{} lc {}", kDashed, k + 1)});
    e.series.push_back(
        {d, "\"t\"", fmt::format("((column(\"ref_{0}\")-column(\"{0}\"))*1e6)", c), c, style});
  }
  return {std::move(name), std::move(title), {x, e}, 1, 1000, 750};
}

/// Figure 6: the passive joint's phase portrait, VSC against PID, whole and near the set-point.
Figure phase_portrait(const Reproduction& rep) {
  Figure f{"fig6", "Figure 6: passive joint q2, phase portrait: VSC against PID", {}, 2, 1200, 900};
  for (const auto& [vsc, pid, cartesian] : pid_pairs()) {
    if (cartesian) continue;
    const ReproducedRun& v = rep.run(vsc);
    for (bool zoom : {false, true}) {
      PlotPanel p{fmt::format("{} / {} (δ = {}){}", vsc, pid, v.scenario.delta,
                              zoom ? ", near the set-point" : ""),
                  "q2 (deg)",
                  "dq2/dt (deg/s)",
                  {},
                  {},
                  {"set xzeroaxis", "set yzeroaxis"},
                  "top right"};
      if (zoom)  // J2-PID's limit cycle is wider than J1-PID's
        p.settings.insert(p.settings.end(),
                          {v.scenario.delta > 1.0 ? "set xrange [-4:4]" : "set xrange [-1.5:1.5]",
                           v.scenario.delta > 1.0 ? "set yrange [-25:25]" : "set yrange [-6:6]"});
      p.series.push_back({data(vsc), deg("q2"), deg("qdot_q2"), fmt::format("VSC ({})", vsc)});
      p.series.push_back({data(pid), deg("q2"), deg("qdot_q2"), fmt::format("PID ({})", pid)});
      f.panels.push_back(p);
    }
  }
  return f;
}

/// Figures 7 and 8: x_a and its reference against time, and the tracking error.
Figure cartesian_response(const ReproducedRun& r, int number) {
  const std::string d = data(r.scenario.name);
  PlotPanel x{"Active Cartesian variable x", "t (s)", "x (m)", {}, {}, {}, "outside right top"};
  x.series = {{d, "\"t\"", "\"x\"", "x"}, {d, "\"t\"", "\"ref_x\"", "x^d (reference)", kDashed}};
  PlotPanel e{
      "Tracking error",   "t (s)", "x^d - x (µm)", {{d, "\"t\"", kTaskErrorUm, "error"}}, {}, {},
      "outside right top"};
  return {fmt::format("fig{}", number),
          fmt::format("Figure {}: simulation {} (δ = {}), Cartesian VSC", number, r.scenario.name,
                      r.scenario.delta),
          {x, e},
          1,
          1000,
          700};
}

/// Figure 9: the tracking error, VSC against PID at the same peak torque.
Figure tracking_error(const Reproduction& rep) {
  Figure f{"fig9", "Figure 9: tracking error x^d - x, VSC against PID (same peak torque)",
           {},     1,
           1000,   750};
  for (const auto& [vsc, pid, cartesian] : pid_pairs()) {
    if (!cartesian) continue;
    PlotPanel p{fmt::format("{} / {} (δ = {})", vsc, pid, rep.run(vsc).scenario.delta),
                "t (s)",
                "x^d - x (µm)",
                {},
                {},
                {},
                "outside right top"};
    p.series.push_back({data(vsc), "\"t\"", kTaskErrorUm, fmt::format("VSC ({})", vsc)});
    p.series.push_back({data(pid), "\"t\"", kTaskErrorUm,
                        fmt::format("PID ({}, λ = {:.0f})", pid, rep.run(pid).summary.gain_scale)});
    f.panels.push_back(p);
  }
  return f;
}

/// The sensitivity plot: J1's brake time and final error, C1's max error, along each axis.
Figure sensitivity_figure(const Reproduction& rep) {
  Figure f{"sensitivity",
           "Sensitivity of J1 and C1 to the choices the paper leaves open",
           {},
           static_cast<int>(rep.sensitivity.size()),
           1500,
           1000};
  struct Row {
    const char* column;
    const char* ylabel;
    const char* title;
  };
  const Row rows[] = {{"j1_brake_s", "brake time (s)", "J1: brake applied at"},
                      {"j1_final_error_deg", "max |q̃| (deg)", "J1: largest final error"},
                      {"c1_max_error_um", "max |x̃_a| (µm)", "C1: max tracking error"}};
  for (const Row& row : rows) {
    for (const SensitivityAxis& a : rep.sensitivity) {
      PlotPanel p{row.title, a.label, row.ylabel, {}, {}, {}, "top left"};
      if (a.key == "period_ms") p.settings.push_back("set logscale x");
      if (row.column != std::string("j1_brake_s")) p.settings.push_back("set logscale y");
      p.series.push_back({data("sensitivity_" + a.key), "\"value\"",
                          fmt::format("\"{}\"", row.column), "ours", kPoints});
      if (a.key == "delta" && row.column == std::string("j1_brake_s"))
        p.series.push_back({data("paper_brakes"), "\"delta\"", "\"brake_s\"", "paper (J1, J2)",
                            "points pt 5 ps 1.6"});
      f.panels.push_back(p);
    }
  }
  return f;
}

}  // namespace

void write_figure_data(const Reproduction& rep, const fs::path& dir, int stride) {
  fs::create_directories(dir / "data");
  for (const std::vector<ReproducedRun>* set : {&rep.runs, &rep.beyond})
    for (const ReproducedRun& r : *set)
      write_log(dir / data(r.scenario.name), thinned(r.simulation->trajectory(), stride));
  for (const SensitivityAxis& a : rep.sensitivity) {
    sim::TrajectoryLog log;  // the CSV writer of the trajectories serves any table of numbers
    log.columns = {"value", "j1_brake_s", "j1_final_error_deg", "j1_converged", "c1_max_error_um"};
    log.rows.resize(static_cast<int>(a.points.size()), 5);
    for (const SensitivityPoint& p : a.points)
      log.rows.row(log.count++) << p.value, p.j1_brake_s, p.j1_final_error_deg,
          p.j1_converged ? 1.0 : 0.0, p.c1_max_error_m * 1e6;
    write_log(dir / data("sensitivity_" + a.key), log);
  }
  sim::TrajectoryLog paper;
  paper.columns = {"delta", "brake_s"};
  paper.rows.resize(2, 2);
  for (const PaperJointRun& row : paper_table3())
    if (row.name != "J3") paper.rows.row(paper.count++) << row.delta, row.brake_s;
  write_log(dir / data("paper_brakes"), paper);
}

std::vector<Figure> reproduction_figures(const Reproduction& rep) {
  return {
      joint_response(rep.run("J1"), 3),
      joint_response(rep.run("J2"), 4),
      joint_response(rep.run("J3"), 5),
      phase_portrait(rep),
      cartesian_response(rep.run("C1"), 7),
      cartesian_response(rep.run("C2"), 8),
      tracking_error(rep),
      sensitivity_figure(rep),
      joint_response(rep.run("F1"), "f1",
                     fmt::format("F1: the iiwa's failed elbow (joint 4) under the joint VSC "
                                 "(δ = {})",
                                 rep.run("F1").scenario.delta)),
      joint_response(rep.run("F1-PID"), "f1-pid",
                     "F1-PID: the same under the PID at F1's peak torque"),
      task_response(rep.run("F2"), "f2",
                    "F2: tip tracking on spatial4 with its passive pitch free (Cartesian VSC)")};
}

}  // namespace underact::report
