// The LQR's balancing runs (scenarios/L1.yaml, L1-delta.yaml; docs/linearization.md): the Table 1
// arm upright on its passive joint from 5 deg off, with friction and delta = 1.3 on the plant,
// converges and holds (within 1 deg: the passive joint's Coulomb friction leaves a limit cycle);
// at delta = 4 the nominal gain no longer holds it. Both backends in the
// normal build; the generated one under the sanitizers (the numeric model is slow there).
#include <catch2/catch.hpp>
#include <cmath>

#include "runtime/sim/simulation.h"
#include "tests/support/run_backends.h"
#include "tests/support/run_command.h"

using namespace underact;
using namespace underact::sim;
using underact::testing::kScenarios;
using underact::testing::whole_run_backends;

TEST_CASE("L1: the LQR balances the Table 1 arm upright on its passive joint, delta = 1.3") {
  for (const model::Backend backend : whole_run_backends()) {
    Scenario sc = load_scenario(kScenarios + "L1.yaml");
    sc.backend = backend;
    Simulation sim(sc);
    sim.run();
    const RunSummary s = sim.summary();
    INFO(s.backend << ": " << s.diagnosis);
    CHECK(s.controller == "lqr");
    CHECK(s.converged);  // within 1 deg of upright from settle_time_s to the end
    CHECK(s.settle_time_s < 1.5);
    CHECK((s.brake_times_s.empty() || std::isnan(s.brake_times_s[0])));
    CHECK(s.max_abs_torque[0] < 10.0);
    // The passive joint's Coulomb friction leaves a limit cycle of about 0.8 deg; without it
    // the same gain brings the arm upright to within 1e-5 deg.
    CHECK(s.final_error_deg.cwiseAbs().maxCoeff() > 0.1);
    sc.friction.joints[1].coulomb = 0.0;
    Simulation frictionless(sc);
    frictionless.run();
    CHECK(frictionless.summary().converged);
    CHECK(frictionless.summary().final_error_deg.cwiseAbs().maxCoeff() < 1e-5);
  }
}

TEST_CASE("L1-delta: at delta = 4 the nominal gain no longer holds the arm upright") {
  for (const model::Backend backend : whole_run_backends()) {
    Scenario sc = load_scenario(kScenarios + "L1-delta.yaml");
    sc.backend = backend;
    Simulation sim(sc);
    sim.run();
    const RunSummary s = sim.summary();
    INFO(s.backend);
    CHECK_FALSE(s.converged);
    CHECK(s.final_error_deg.cwiseAbs().maxCoeff() > 90.0);  // fallen
    CHECK(s.diagnosis.find("saturated") != std::string::npos);
    sc.delta = 3.0;  // L1 still holds at delta = 3
    Simulation three(sc);
    three.run();
    CHECK(three.summary().converged);
  }
}
