// Sweep files: the schema, the case enumeration (grid, one at a time, random draws), the values
// written into each case's scenario, and bad input as FILE:LINE:COL with the scenario's message.
#include "runtime/sweep/sweep_file.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <set>

#include "description/units.h"
#include "tests/runtime/sweep/sweep_test_support.h"

using underact::kRadPerDeg;
using underact::description::SpecError;
using underact::sweep::load_sweep;
using underact::testing::kSweepScenarios;
using underact::testing::read_file;
using underact::testing::small_sweep;
using underact::testing::temp_dir;
using underact::testing::write_file;
using underact::testing::write_sweep;

namespace {

/// The message of the SpecError that loading `body` raises, or "" if it loads.
std::string load_error(const std::string& body, bool check_all = false) {
  const std::string path = write_sweep(temp_dir(), "bad", body);
  try {
    const auto sw = load_sweep(path);
    if (check_all) underact::sweep::check_cases(sw, 1);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

const std::string kJ1 = "scenario: " + kSweepScenarios + "J1.yaml\n";

}  // namespace

TEST_CASE("a grid sweep enumerates the outer product, random draws fastest", "[sweep]") {
  const auto sw = load_sweep(small_sweep(temp_dir()));
  REQUIRE(sw.axes.size() == 4);
  CHECK(sw.case_count() == 1 * 3 * 2 * 3);
  CHECK(sw.axes[1].values.size() == 3);
  CHECK(sw.axes[1].values[1].number == 1.0);  // 0.8 + 0.4 / 2, rounded to 15 digits
  CHECK(sw.axes[1].values[1].text == "1");
  // Case 7: delta index 1, friction index 0, sample 1.
  const auto in = sw.inputs(7);
  CHECK(in.value_index[1] == 1);
  CHECK(in.value_index[2] == 0);
  CHECK(in.sample == 1);
  // Common random numbers: sample 1 draws the same pose at every grid point, and draws differ.
  std::set<std::string> draws;
  for (long i = 0; i < sw.case_count(); ++i) {
    const auto c = sw.inputs(i);
    CHECK(c.values[3].text == sw.inputs(c.sample).values[3].text);
    CHECK(c.values[3].number >= 80.0);
    CHECK(c.values[3].number < 100.0);
    draws.insert(c.values[3].text);
  }
  CHECK(draws.size() == 3);
}

TEST_CASE("a case's scenario carries its values", "[sweep]") {
  const auto sw = load_sweep(small_sweep(temp_dir()));
  const auto in = sw.inputs(sw.case_count() - 1);  // delta 1.2, friction x10, sample 2
  const auto sc = sw.scenario(in);
  CHECK(sc.name == "J1");
  CHECK(sc.duration == 0.3);
  CHECK(sc.delta == 1.2);
  CHECK(sc.friction.joints[0].viscous == 0.001 * 10);
  CHECK(sc.friction.joints[1].coulomb == 0.002 * 10);
  CHECK(sc.q0[1] == Approx(in.values[3].number * kRadPerDeg).epsilon(1e-15));
  CHECK(sc.q0[0] == Approx(-45 * kRadPerDeg));  // untouched
}

TEST_CASE("one axis at a time varies each axis alone", "[sweep]") {
  const std::string path =
      write_sweep(temp_dir(), "oat",
                  "scenarios: [" + kSweepScenarios + "J1.yaml, " + kSweepScenarios +
                      "C1.yaml]\n"
                      "combine: one_at_a_time\n"
                      "axes:\n"
                      "  - {key: delta, values: [0.5, 2]}\n"
                      "  - {key: control_period_s, values: [0.0005, 0.002, 0.005]}\n");
  const auto sw = load_sweep(path);
  CHECK(sw.case_count() == 2 * (2 + 3));
  const auto in = sw.inputs(8);  // C1, second axis, second value
  CHECK(in.scenario == 1);
  CHECK(in.values[0].text.empty());
  CHECK(in.values[1].text == "0.002");
  const auto sc = sw.scenario(in);
  CHECK(sc.name == "C1");
  CHECK(sc.period == 0.002);
  CHECK(sc.delta == 1.0);
}

TEST_CASE("a key path reaches into maps and lists, and may add a key", "[sweep]") {
  const auto sw = load_sweep(write_sweep(temp_dir(), "paths",
                                         kJ1 + "axes:\n"
                                               "  - {key: controller.controlled.P, values: [40]}\n"
                                               "  - {key: tolerance.angle_deg, values: [0.5]}\n"
                                               "  - {key: delta_on, values: [controller]}\n"));
  const auto sc = sw.scenario(sw.inputs(0));
  CHECK(sc.controller.vsc.P(0, 0) == 40.0);
  CHECK(sc.angle_tolerance == Approx(0.5 * kRadPerDeg));
  CHECK(sc.delta_on == underact::sim::DeltaSide::controller);
  CHECK(std::isnan(sw.axes[2].values[0].number));
}

TEST_CASE("bad sweep files name the sweep file's line and column", "[sweep]") {
  // A value the scenario rejects: the sweep's position, then the scenario's own message.
  std::string e = load_error(kJ1 + "axes:\n  - key: delta\n    values: [1.0, -2]\n");
  CHECK(e.find("bad.yaml:4:19: error: axes[0].values[1]: delta = -2 in ") != std::string::npos);
  CHECK(e.find("J1.yaml: delta: must be positive, got '-2'") != std::string::npos);
  // An unknown key: the scenario's "unknown key" message.
  e = load_error(kJ1 + "axes:\n  - {key: deltaa, values: [1]}\n");
  CHECK(e.find("bad.yaml:3:28: error: axes[0].values[0]: deltaa = 1 in ") != std::string::npos);
  CHECK(e.find("unknown key 'deltaa'") != std::string::npos);
  // An index past the end of a list.
  e = load_error(kJ1 + "axes:\n  - {key: 'initial_deg[2]', values: [1]}\n");
  CHECK(e.find("'initial_deg' has 2 values in the scenario, so no [2]") != std::string::npos);
  // A range that leaves the scenario's limits, at the range.
  e = load_error(kJ1 + "axes:\n  - key: delta\n    range: {from: 1, to: 200, steps: 3}\n");
  CHECK(e.find("bad.yaml:4:12: error: axes[0].range: delta = 100.5 in") != std::string::npos);
  CHECK(e.find("must be at most 100") != std::string::npos);
  // A random draw the scenario rejects: found by check_cases, naming the case.
  e = load_error(kJ1 + "axes:\n  - key: delta\n    normal: {mean: 0.1, sd: 1}\nsamples: 50\n",
                 true);
  CHECK(e.find("bad.yaml:3:5: error: axes[0]: case 0 (delta = -") != std::string::npos);
  // The sweep's own keys.
  CHECK(
      load_error(kJ1 + "axes:\n  - {key: delta, values: [1], range: {from: 1, to: 2, steps: 2}}\n")
          .find("exactly one of 'values', 'range'") != std::string::npos);
  CHECK(load_error(kJ1 + "axes:\n  - {key: 'a..b', values: [1]}\n")
            .find("expected a scenario key path") != std::string::npos);
  CHECK(load_error(kJ1 + "axes:\n  - {key: delta, uniform: [0.5, 1.5]}\n")
            .find("missing key 'samples'") != std::string::npos);
  CHECK(load_error(kJ1 + "axes:\n  - {key: delta, values: [1]}\nsamples: 3\n")
            .find("samples needs a random axis") != std::string::npos);
  CHECK(
      load_error(kJ1 + "axes:\n  - {key: delta, values: [1]}\nfigures:\n  - {success: friction}\n")
          .find("no axis is labelled 'friction'") != std::string::npos);
  CHECK(load_error(kJ1 +
                   "axes:\n  - {key: delta, values: [1]}\n  - {key: duration_s, values: [1]}\n"
                   "figures:\n  - {heatmap: [delta, duration_s], value: settle}\n")
            .find("'settle' is not a field of a run's summary") != std::string::npos);
  CHECK(load_error(kJ1 + "axes:\n  - {key: delta, range: {from: 0, to: 1, steps: 1e9}}\n")
            .find("must be at most 1e+06") != std::string::npos);
  CHECK(load_error("scenario: nothere.yaml\naxes:\n  - {key: delta, values: [1]}\n")
            .find("bad.yaml:1:11: error: scenario: cannot read the scenario 'nothere.yaml'") !=
        std::string::npos);
  CHECK(load_error(kJ1 + "axes:\n  - {key: delta, values: [1]}\n  - {key: delta, values: [2]}\n")
            .find("a second axis labelled 'delta'") != std::string::npos);
}

TEST_CASE("the fingerprint follows the sweep and its cases", "[sweep]") {
  const std::string dir = temp_dir();
  const auto a =
      load_sweep(write_sweep(dir, "a", kJ1 + "axes:\n  - {key: delta, values: [1, 2]}\n"));
  const auto b =
      load_sweep(write_sweep(dir, "a", kJ1 + "axes:\n  - {key: delta, values: [1, 2]}\n"));
  const auto c =
      load_sweep(write_sweep(dir, "a", kJ1 + "axes:\n  - {key: delta, values: [1, 3]}\n"));
  CHECK(a.fingerprint == b.fingerprint);
  CHECK(a.fingerprint != c.fingerprint);
  CHECK(a.fingerprint.size() == 16);
}

TEST_CASE("the fingerprint follows every robot file a case reads", "[sweep]") {
  // A journal of the sweep run on another arm must not be resumed: editing the robot spec, the
  // URDF or the URDF behind an overlay changes the fingerprint; loading again does not.
  namespace fs = std::filesystem;
  const std::string dir = temp_dir();
  const std::string src = UNDERACT_SOURCE_DIR;
  fs::copy_file(src + "/robots/uarm2.yaml", dir + "/uarm2.yaml");
  fs::copy_file(src + "/tests/urdf/uarm2.urdf", dir + "/uarm2.urdf");
  write_file(dir + "/overlay.yaml", "urdf: uarm2.urdf\n");
  const std::string j1 = read_file(kSweepScenarios + "J1.yaml");
  const std::string robot_line = "robot: ../robots/uarm2.yaml";
  REQUIRE(j1.find(robot_line) != std::string::npos);
  auto edit = [](const std::string& path, const std::string& from, const std::string& to) {
    std::string text = read_file(path);
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    write_file(path, text.replace(at, from.size(), to));
  };
  for (const std::string robot : {"uarm2.yaml", "uarm2.urdf", "overlay.yaml"}) {
    INFO(robot);
    std::string sc = j1;
    sc.replace(sc.find(robot_line), robot_line.size(), "robot: " + robot);
    write_file(dir + "/J1.yaml", sc);
    const std::string body = "scenario: J1.yaml\naxes:\n  - {key: delta, values: [1, 2]}\n";
    const auto a = load_sweep(write_sweep(dir, "s", body));
    CHECK(load_sweep(write_sweep(dir, "s", body)).fingerprint == a.fingerprint);
    if (robot == "uarm2.yaml") edit(dir + "/uarm2.yaml", "mass: 1.06", "mass: 1.07");
    else if (robot == "uarm2.urdf") edit(dir + "/uarm2.urdf", "mass value=\"1.06\"", "mass value=\"1.07\"");
    else edit(dir + "/uarm2.urdf", "mass value=\"1.07\"", "mass value=\"1.08\"");
    CHECK(load_sweep(write_sweep(dir, "s", body)).fingerprint != a.fingerprint);
  }
}
