// The batched plant: every arm of a batch follows the scalar Plant stepped alone with the same
// torques (friction, saturation, disturbance, RK4 substeps), through the batched kernel and
// through the numeric model arm by arm; a step allocates nothing; bad sizes are refused.
#include "runtime/sim/plant_batch.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "description/robot_spec.h"
#include "runtime/model/arm_model.h"
#include "runtime/sim/plant.h"
#include "tests/support/control_fixtures.h"
#include "tests/support/heap_counter.h"

using namespace underact;
using namespace underact::sim;

namespace {

// Friction with a Stribeck peak, finite torque limits, a constant and a sine disturbance.
PlantConfig rough(const description::RobotSpec& s) {
  PlantConfig c;
  for (int i = 0; i < s.dof(); ++i)
    c.friction.joints.push_back({0.02 + 0.01 * i, 0.03, 0.05, 0.02});
  c.torque_limit = Eigen::VectorXd::Constant(s.actuated_count(), 2.0);
  c.disturbance = Disturbance::none(s.dof());
  c.disturbance.constant.setConstant(0.01);
  c.disturbance.sine_amplitude.setConstant(0.02);
  c.disturbance.sine_period = 0.3;
  c.substeps = 3;
  return c;
}

double relative_gap(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("each arm of a batch follows the scalar plant stepped alone", "[sim][plant_batch]") {
  for (const char* name : {"uarm2", "arm3"}) {
    for (model::Backend backend : {model::Backend::generated, model::Backend::numeric}) {
      INFO(name << (backend == model::Backend::generated ? " generated" : " numeric"));
      const auto s = testing::robot_spec(name);
      const model::Params p = model::Params::from_spec(s);
      const int n = s.dof(), r = s.actuated_count(), count = 7;  // not a multiple of 4 or 8
      PlantBatch batch(model::make_model(s, p, backend), rough(s), count);
      CHECK(batch.batched() == (backend == model::Backend::generated));
      std::mt19937 rng(11);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      Eigen::VectorXd q(n * count), qd(n * count), tau(r * count);
      for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = 3.0 * u(rng), qd[i] = 2.0 * u(rng);
      batch.reset(0.5, q, qd);
      std::vector<Plant> alone;
      for (int a = 0; a < count; ++a) {
        alone.emplace_back(model::make_model(s, p, backend), rough(s));
        Eigen::VectorXd qa(n), qda(n);
        for (int i = 0; i < n; ++i) qa[i] = q[i * count + a], qda[i] = qd[i * count + a];
        alone.back().reset(0.5, qa, qda);
      }
      double gap = 0.0;
      for (int step = 0; step < 300; ++step) {
        for (Eigen::Index i = 0; i < tau.size(); ++i) tau[i] = 3.0 * u(rng);  // some saturate
        if (step == 5) tau[1] = std::numeric_limits<double>::quiet_NaN();     // held as 0
        batch.step(tau, 1e-3);
        for (int a = 0; a < count; ++a) {
          Eigen::VectorXd ta(r);
          for (int k = 0; k < r; ++k) ta[k] = tau[k * count + a];
          alone[a].step(ta, 1e-3);
          Eigen::VectorXd qb(n), qdb(n), tb(r);
          for (int i = 0; i < n; ++i)
            qb[i] = batch.q()[i * count + a], qdb[i] = batch.qd()[i * count + a];
          for (int k = 0; k < r; ++k) tb[k] = batch.applied_torque()[k * count + a];
          gap = std::max({gap, relative_gap(qb, alone[a].q()), relative_gap(qdb, alone[a].qd())});
          REQUIRE(tb == alone[a].applied_torque());
        }
      }
      CHECK(batch.time() == Approx(0.5 + 0.3));
      // Arm by arm through the model: the same operations, the same numbers. The batched
      // kernel's sin and cos are libmvec's (a few ulp from libm's): 300 steps stay within
      // rounding (measured 4e-16 and 9e-16).
      if (backend == model::Backend::numeric)
        CHECK(gap == 0.0);
      else
        CHECK(gap < 1e-12);
    }
  }
}

TEST_CASE("a batched step allocates nothing", "[sim][plant_batch][heap]") {
  const auto s = testing::robot_spec("arm3");
  const int n = s.dof(), count = 16;
  for (model::Backend backend : {model::Backend::generated, model::Backend::numeric}) {
    PlantBatch batch(model::make_model(s, model::Params::from_spec(s), backend), rough(s), count);
    batch.reset(0.0, Eigen::VectorXd::Constant(n * count, 0.3), Eigen::VectorXd::Zero(n * count));
    const Eigen::VectorXd tau = Eigen::VectorXd::Constant(s.actuated_count() * count, 0.5);
    testing::HeapCounter heap;
    for (int k = 0; k < 10; ++k) batch.step(tau, 1e-3);
    CHECK(heap.calls() == 0);
  }
}

TEST_CASE("the batched plant refuses a count below one and states of the wrong size",
          "[sim][plant_batch]") {
  const auto s = testing::robot_spec("uarm2");
  const model::Params p = model::Params::from_spec(s);
  CHECK_THROWS_WITH(PlantBatch(model::make_model(s, p), rough(s), 0),
                    "PlantBatch: count must be at least 1");
  PlantConfig bad = rough(s);
  bad.substeps = 0;
  CHECK_THROWS_WITH(PlantBatch(model::make_model(s, p), bad, 4),
                    "Plant: substeps must be at least 1");
  PlantBatch batch(model::make_model(s, p), rough(s), 4);
  CHECK_THROWS_WITH(batch.reset(0.0, Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(8)),
                    "PlantBatch::reset: q and qd need n x count values");
}
