// A run's motion as an animated GIF (docs/scenario.md, "Outputs": motion.gif): the arm as a
// stick figure (the base, every joint's origin, the tip; model/numeric_model.h's
// joint_positions) at evenly spaced instants of the logged trajectory, a side view of a planar
// arm or a fixed 3-D view of a spatial one, the passive joints marked (and marked braked from
// their brake time on), the reference drawn: in joint space the arm at q^d(t) as a grey
// ghost, in Cartesian space the reference tip point and the tip's path so far. It becomes a
// self-contained gnuplot script NAME.gp (the gif terminal's animate mode) and its data NAME.dat,
// drawn by run_gnuplot (gnuplot.h) into NAME.gif, so the folder can be redrawn by hand.
#pragma once

#include <filesystem>
#include <string>

#include "runtime/sim/run_summary.h"
#include "runtime/sim/scenario.h"
#include "runtime/sim/simulation.h"

namespace underact::report {

/// Which instants become frames, and how fast they play. The rule: a frame every 1/20 s of
/// simulated time from t = 0 (floor(20 T) + 1 frames for a run of T seconds), played at 20
/// frames per second, i.e. in real time; above 200 frames, 200 frames spread evenly over [0, T]
/// (the last at T), played at the same rate, sped up by frame_step_s x 20. Each frame shows the
/// logged row nearest its instant.
struct AnimationTiming {
  int frames = 1;
  double frame_step_s = 0.05;  ///< simulated time between two frames
  int delay_cs = 5;            ///< how long each frame shows, in 1/100 s (GIF's unit)
  double speedup = 1.0;        ///< simulated seconds per second of playback
};
AnimationTiming animation_timing(double duration_s);

/// The GIF's size in pixels.
inline constexpr int kAnimationWidth = 640, kAnimationHeight = 480;

/// An animation's two files.
struct Animation {
  std::string name;    ///< file stem: NAME.gp reads NAME.dat and draws NAME.gif
  std::string script;  ///< NAME.gp
  std::string data;    ///< NAME.dat
  AnimationTiming timing;
};

/// The animation of a finished run: its scenario (robot, parameters, controller), its logged
/// trajectory (trajectory.csv's columns) and its summary (the brake times). `source` is the
/// command that wrote it (the script says).
Animation animation(const sim::Scenario& scenario, const sim::TrajectoryLog& log,
                    const sim::RunSummary& summary, const std::string& name = "motion",
                    const std::string& source = "underact simulate --animate");

/// Writes NAME.gp and NAME.dat into `dir` (each atomically); run_gnuplot(dir, {NAME.gp}) then
/// draws NAME.gif.
void write_animation(const std::filesystem::path& dir, const Animation& animation);

}  // namespace underact::report
