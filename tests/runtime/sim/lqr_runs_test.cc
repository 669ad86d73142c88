// The LQR's balancing runs (scenarios/L1.yaml, L1-delta.yaml; docs/linearization.md): the Table 1
// arm upright on its passive joint from 5 deg off, with friction and delta = 1.3 on the plant,
// converges and holds; at delta = 2.5 the nominal gain no longer holds it. Both backends in the
// normal build; the generated one under the sanitizers (the numeric model is slow there).
#include <catch2/catch.hpp>
#include <cmath>

#include "runtime/sim/simulation.h"
#include "tests/support/run_command.h"
#include "tests/support/sanitizers.h"

using namespace underact;
using namespace underact::sim;
using underact::testing::kScenarios;

namespace {

std::vector<Backend> lqr_backends() {
#if defined(UNDERACT_TEST_ASAN) || defined(UNDERACT_TEST_TSAN)
  return {Backend::generated};
#else
  return {Backend::generated, Backend::numeric};
#endif
}

}  // namespace

TEST_CASE("L1: the LQR balances the Table 1 arm upright on its passive joint, delta = 1.3") {
  for (const Backend backend : lqr_backends()) {
    Scenario sc = load_scenario(kScenarios + "L1.yaml");
    sc.backend = backend;
    Simulation sim(sc);
    sim.run();
    const RunSummary s = sim.summary();
    INFO(s.backend << ": " << s.diagnosis);
    CHECK(s.controller == "lqr");
    CHECK(s.converged);
    CHECK(s.brake_times_s.empty() || std::isnan(s.brake_times_s[0]));
    // It holds: the last quarter of the run within a hundredth of a degree of upright.
    CHECK(s.final_error_deg.cwiseAbs().maxCoeff() < 0.01);
    CHECK(s.settle_time_s < 3.0);
  }
}

TEST_CASE("L1-delta: at delta = 2.5 the nominal gain no longer holds the arm upright") {
  for (const Backend backend : lqr_backends()) {
    Scenario sc = load_scenario(kScenarios + "L1-delta.yaml");
    sc.backend = backend;
    Simulation sim(sc);
    sim.run();
    const RunSummary s = sim.summary();
    INFO(s.backend);
    CHECK_FALSE(s.converged);
    CHECK(s.final_error_deg.cwiseAbs().maxCoeff() > 10.0);
    CHECK_FALSE(s.diagnosis.empty());
  }
}
