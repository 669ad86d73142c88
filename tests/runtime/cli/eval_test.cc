// `underact eval`: the JSON it prints, and exit code 2 with a message naming the flag.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <string>

#include "tests/support/run_command.h"

using underact::testing::run_command;

namespace {
const std::string kUnderact = underact::testing::kUnderactProgram;
const std::string kUarm2 = UNDERACT_SOURCE_DIR "/robots/uarm2.yaml";
}  // namespace

TEST_CASE("eval prints M, b, x, J and Jdot_qd for uarm2", "[cli]") {
  const auto r = run_command(kUnderact + " eval " + kUarm2 + " --q 0.3,0.7 --qd 1.1,-0.4 --backend numeric");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["M"][0][0].get<double>() == Approx(0.132827).margin(1e-6));
  CHECK(j["M"][0][1].get<double>() == Approx(0.052542).margin(1e-6));
  CHECK(j["M"][1][0].get<double>() == j["M"][0][1].get<double>());
  CHECK(j["M"][1][1].get<double>() == Approx(0.038125).margin(1e-12));
  CHECK(j["b"][0].get<double>() == Approx(2.291756).margin(1e-6));
  CHECK(j["b"][1].get<double>() == Approx(0.398970).margin(1e-6));
  REQUIRE(j["x"].size() == 3);
  CHECK(j["x"][0].get<double>() == Approx(0.26 * std::cos(0.3) + 0.29 * std::cos(1.0)).margin(1e-15));
  CHECK(j["x"][2].get<double>() == Approx(1.0).margin(1e-15));
  REQUIRE(j["J"].size() == 3);
  CHECK(j["J"][0].size() == 2);
  CHECK(j["J"][2][1].get<double>() == 1.0);
  CHECK(j["Jdot_qd"].size() == 3);
  // 17 significant digits: M22 = 0.29 * 0.25^2 + 0.020 exactly as doubles give it.
  CHECK(r.out.find("\"M\":[[0.13282") != std::string::npos);
}

TEST_CASE("eval rejects a wrong count of values and non-numbers with exit 2", "[cli]") {
  auto r = run_command(kUnderact + " eval " + kUarm2 + " --q 0.3,0.7,0.1 --qd 1.1,-0.4");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "underact: error: --q: expected 2 comma-separated values, got 3 ('0.3,0.7,0.1')\n");
  CHECK(r.out.empty());
  r = run_command(kUnderact + " eval " + kUarm2 + " --q 0.3,0.7 --qd 1.1,fast");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "underact: error: --qd: 'fast' is not a finite number (in '1.1,fast')\n");
  r = run_command(kUnderact + " eval " + kUarm2 + " --q 0.3,nan --qd 1.1,0");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "underact: error: --q: 'nan' is not a finite number (in '0.3,nan')\n");
  r = run_command(kUnderact + " eval " + kUarm2 + " --q 0.3,0.7");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--qd is required") != std::string::npos);
  r = run_command(kUnderact + " eval " + kUarm2 + " --q 0.3,0.7 --qd 0,0 --backend magic");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "underact: error: --backend: 'magic' is not a backend (numeric or generated)\n");
}

TEST_CASE("eval on a bad spec is exit 2 with FILE:LINE:COL", "[cli]") {
  const auto dir = underact::testing::temp_dir();
  const std::string spec = dir + "/bad.yaml";
  underact::testing::write_file(spec,
                                "name: bad\njoints:\n  - {name: a, actuated: true, link: {mass: 0, "
                                "inertia: 1, length: 1, com: 0}}\n");
  const auto r = run_command(kUnderact + " eval " + spec + " --q 0 --qd 0");
  CHECK(r.exit_code == 2);
  CHECK(r.err == spec + ":3:44: error: joints[0].link.mass: must be positive, got '0'\n");
  CHECK(r.out.empty());
}
