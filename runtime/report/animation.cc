// A run's motion.gif (animation.h): the frames sampled from the log, their data file and the
// gnuplot script that draws them.
#include "runtime/report/animation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "runtime/io/write_file.h"
#include "runtime/model/numeric_model.h"
#include "runtime/report/gnuplot.h"
#include "runtime/sim/log_columns.h"

namespace underact::report {

namespace fs = std::filesystem;

namespace {

constexpr double kFramesPerSecond = 20.0;
constexpr int kMaxFrames = 200;

// What a point of the stick figure is: the data file's fourth column, which the script's
// markers select on.
enum PointKind { kBase = 0, kActive = 1, kPassive = 2, kBraked = 3, kTip = 4 };

// One frame: the arm's points (3 x n+2, joint_positions), each point's kind, and the reference:
// the arm at q^d (joint space, 3 x n+2) or the reference tip point (Cartesian, 3 x 1).
struct Frame {
  double t = 0.0;
  Eigen::Matrix3Xd arm;
  std::vector<PointKind> kinds;
  Eigen::Matrix3Xd reference;
  std::string title;
};

// The logged row nearest time t (the log's t column, column 0, increases).
int nearest_row(const Eigen::Ref<const Eigen::MatrixXd>& rows, double t) {
  const double* first = rows.col(0).data();  // a column of a column-major matrix: contiguous
  const double* last = first + rows.rows();
  const double* at = std::lower_bound(first, last, t);  // the first row at or after t
  if (at == last) return static_cast<int>(rows.rows()) - 1;
  if (at != first && t - at[-1] <= *at - t) --at;
  return static_cast<int>(at - first);
}

// The columns `names` of the log; std::logic_error if one is missing.
std::vector<int> columns(const sim::TrajectoryLog& log, const std::vector<std::string>& names) {
  std::vector<int> c;
  for (const std::string& name : names) {
    c.push_back(log.column(name));
    if (c.back() < 0) throw std::logic_error("animation: the log has no column " + name);
  }
  return c;
}

Eigen::VectorXd values(const Eigen::Ref<const Eigen::MatrixXd>& rows, int row,
                       const std::vector<int>& cols) {
  Eigen::VectorXd v(static_cast<int>(cols.size()));
  for (int k = 0; k < v.size(); ++k) v[k] = rows(row, cols[static_cast<std::size_t>(k)]);
  return v;
}

// How far the drawing reaches from the base: the farthest any drawn arm's chain (the base to
// joint 1, then link by link to the tip) could stretch, which fixes the axes' limits.
double reach(const std::vector<Frame>& frames, bool with_reference_arm) {
  double r = 0.0;
  auto chain = [](const Eigen::Matrix3Xd& points) {
    double length = points.col(1).norm();
    for (int i = 1; i + 1 < points.cols(); ++i)
      length += (points.col(i + 1) - points.col(i)).norm();
    return length;
  };
  for (const Frame& f : frames) {
    r = std::max(r, chain(f.arm));
    if (with_reference_arm) r = std::max(r, chain(f.reference));
  }
  return r > 0.0 ? r : 1.0;
}

void write_block(std::string& s, const Eigen::Matrix3Xd& points,
                 const std::vector<PointKind>& kinds = {}) {
  for (int i = 0; i < points.cols(); ++i)
    s += fmt::format("{:.6g} {:.6g} {:.6g} {}\n", points(0, i), points(1, i), points(2, i),
                     kinds.empty() ? 0 : static_cast<int>(kinds[static_cast<std::size_t>(i)]));
  s += "\n\n";  // the end of a gnuplot data block (an `index`)
}

// One element of every frame's plot command.
struct Layer {
  std::string block;  ///< the data block: an `index` expression, maybe with `every`
  std::string use;    ///< the `using` columns
  std::string style;  ///< what follows `with`
  std::string title;
};

}  // namespace

AnimationTiming animation_timing(double duration_s) {
  AnimationTiming a;
  const int all = static_cast<int>(std::floor(duration_s * kFramesPerSecond + 1e-9)) + 1;
  a.frames = std::max(1, std::min(all, kMaxFrames));
  a.frame_step_s = all <= kMaxFrames ? 1.0 / kFramesPerSecond : duration_s / (a.frames - 1);
  a.delay_cs = static_cast<int>(std::lround(100.0 / kFramesPerSecond));
  a.speedup = a.frame_step_s * kFramesPerSecond;
  return a;
}

Animation animation(const sim::Scenario& sc, const sim::TrajectoryLog& log,
                    const sim::RunSummary& summary, const std::string& name,
                    const std::string& source) {
  const model::Params& p = sc.params;  // the geometry: δ scales masses and inertias only
  const bool spatial = p.spatial(), cartesian = sc.controller.cartesian();
  const int n = p.dof();
  const std::vector<std::string> joints = sim::LogColumns::joint_names(sc.robot);
  const auto rows = log.used();
  const std::vector<int> q_cols = columns(log, joints);

  // The reference: q^d's columns (joint space) or those of x_a^d's position coordinates.
  std::vector<int> ref_cols;
  std::vector<int> ref_coord;  // Cartesian: which of x, y (z) each ref column is
  if (cartesian) {
    for (int c = 0; c < (spatial ? 3 : 2); ++c) {
      const int col =
          log.column(std::string("ref_") + description::task_coordinate_name(c, spatial));
      if (col >= 0) ref_cols.push_back(col), ref_coord.push_back(c);
    }
  } else {
    std::vector<std::string> refs;
    for (const std::string& j : joints) refs.push_back("ref_" + j);
    ref_cols = columns(log, refs);
  }
  bool moving = false;  // a reference that changes is drawn as "reference", else "set-point"
  for (int c : ref_cols) moving = moving || rows.col(c).maxCoeff() != rows.col(c).minCoeff();

  // The passive joints (summary.brake_times_s's order) and when each was braked.
  std::vector<int> passive;
  for (int i = 0; i < n; ++i)
    if (!sc.robot.joints[static_cast<std::size_t>(i)].actuated) passive.push_back(i);

  Animation a;
  a.name = name;
  a.timing = animation_timing(sc.duration);
  std::vector<Frame> frames(static_cast<std::size_t>(a.timing.frames));
  for (int k = 0; k < a.timing.frames; ++k) {
    Frame& f = frames[static_cast<std::size_t>(k)];
    const int row = nearest_row(rows, k * a.timing.frame_step_s);
    f.t = rows(row, 0);
    f.arm = joint_positions(p, values(rows, row, q_cols));
    f.kinds.assign(static_cast<std::size_t>(n + 2), kActive);
    f.kinds.front() = kBase;
    f.kinds.back() = kTip;
    f.title = fmt::format("t = {:.2f} s", f.t);
    std::string braked;
    for (std::size_t j = 0; j < passive.size(); ++j) {
      const double tb = j < summary.brake_times_s.size() ? summary.brake_times_s[j]
                                                         : std::numeric_limits<double>::quiet_NaN();
      const bool on = std::isfinite(tb) && f.t >= tb;
      f.kinds[static_cast<std::size_t>(passive[j] + 1)] = on ? kBraked : kPassive;
      if (on)
        braked += fmt::format("{}{} braked at {:.3f} s", braked.empty() ? "" : ", ",
                              joints[static_cast<std::size_t>(passive[j])], tb);
    }
    if (!braked.empty()) f.title += " \u2014 " + braked;
    const Eigen::VectorXd ref = values(rows, row, ref_cols);
    if (cartesian) {
      f.reference = f.arm.col(n + 1);  // a coordinate without a reference: the tip's own
      for (std::size_t c = 0; c < ref_coord.size(); ++c)
        f.reference(ref_coord[c], 0) = ref[static_cast<int>(c)];
    } else {
      f.reference = joint_positions(p, ref);
    }
  }

  // The data: per frame k, block 2k the arm and block 2k+1 the reference; then the tip's path
  // (one row per frame) and, for a spatial arm, the ground's square.
  const double h = 1.1 * reach(frames, !cartesian);
  for (const Frame& f : frames) {
    write_block(a.data, f.arm, f.kinds);
    write_block(a.data, f.reference);
  }
  Eigen::Matrix3Xd path(3, a.timing.frames);
  for (int k = 0; k < a.timing.frames; ++k)
    path.col(k) = frames[static_cast<std::size_t>(k)].arm.col(n + 1);
  write_block(a.data, path);
  double z_low = 0.0;  // spatial: the lowest drawn point or the ground, whichever is lower
  if (spatial) {
    const double g = 0.3 * h;
    Eigen::Matrix3Xd ground(3, 5);
    ground << -g, g, g, -g, -g, -g, -g, g, g, -g, 0, 0, 0, 0, 0;
    write_block(a.data, ground);
    for (const Frame& f : frames) z_low = std::min(z_low, f.arm.row(2).minCoeff());
    z_low = std::max(-h, z_low - 0.1 * h);
  }

  // The script.
  const std::string dat = gnuplot_string(name + ".dat");
  const std::string coords = spatial ? "1:2:3" : "1:2";
  auto kind = [&](PointKind k) {
    return spatial ? fmt::format("1:2:($4 == {} ? $3 : NaN)", static_cast<int>(k))
                   : fmt::format("1:($4 == {} ? $2 : NaN)", static_cast<int>(k));
  };
  std::vector<Layer> layers;
  if (spatial) layers.push_back({"ground", coords, "lines lw 1 lc rgb \"#909090\"", "ground"});
  if (cartesian) {
    layers.push_back({"path every ::0::k", coords, "lines lw 1.5 lc rgb \"#5fa55f\"", "tip path"});
  } else {
    layers.push_back({"2*k+1", coords, "linespoints dt 2 lw 2 pt 6 ps 1.2 lc rgb \"#a0a0a0\"",
                      moving ? "reference" : "set-point"});
  }
  layers.push_back({"2*k", coords, "lines lw 4 lc rgb \"#1f4e9c\"", "arm"});
  layers.push_back({"2*k", kind(kBase), "points pt 9 ps 2.6 lc rgb \"black\"", "base"});
  layers.push_back({"2*k", kind(kActive), "points pt 7 ps 1.8 lc rgb \"#1f4e9c\"", "active"});
  layers.push_back({"2*k", kind(kPassive), "points pt 13 ps 2.6 lc rgb \"#e08000\"", "passive"});
  layers.push_back({"2*k", kind(kBraked), "points pt 5 ps 2.2 lc rgb \"#c00000\"", "braked"});
  layers.push_back({"2*k", kind(kTip), "points pt 6 ps 1.6 lw 2 lc rgb \"black\"", "tip"});
  if (cartesian)
    layers.push_back(
        {"2*k+1", coords, "points pt 3 ps 2.6 lw 2 lc rgb \"#2e8b2e\"", "reference tip"});

  const AnimationTiming& tm = a.timing;
  std::string& s = a.script;
  s = fmt::format(
      "# {0}: written by `{1}`; run `gnuplot {0}.gp` in this folder to redraw {0}.gif from "
      "{0}.dat.\n"
      "# {2}: {3} frames, one every {4:.4g} s of the run's {5:g} s, each shown {6}/100 s "
      "({7:.4g} x real time; docs/scenario.md, \"Outputs\").\n"
      "reset\nset encoding utf8\n"
      "set terminal gif animate delay {6} loop 0 optimize size {8},{9} noenhanced\n"
      "set output {10}\n",
      name, source, sc.name, tm.frames, tm.frame_step_s, sc.duration, tm.delay_cs, tm.speedup,
      kAnimationWidth, kAnimationHeight, gnuplot_string(name + ".gif"));
  s += fmt::format("frames = {}\narray frame_title[frames]\n", tm.frames);
  for (int k = 0; k < tm.frames; ++k)
    s += fmt::format("frame_title[{}] = {}\n", k + 1,
                     gnuplot_string(frames[static_cast<std::size_t>(k)].title));
  s += "# The data: block 2k the arm at frame k (x y z kind; kind 0 the base, 1 an active joint, "
       "2 a passive one,\n# 3 a braked one, 4 the tip), block 2k+1 the reference, then the "
       "tip's path and (3-D) the ground.\n"
       "path = 2 * frames\nground = path + 1\n";
  // The key: beside a planar arm's square, in the empty top left of a 3-D view.
  s += fmt::format("set key {} top title {}\nset grid\n", spatial ? "inside left" : "outside right",
                   gnuplot_string(sc.name));
  s += fmt::format(
      "set xrange [{0:.4g}:{1:.4g}]\nset yrange [{0:.4g}:{1:.4g}]\n"
      "set xlabel \"x (m)\"\nset ylabel \"y (m)\"\n",
      -h, h);
  if (spatial) {
    s += fmt::format(
        "set zrange [{:.4g}:{:.4g}]\nset zlabel \"z (m)\" rotate parallel\n"
        "set xyplane at {:.4g}\nset view 68, 32, 1.5\nset view equal xyz\n",
        z_low, h, z_low);
  } else {
    s += "set size ratio -1\n";
  }
  s += fmt::format("do for [k = 0:frames - 1] {{\n  set title frame_title[k + 1]\n  {} ",
                   spatial ? "splot" : "plot");
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const Layer& y = layers[l];
    s += fmt::format("{}{} index {} using {} with {} title {}", l ? ", \\\n    " : "",
                     l ? "\"\"" : dat, y.block, y.use, y.style, gnuplot_string(y.title));
  }
  s += "\n}\nunset output\n";
  return a;
}

void write_animation(const fs::path& dir, const Animation& a) {
  io::write_atomically(dir / (a.name + ".dat"), [&](std::ostream& f) { f << a.data; });
  io::write_atomically(dir / (a.name + ".gp"), [&](std::ostream& f) { f << a.script; });
}

}  // namespace underact::report
