// Whole runs of the shipped scenarios: J1 and J2 converge and brake, C1 tracks, the sliding
// condition s sdot < 0 holds outside the boundary layer, torque limits hold, and a step allocates
// nothing.
#include <catch2/catch.hpp>

#include <cmath>

#include "description/units.h"
#include "runtime/sim/simulation.h"
#include "tests/support/heap_counter.h"
#include "tests/support/run_command.h"

using namespace underact::sim;
using underact::kPi;

namespace {
using underact::testing::kScenarios;

Simulation run(const Scenario& sc) {
  Simulation sim(sc);
  sim.run();
  return sim;
}

/// Steps k -> k+1 within one stage where |s_i| > eps_i: all must have s_i (s_i' - s_i) < 0.
/// Returns the number of such steps checked.
long check_sliding_condition(const Simulation& sim, const Eigen::VectorXd& eps_controlled,
                             const Eigen::VectorXd& eps_braked) {
  const TrajectoryLog& log = sim.trajectory();
  const int s0 = log.column("s1");
  const int brake = sim.scenario().robot.passive_count() ? log.column("brake_" + sim.scenario().robot.joints[sim.scenario().robot.passive_joints()[0]].name) : -1;
  long checked = 0, violated = 0;
  for (int k = 0; k + 1 < log.count; ++k) {
    const bool braked = brake >= 0 && log.rows(k, brake) != 0.0;
    if (brake >= 0 && log.rows(k + 1, brake) != log.rows(k, brake)) continue;  // the switch
    const Eigen::VectorXd& eps = braked ? eps_braked : eps_controlled;
    for (int i = 0; i < eps.size(); ++i) {
      const double s = log.rows(k, s0 + i), s_next = log.rows(k + 1, s0 + i);
      if (std::abs(s) <= eps[i]) continue;
      ++checked;
      if (!(s * (s_next - s) < 0.0)) ++violated;
    }
  }
  INFO(sim.scenario().name << ": " << violated << " of " << checked << " steps violate s sdot < 0");
  CHECK(violated == 0);
  return checked;
}
}  // namespace

TEST_CASE("J1 and J2 brake the passive joint and converge to within 0.1 deg", "[sim][run]") {
  for (const char* name : {"J1", "J2"}) {
    const Scenario sc = load_scenario(kScenarios + name + ".yaml");
    const Simulation sim = run(sc);
    const RunSummary s = sim.summary();
    INFO(name << " brake " << s.brake_times_s[0] << " errors " << s.final_error_deg.transpose());
    REQUIRE(s.brake_times_s.size() == 1);
    CHECK(s.brake_times_s[0] > 0.5);
    CHECK(s.brake_times_s[0] < 3.0);
    CHECK(s.converged);
    CHECK(s.final_error_deg.cwiseAbs().maxCoeff() < 0.1);
    CHECK(s.singular_steps == 0);
    CHECK(s.max_abs_torque[0] < sc.torque_limit[0]);  // the limit did not bind
    // The braked joint did not move after the brake.
    const TrajectoryLog& log = sim.trajectory();
    const int q2 = log.column("q2"), b = log.column("brake_q2");
    double q_at_brake = std::nan("");
    for (int k = 0; k < log.count; ++k)
      if (log.rows(k, b) != 0.0) {
        if (std::isnan(q_at_brake)) q_at_brake = log.rows(k, q2);
        REQUIRE(log.rows(k, q2) == q_at_brake);
      }
    const long checked = check_sliding_condition(sim, sc.controller.vsc.eps, sc.controller.vsc_braked.eps);
    CHECK(checked > 500);
  }
}

TEST_CASE("C1 tracks the sine in x with the sliding condition outside the layer", "[sim][run]") {
  const Scenario sc = load_scenario(kScenarios + "C1.yaml");
  const Simulation sim = run(sc);
  const RunSummary s = sim.summary();
  INFO("max task error " << s.max_task_error_m << " peak torque " << s.max_abs_torque[0]);
  CHECK(s.max_task_error_m < 0.005);  // the paper's 5 mm
  CHECK(s.converged);
  CHECK(s.singular_steps == 0);
  CHECK(s.max_abs_torque[0] > 0.5);  // it really had to work
  // The logged x follows the logged reference.
  const TrajectoryLog& log = sim.trajectory();
  const int x = log.column("x"), ref = log.column("ref_x");
  double spread = 0.0;
  for (int k = 0; k < log.count; ++k) {
    REQUIRE(std::abs(log.rows(k, x) - log.rows(k, ref)) < 0.005);
    spread = std::max(spread, std::abs(log.rows(k, ref) - log.rows(0, ref)));
  }
  // The literal sine x^d = x0 + A sin(2 pi t): it starts at the tip and swings A either side.
  CHECK(spread == Approx(0.136).epsilon(1e-3));
  CHECK(log.rows(0, ref) == Approx(log.rows(0, x)).epsilon(1e-12));
  CHECK(log.rows(250, ref) - log.rows(0, ref) == Approx(0.136).epsilon(1e-9));  // t = 0.25 s
  // From an initial error of 5 cm (s = 2.5 m/s, far outside the layer), s decreases to it: from
  // (60, -60) deg on a sine that starts at rest (the moving sine with that error asks for more
  // than the 50 N·m limit).
  Scenario off = sc;
  off.q0 = Eigen::Vector2d(kPi / 3, -kPi / 3);
  const double x0 = 0.26 * std::cos(kPi / 3) + 0.29;  // the tip's x at (60, -60) deg
  off.controller.references[0] =
      underact::control::Reference::sine(x0 - 0.136 + 0.05, 0.136, 1.0, kPi / 2, false);
  const Simulation moved = run(off);
  CHECK(check_sliding_condition(moved, sc.controller.vsc.eps, sc.controller.vsc.eps) > 10);
  CHECK(moved.summary().final_task_error_m.cwiseAbs().maxCoeff() < 0.001);
}

TEST_CASE("torque limits hold over a whole run", "[sim][run]") {
  Scenario sc = load_scenario(kScenarios + "J1.yaml");
  sc.torque_limit[0] = 3.0;
  sc.duration = 2.0;
  const Simulation sim = run(sc);
  const TrajectoryLog& log = sim.trajectory();
  const int tau = log.column("tau_q1");
  double peak = 0.0;
  for (int k = 0; k < log.count; ++k) peak = std::max(peak, std::abs(log.rows(k, tau)));
  CHECK(peak == 3.0);  // reached, and never exceeded
  CHECK(sim.summary().max_abs_torque[0] == 3.0);
}

TEST_CASE("a control step and a simulation step allocate nothing", "[sim][alloc]") {
  for (const char* name : {"J3", "C2", "J1-PID", "C1-PID"}) {
    Scenario sc = load_scenario(kScenarios + name + ".yaml");
    sc.duration = 1.5;
    Simulation sim(sc);
    sim.reset();
    underact::testing::HeapCounter heap;
    while (!sim.done()) sim.step();
    sim.finish();
    sim.controller().step(0.1, sim.plant().q(), sim.plant().qd(), 1e-3);
    const std::size_t calls = heap.calls();
    INFO(name);
    CHECK(calls == 0);
    CHECK(sim.trajectory().count == sim.steps() + 1);
  }
}

