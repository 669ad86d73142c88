// The diagnosis of a run that did not converge: its rules on a hand-made summary (a braking
// controller's and a balancing one's), and the coupling check it reads, cached once per arm.
#include "runtime/sim/diagnosis.h"

#include <catch2/catch.hpp>

#include "description/robot_spec.h"
#include "runtime/model/coupling.h"

using namespace underact;
using sim::RunSummary;

namespace {

sim::DiagnosisContext context() {
  sim::DiagnosisContext c;
  c.actuated = {"shoulder", "wrist"};
  c.passive = {"elbow"};
  c.driving = {"wrist"};
  c.choice_name = "q_c";
  c.choice = {"shoulder", "elbow"};
  c.choice_stats.p5 = 0.3;
  c.recommended = {"wrist", "elbow"};
  c.recommended_differs = true;
  return c;
}

}  // namespace

TEST_CASE("the diagnosis names what the evidence shows", "[sim][metrics]") {
  RunSummary s;
  s.duration_s = 10.0;
  s.converged = false;
  s.saturated_time_s = Eigen::Vector2d(0.5, 6.2);  // 5 % and 62 %
  s.driving_joint_turns = Eigen::VectorXd::Constant(1, 27.4);
  s.brake_window_reached = {0};
  s.brake_window_closest = Eigen::VectorXd::Constant(1, 12.3);
  s.final_error_deg = Eigen::Vector3d(1.0, 2.0, 3.0);
  CHECK(sim::diagnose(s, context()) ==
        "torque of wrist saturated 62 % of the run; passive joint elbow never inside the brake "
        "window (at best 12.3 times its size); driving joint wrist turned 27.4 times; `underact "
        "check` ranks q_c = (wrist, elbow) above q_c = (shoulder, elbow)");
  // A weak choice says so instead of the ranking.
  sim::DiagnosisContext weak = context();
  weak.choice_stats.p5 = 0.02;
  s.saturated_time_s.setZero();
  s.driving_joint_turns[0] = 0.5;
  s.singular_steps = 4;
  CHECK(
      sim::diagnose(s, weak) ==
      "passive joint elbow never inside the brake window (at best 12.3 times its size); the "
      "torque law was singular at 4 steps; q_c = (shoulder, elbow) weakly coupled (5th percentile "
      "0.02); `underact check` ranks q_c = (wrist, elbow) first");
  weak.recommended_differs = false;
  CHECK(sim::diagnose(s, weak).find("q_c = (shoulder, elbow) weakly coupled (5th percentile "
                                    "0.02); see `underact check`") != std::string::npos);
  // Nothing else: the final error.
  sim::DiagnosisContext best = context();
  best.recommended_differs = false;
  s.brake_window_reached = {1};
  s.singular_steps = 0;
  CHECK(sim::diagnose(s, best) == "not settled: final |q~| 3 deg");
  // A converged run has none, and summary.json writes null.
  s.converged = true;
  CHECK(sim::diagnose(s, context()).empty());
  CHECK(sim::to_json(s)["diagnosis"].is_null());
  s.diagnosis = "x";
  CHECK(sim::to_json(s)["diagnosis"] == "x");
}

TEST_CASE("a balancing controller's diagnosis: its actuated joint spins, its passive one fell",
          "[sim][metrics]") {
  const auto spec = description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
  const sim::DiagnosisContext c = sim::balancing_context(spec);
  CHECK(c.balancing);
  CHECK(c.choice.empty());  // no q_c: no coupling finding
  RunSummary s;
  s.duration_s = 3.0;
  s.converged = false;
  s.saturated_time_s = Eigen::VectorXd::Zero(1);
  s.driving_joint_turns = Eigen::VectorXd::Constant(1, 206.0);
  s.final_error_deg = Eigen::Vector2d(-74327.9, 59677.7);
  CHECK(sim::diagnose(s, c) ==
        "actuated joint q1 turned 206 times; passive joint q2 fell: it ended 5.97e+04 deg from "
        "its set-point (the arm left the region the controller holds)");
  // Held near upright but not settled: the final error, no fall.
  s.driving_joint_turns[0] = 0.1;
  s.final_error_deg = Eigen::Vector2d(0.4, -2.5);
  CHECK(sim::diagnose(s, c) == "not settled: final |q~| 2.5 deg");
}

TEST_CASE("the diagnosis's coupling check: once per arm, the same as a fresh check",
          "[sim][metrics]") {
  const description::RobotSpec spec =
      description::load_robot_spec(UNDERACT_SOURCE_DIR "/examples/common/myarm.yaml");
  const model::Params p = model::Params::from_spec(spec);
  const model::CouplingReport fresh = model::check_coupling(spec, p);
  const auto stats_of = [&](const model::CouplingReport& r) {
    for (const model::CouplingChoice& c : r.joint)
      if (model::same_choice(c.controlled, spec.controlled)) return c.stats;
    FAIL("the spec's q_c is not among the choices");
    return coupling::CouplingStats{};
  };
  for (int round = 0; round < 2; ++round) {  // the first computes, the second is cached
    const sim::DiagnosisContext c = sim::diagnosis_context(spec, p, true);
    CHECK(c.choice_stats.p5 == stats_of(fresh).p5);
    CHECK(c.choice_stats.median == stats_of(fresh).median);
    CHECK(c.choice_stats.min == stats_of(fresh).min);
  }
  // Other parameters are another arm: not the cached report.
  model::Params heavy = p;
  heavy.mass[2] *= 20.0;
  heavy.inertia[2] *= 20.0;
  const sim::DiagnosisContext h = sim::diagnosis_context(spec, heavy, true);
  CHECK(h.choice_stats.p5 == stats_of(model::check_coupling(spec, heavy)).p5);
  CHECK(h.choice_stats.p5 != stats_of(fresh).p5);
}
