// The run metrics that say why a run failed, kept while it goes: saturated time, driving-joint
// turns and the brake window, with the summary.json keys they write.
#include "runtime/sim/run_metrics.h"

#include <catch2/catch.hpp>

#include "description/units.h"
#include "tests/support/heap_counter.h"

using namespace underact;
using sim::RunMetrics;
using sim::RunSummary;

namespace {

/// 3 joints: 0 and 2 actuated, 1 passive; q_c = (0, 1), q_d = (2).
model::Partition middle_passive() {
  model::Partition part;
  part.n = 3;
  part.actuated = {0, 2};
  part.passive = {1};
  part.controlled = {0, 1};
  part.driving = {2};
  return part;
}

}  // namespace

TEST_CASE("run metrics: saturated time, driving-joint turns and the brake window",
          "[sim][metrics]") {
  RunMetrics m;
  m.reset(middle_passive(), control::BrakeThresholds{0.01, 0.02});
  const Eigen::Vector2d limit(20.0, 5.0);
  Eigen::Vector3d q(0.1, 0.5, -1.0), qd(0.0, 0.5, 0.0), err(0.0, 0.3, 0.0);
  Eigen::Vector2d tau(3.0, -5.0);
  {
    testing::HeapCounter heap;
    for (int k = 0; k < 100; ++k) {
      m.observe_joints(q);
      m.observe_brake_window(err, qd);
      m.observe_command(tau, limit);
      q[2] -= 0.1;  // the wrist turns -10 rad in all
    }
    CHECK(heap.calls() == 0);
  }
  RunSummary s;
  m.fill(s, 0.001);
  CHECK(s.saturated_time_s[0] == 0.0);
  CHECK(s.saturated_time_s[1] == Approx(0.1));  // |-5| is at the limit 5 every period
  CHECK(s.driving_joint_turns[0] == Approx(9.9 / (2.0 * underact::kPi)));
  CHECK(s.brake_window_reached == std::vector<char>{0});
  CHECK(s.brake_window_closest[0] == Approx(30.0));  // |q~| 0.3 = 30 x 0.01, |qd| 25 x 0.02
  // Inside the window: |q~| < 0.01 and |qd| < 0.02.
  err[1] = 0.005;
  qd[1] = 0.03;
  m.observe_brake_window(err, qd);
  m.fill(s, 0.001);
  CHECK(s.brake_window_reached == std::vector<char>{0});  // too fast
  qd[1] = -0.01;
  m.observe_brake_window(err, qd);
  m.fill(s, 0.001);
  CHECK(s.brake_window_reached == std::vector<char>{1});
  // Cartesian space: no window.
  m.reset(middle_passive(), std::nullopt);
  m.observe_brake_window(err, qd);
  m.fill(s, 0.001);
  CHECK(s.brake_window_reached.empty());
  CHECK(sim::to_json(s)["brake_window_reached"].is_null());
}
