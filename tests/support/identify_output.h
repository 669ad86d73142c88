// Reading what `underact identify` and `underact simulate` print and write, for the tests of
// the identification loop (tests/runtime/cli/identify_test.cc, excite_test.cc).
#pragma once

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>

#include "tests/support/run_command.h"

namespace underact::testing {

/// The estimate identify printed for the base parameter `name` (its line's first number after
/// the name).
inline double printed_estimate(const std::string& out, const std::string& name) {
  const std::size_t at = out.find("\n  " + name + " ");
  REQUIRE(at != std::string::npos);
  std::istringstream line(out.substr(at + 3 + name.size()));
  double v = NAN;
  line >> v;
  return v;
}

/// The first brake time of a summary.json.
inline double summary_brake_time(const std::string& summary) {
  const std::size_t k = summary.find("\"brake_times_s\": [");
  REQUIRE(k != std::string::npos);
  return std::stod(summary.substr(summary.find('[', k) + 1));
}

/// The brake times of J1 and of J2 rerun with `model` (a spec identify --out wrote, in `dir`)
/// as its controller's model, simulated into `dir`.
struct J2Rerun {
  double j1 = NAN, j2_identified = NAN;
};
inline J2Rerun rerun_j2_with(const std::string& dir, const std::string& model) {
  std::string j2 = read_file(kScenarios + "J2.yaml");
  const std::size_t at = j2.find("robot: ../robots/uarm2.yaml");
  REQUIRE(at != std::string::npos);
  j2.replace(at, 27, "robot: " UNDERACT_SOURCE_DIR "/robots/uarm2.yaml\nmodel: " + model);
  write_file(dir + "/J2-identified.yaml", j2);
  J2Rerun out;
  auto r =
      run_command(kUnderact + " simulate " + dir + "/J2-identified.yaml --out " + dir + "/j2i");
  REQUIRE(r.exit_code == 0);
  out.j2_identified = summary_brake_time(read_file(dir + "/j2i/summary.json"));
  r = run_command(kUnderact + " simulate " + kScenarios + "J1.yaml --out " + dir + "/j1");
  REQUIRE(r.exit_code == 0);
  out.j1 = summary_brake_time(read_file(dir + "/j1/summary.json"));
  return out;
}

}  // namespace underact::testing
