// `underact check`: the ranking of the 3-link middle-passive arm (examples/common/myarm.yaml),
// checked against simulation: the recommended q_c converges, the default (shoulder, elbow)
// diverges and says why, and --require-convergence turns that into exit 3.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "tests/support/run_command.h"

using underact::testing::read_file;
using underact::testing::run_command;
using underact::testing::temp_dir;
using underact::testing::write_file;

namespace {
const std::string kUnderact = underact::testing::kUnderactProgram;
const std::string kCommon = UNDERACT_SOURCE_DIR "/examples/common/";

/// myarm.yaml with its control: block replaced by `control` ("" for the defaults), and the
/// myarm-joint.yaml scenario on it, in `dir`; returns the scenario's path.
std::string myarm_scenario(const std::string& dir, const std::string& control) {
  std::filesystem::create_directories(dir);
  std::string spec = read_file(kCommon + "myarm.yaml");
  spec =
      std::regex_replace(spec, std::regex("control:\n  controlled: \\[elbow, wrist\\]\n"), control);
  write_file(dir + "/myarm.yaml", spec);
  std::string sc = read_file(kCommon + "myarm-joint.yaml");
  write_file(dir + "/myarm-joint.yaml", sc);
  return dir + "/myarm-joint.yaml";
}
}  // namespace

TEST_CASE("check ranks (elbow, wrist) first on the 3-link middle-passive arm", "[cli][check]") {
  const auto r = run_command(kUnderact + " check " + kCommon + "myarm.yaml --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["choices"].size() == 2);
  CHECK(j["recommended"] == nlohmann::json({"wrist", "elbow"}));
  CHECK(j["choices"][0]["controlled"] == j["recommended"]);
  CHECK(j["choices"][1]["controlled"] == nlohmann::json({"shoulder", "elbow"}));
  for (const auto& c : j["choices"])
    for (const char* k : {"min", "p5", "median", "near_singular", "driving", "weak"})
      CHECK(c.contains(k));
  CHECK(j["choices"][0]["p5"].get<double>() > j["choices"][1]["p5"].get<double>());
  CHECK(j["samples"] == 2000);
  CHECK(j["cartesian"]["choices"].size() == 3);  // x_a: (x, y), (x, phi), (y, phi)
  // The table says the same.
  const auto t = run_command(kUnderact + " check " + kCommon + "myarm.yaml");
  REQUIRE(t.exit_code == 0);
  CHECK(t.out.find("recommended: control: {controlled: [wrist, elbow]}") != std::string::npos);
  CHECK(t.out.find("| wrist, elbow | shoulder |") != std::string::npos);
}

TEST_CASE("the recommended q_c converges, the default diverges and says why", "[cli][check]") {
  const std::string dir = temp_dir();
  // The default q_c: (shoulder, elbow), q_d = wrist.
  const std::string bad = myarm_scenario(dir + "/default", "");
  auto r = run_command(kUnderact + " simulate " + bad + " --backend numeric --out " + dir +
                       "/default/out --require-convergence");
  CHECK(r.exit_code == 3);
  const auto j = nlohmann::json::parse(read_file(dir + "/default/out/summary.json"));
  CHECK(j["converged"] == false);
  const std::string why = j["diagnosis"].get<std::string>();
  CHECK(why.find("saturated") != std::string::npos);
  CHECK(why.find("q_c = (shoulder, elbow) weakly coupled (5th percentile 0.0428); `underact check` "
                 "ranks q_c = (wrist, elbow) first") != std::string::npos);
  CHECK(r.err == "underact simulate: myarm-joint did not converge: " + why + "\n");
  CHECK(j["brake_window_reached"] == nlohmann::json({false}));
  CHECK(j["driving_joint_turns"][0].get<double>() > 1.0);  // the wrist spins
  // Without --require-convergence the same run exits 0, and still says why.
  r = run_command(kUnderact + " simulate " + bad + " --backend numeric --out " + dir +
                  "/default/out2");
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("did not converge") != std::string::npos);

  // The recommended q_c.
  const std::string good =
      myarm_scenario(dir + "/good", "control:\n  controlled: [wrist, elbow]\n");
  r = run_command(kUnderact + " simulate " + good + " --backend numeric --out " + dir +
                  "/good/out --require-convergence");
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  const auto g = nlohmann::json::parse(read_file(dir + "/good/out/summary.json"));
  CHECK(g["converged"] == true);
  CHECK(g["diagnosis"].is_null());
  CHECK(g["brake_window_reached"] == nlohmann::json({true}));
}

TEST_CASE("check on bad input is exit 2", "[cli][check]") {
  const std::string dir = temp_dir();
  write_file(dir + "/bad.yaml", "name: bad\njoints: 3\n");
  auto r = run_command(kUnderact + " check " + dir + "/bad.yaml");
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind(dir + "/bad.yaml:2:", 0) == 0);
  r = run_command(kUnderact + " check " + kCommon + "myarm.yaml --samples 0");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "underact: error: --samples: must be from 1 to 1e7, got 0\n");
}
