// `underact linearize`: the JSON it prints for the pendubot upright (free and with the passive
// joint braked, continuous and discrete), and exit code 2 naming the flag for bad input.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>

#include "tests/support/run_command.h"

using underact::testing::kUnderact;
using underact::testing::run_command;

namespace {
const std::string kUpright = UNDERACT_SOURCE_DIR "/robots/uarm2.yaml --q 1.5707963267948966,0";
}  // namespace

TEST_CASE("linearize prints A, B and the controllability of the pendubot upright", "[cli]") {
  auto r = run_command(kUnderact + " linearize " + kUpright + " --braked q2");
  REQUIRE(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["time"] == "continuous");
  CHECK(j["dt"].is_null());
  const auto& f = j["free"];
  CHECK(f["joints"] == nlohmann::json({"q1", "q2"}));
  CHECK(f["inputs"] == nlohmann::json({"q1"}));
  REQUIRE(f["A"].size() == 4);
  CHECK(f["A"][0].size() == 4);
  CHECK(f["A"][0][2].get<double>() == 1.0);  // d q1/dt = qd1
  REQUIRE(f["B"].size() == 4);
  CHECK(f["B"][0].size() == 1);
  CHECK(f["B"][2][0].get<double>() > 0);  // M^-1's diagonal
  CHECK(f["controllability"]["rank"] == 4);
  CHECK(f["controllability"]["size"] == 4);
  const auto& b = j["braked"];
  CHECK(b["joints"] == nlohmann::json({"q1"}));
  CHECK(b["A"].size() == 2);
  CHECK(b["controllability"]["rank"] == 2);

  r = run_command(kUnderact + " linearize " + kUpright + " --dt 0.001");
  REQUIRE(r.exit_code == 0);
  j = nlohmann::json::parse(r.out);
  CHECK(j["dt"].get<double>() == 0.001);
  // A_d = I + A dt + A^2 dt^2 / 2 + ...: d q1 / d qd1 is dt to O(dt^3) (A's (3, 1) is ~30 / s^2).
  CHECK(j["free"]["A"][0][2].get<double>() == Approx(0.001).epsilon(1e-4));
  CHECK(j["braked"].is_null());
}

TEST_CASE("linearize rejects an actuated or unknown braked joint and bad values with exit 2", "[cli]") {
  auto r = run_command(kUnderact + " linearize " + kUpright + " --braked q1");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--braked: joint 'q1' is actuated") != std::string::npos);
  CHECK(r.out.empty());
  r = run_command(kUnderact + " linearize " + kUpright + " --braked elbow");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--braked: 'elbow' is no joint") != std::string::npos);
  r = run_command(kUnderact + " linearize " + kUpright + " --tau 1,2");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--tau: expected 1 comma-separated values") != std::string::npos);
  r = run_command(kUnderact + " linearize " + kUpright + " --dt -1");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--dt") != std::string::npos);
}
