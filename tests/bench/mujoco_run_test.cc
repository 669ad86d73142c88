// F1's plant in MuJoCo (bench/peers/mujoco_run.h, the model step_bench's BM_Run/F1/mujoco_rk4
// steps) against the numeric plant: the same states through the first 200 ms of F1 under the
// torques the numeric run applied.
#include "bench/peers/mujoco_run.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

using namespace underact;
using namespace underact::peers;

namespace {

/// The largest difference over the first `periods` control periods between the run's logged
/// states and MuJoCo's plant stepped through the run's applied torques, relative to 1 + |x|.
double max_state_difference(const sim::Simulation& run, MujocoStep& mj, int substeps) {
  const sim::Scenario& sc = run.scenario();
  const Eigen::MatrixXd tau = applied_joint_torques(run);
  const int n = sc.params.dof();
  const auto rows = run.trajectory().used();
  mj.reset(sc.q0, sc.qd0);
  double worst = 0.0;
  for (Eigen::Index k = 0; k < tau.cols(); ++k) {
    mj.hold(tau.col(k), substeps);
    const Eigen::VectorXd q = rows.row(k + 1).segment(1, n).transpose();  // at t_(k+1)
    const Eigen::VectorXd qd = rows.row(k + 1).segment(1 + n, n).transpose();
    worst = std::max(worst, (mj.q() - q).cwiseAbs().maxCoeff() / (1.0 + q.cwiseAbs().maxCoeff()));
    worst =
        std::max(worst, (mj.qd() - qd).cwiseAbs().maxCoeff() / (1.0 + qd.cwiseAbs().maxCoeff()));
  }
  return worst;
}

}  // namespace

TEST_CASE("F1's MuJoCo plant steps as the numeric plant does over F1's first 200 ms",
          "[bench][mujoco]") {
  sim::Scenario sc = sim::load_scenario(std::string(UNDERACT_SOURCE_DIR) + "/scenarios/F1.yaml");
  sc.backend = model::Backend::numeric;
  sc.duration = 0.2;  // before the brake (1.418 s): every joint free in both
  sim::Simulation run(sc);
  run.run();
  REQUIRE(run.steps() == 200);
  const int brake = run.trajectory().column("brake_lbr_iiwa_joint_4");
  REQUIRE(brake >= 0);
  CHECK(run.trajectory().used().col(brake).isZero(0.0));
  REQUIRE(sc.friction.joints[3].viscous == 0.5);  // the URDF's damping, in both models

  // Both sides are classical RK4 with the same step (0.25 ms) on the same ODE, the torques held
  // over the same periods, so their truncation errors are the same and cancel: what is left is
  // rounding (M and b by different algorithms), measured 2.3e-15. The tolerance is far below the
  // RK4 error of the step itself (measured 2.6e-9, below), so another integrator, another step
  // or torques shifted by a period would fail, and far above the rounding.
  const double tolerance = 1e-11;
  const auto mj = mujoco_plant(sc);
  const double difference = max_state_difference(run, *mj, sc.substeps);
  INFO("difference " << difference);
  CHECK(difference <= tolerance);

  // MuJoCo at half the step (8 substeps) against the run: the RK4 error of 0.25 ms steps.
  sim::Scenario fine = sc;
  fine.substeps = 8;
  const double rk4_error = max_state_difference(run, *mujoco_plant(fine), fine.substeps);
  INFO("RK4 error " << rk4_error);
  CHECK(rk4_error > 100 * tolerance);

  // The check sees the model: without delta, or without the damping, MuJoCo's is another arm.
  sim::Scenario light = sc;
  light.delta = 1.0;
  const double without_delta = max_state_difference(run, *mujoco_plant(light), sc.substeps);
  sim::Scenario undamped = sc;
  for (auto& j : undamped.friction.joints) j.viscous = 0.0;
  const double without_damping = max_state_difference(run, *mujoco_plant(undamped), sc.substeps);
  INFO("without delta " << without_delta << ", without damping " << without_damping);
  CHECK(without_delta > 1e-3);
  CHECK(without_damping > 1e-3);
}
