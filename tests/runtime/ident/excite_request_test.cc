// What `underact excite` and underact.excite share (runtime/ident/excite_request.h): the
// optimiser's options from a request and the spec's limits, each bad option named in the
// caller's style (flag or keyword), and the scenario of the optimised run, the same for the same
// request, its `robot:` relative to the scenario's folder.
#include "runtime/ident/excite_request.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "description/units.h"
#include "tests/support/control_fixtures.h"

using namespace underact;
using namespace underact::ident;
using underact::testing::robot_spec;

namespace {

std::string error_of(const ExciteRequest& r, OptionStyle style) {
  try {
    excitation_options(r, robot_spec("uarm2"), style);
  } catch (const ExciteRequestError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("an option is named as the command's flag or as Python's keyword", "[ident][excite]") {
  CHECK(option_name("max-passive-speed", OptionStyle::flag) == "--max-passive-speed");
  CHECK(option_name("max-passive-speed", OptionStyle::keyword) == "max_passive_speed");
  ExciteRequest r;
  r.duration = -1;
  CHECK(error_of(r, OptionStyle::flag) == "--duration: -1 is not in (0, 10000]");
  CHECK(error_of(r, OptionStyle::keyword) == "duration: -1 is not in (0, 10000]");
  r = ExciteRequest{};
  r.base_hz = 0;
  CHECK(error_of(r, OptionStyle::keyword) == "base_frequency: 0 is not in (0, 100]");
  r = ExciteRequest{};
  r.harmonics = 17;
  CHECK(error_of(r, OptionStyle::flag) == "--harmonics: 17 is not in [1, 16]");
  r = ExciteRequest{};
  r.seed = 1.5;
  CHECK(error_of(r, OptionStyle::keyword) == "seed: 1.5 is not a whole number >= 0");
  r = ExciteRequest{};
  r.initial_deg = {1, 2, 3};
  CHECK(error_of(r, OptionStyle::keyword) == "initial_deg: 3 values, robot 'uarm2' has 2 joints");
  CHECK(error_of(ExciteRequest{}, OptionStyle::flag) == "no error");
}

TEST_CASE("the optimiser's options come from the request and the spec's limits",
          "[ident][excite]") {
  ExciteRequest r;
  r.initial_deg = {10, -20};
  r.range_deg = 45;
  r.max_speed = 1.5;
  r.max_passive_speed = 7;
  r.max_torque = 3;
  const ExcitationOptions o = excitation_options(r, robot_spec("uarm2"), OptionStyle::flag);
  // uarm2: q1 actuated without limits (range-deg about its offset), q2 passive (unbounded).
  CHECK(o.offset[0] == Approx(10 * kRadPerDeg));
  CHECK(o.passive_initial[0] == Approx(-20 * kRadPerDeg));
  CHECK(o.lower[0] == Approx(-35 * kRadPerDeg));
  CHECK(o.upper[0] == Approx(55 * kRadPerDeg));
  CHECK(std::isinf(o.lower[1]));
  CHECK(std::isinf(o.upper[1]));
  CHECK(o.speed[0] == 1.5);
  CHECK(o.speed[1] == 7);
  CHECK(o.torque[0] == 3);  // no torque_limit in the spec
  CHECK(o.harmonics == r.harmonics);
}

TEST_CASE("the scenario of an exciting run: the same for the same request, robot relative",
          "[ident][excite]") {
  const description::RobotSpec spec = robot_spec("uarm2");
  ExciteRequest r;
  r.duration = 2;
  r.harmonics = 2;
  r.restarts = 1;
  r.iterations = 10;
  const std::string at = UNDERACT_SOURCE_DIR "/scenarios/excite.yaml";
  const ExciteResult a = excite(spec, r, OptionStyle::keyword, at);
  CHECK(a.excitation.feasible());
  CHECK(a.scenario.find("robot: ../robots/uarm2.yaml\n") != std::string::npos);
  CHECK(a.scenario.find("  type: trajectory\n") != std::string::npos);
  CHECK(a.scenario.find("  gains: {kp: 400, kd: 40, ki: 0}\n") != std::string::npos);
  CHECK(excite(spec, r, OptionStyle::flag, at).scenario == a.scenario);
  // Under another gravity (the U-ARM lies horizontal): optimised under it, and the scenario
  // plays under it; a wrong count is named in the caller's style.
  ExciteRequest flat = r;
  flat.gravity = {0, 0};
  const ExciteResult h = excite(spec, flat, OptionStyle::flag, at);
  CHECK(h.excitation.feasible());
  CHECK(h.excitation.condition != a.excitation.condition);
  CHECK(h.scenario.find("robot: ../robots/uarm2.yaml\ngravity: [0, 0]\n") != std::string::npos);
  CHECK(h.scenario.find("\n# Under this gravity, not the spec's: identify with --gravity 0,0.\n") !=
        std::string::npos);
  CHECK(a.scenario.find("gravity") == std::string::npos);
  flat.gravity = {0, 0, -9.81};
  CHECK_THROWS_WITH(excite(spec, flat, OptionStyle::keyword, at),
                    "gravity: expected 2 values for the planar arm 'uarm2', got 3");
  CHECK_THROWS_WITH(excite(spec, flat, OptionStyle::flag, at),
                    "--gravity: expected 2 values for the planar arm 'uarm2', got 3");
  // No run within a torque no run can keep: the advice names the keywords.
  r.max_torque = 0.01;
  std::string error = "no error";
  try {
    excite(spec, r, OptionStyle::keyword, at);
  } catch (const ExciteRequestError& e) {
    error = e.what();
  }
  CHECK(error.find("excite: no run of robot 'uarm2' within its limits was found") == 0);
  CHECK(error.find("raise max_speed, max_passive_speed, max_torque or range_deg, or lower "
                   "harmonics") != std::string::npos);
}
