// `underact excite` and the identification loop closed on it: the exciting run of uarm2 is a
// scenario simulate runs; on a plant 1.3 times the spec (delta on the plant) with the U-ARM's
// friction (EJ1's: a motor and gearbox on joint 1, a bearing on joint 2) and its 1 mrad
// encoder, identify recovers the plant's base parameters from the run's log (its positions
// quantised as the encoder gives them, no velocities) and J2 rerun with the identified model
// brakes where J1 does (the figure of docs/identification.md drawn on the way). The same loop
// through the real-time controller: the exciting run
// played by `underact uarm` on the virtual U-ARM of that plant, identified from its log's
// encoder positions. Bad options are exit 2 with nothing written.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/report/gnuplot.h"
#include "tests/support/identify_output.h"
#include "tests/support/run_command.h"

using underact::testing::kUnderact;
using underact::testing::printed_estimate;
using underact::testing::read_file;
using underact::testing::run_command;
using underact::testing::temp_dir;
using underact::testing::write_file;

namespace {

const std::string kUarm2 = UNDERACT_SOURCE_DIR "/robots/uarm2.yaml";
constexpr double kCountsPerRev = 6283;  // the U-ARM's encoder: 1 mrad per count

// The number after `key` in `text`.
double number_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  REQUIRE(at != std::string::npos);
  return std::stod(text.substr(at + key.size()));
}

// A simulate log as the U-ARM's encoders give it: each joint's position rounded to whole
// counts, no velocity columns (identify then differentiates the positions).
std::string encoder_log(const std::string& csv, const std::vector<std::string>& joints) {
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  for (std::stringstream h(header); h.good();) {
    std::string c;
    std::getline(h, c, ',');
    names.push_back(c);
  }
  auto keep = [&](std::size_t c) { return names[c].rfind("qdot_", 0) != 0; };
  auto quantised = [&](std::size_t c) {
    for (const std::string& j : joints)
      if (names[c] == j) return true;
    return false;
  };
  std::string out;
  for (std::size_t c = 0; c < names.size(); ++c)
    if (keep(c)) out += (out.empty() ? "" : ",") + names[c];
  out += "\n";
  const double count = 2 * M_PI / kCountsPerRev;
  for (std::string line; std::getline(in, line);) {
    std::stringstream row(line);
    std::string cell, text;
    for (std::size_t c = 0; std::getline(row, cell, ','); ++c) {
      if (!keep(c)) continue;
      if (!text.empty()) text += ",";
      if (quantised(c)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", count * std::round(std::stod(cell) / count));
        text += buf;
      } else {
        text += cell;
      }
    }
    out += text + "\n";
  }
  return out;
}

// excite's scenario of uarm2 (10 s, the defaults) with the plant's keys: 1.3 times the spec's
// masses and inertias, the U-ARM's friction, and `extra`.
std::string excite_on_plant(const std::string& dir, const std::string& extra) {
  const auto r = run_command(kUnderact + " excite --robot " + kUarm2 + " --out " + dir +
                             "/excite.yaml --duration 10");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  return read_file(dir + "/excite.yaml") +
         "delta: 1.3\n"
         "delta_on: plant\n"
         "torque_limit: 10.0\n"
         "friction:\n"
         "  - {viscous: 0.05, coulomb: 0.15, static: 0.3, stribeck_rad_s: 0.02}\n"
         "  - {viscous: 0.002, coulomb: 0.005}\n"
         "friction_smoothing_rad_s: 0.001\n" +
         extra;
}

// identify on the encoder log `log` (--cutoff 8 --min-speed 0.2) recovers the plant's base
// parameters (1 %) and friction (5 %), and J2 rerun with the model it wrote brakes within
// 0.05 s of J1.
// With `figure`, the figure of docs/identification.md where gnuplot is installed: the plant's
// base parameters (examples/identification/uarm2-plant.yaml) as the truth.
void check_identified(const std::string& dir, const std::string& log, bool figure = false) {
  // The encoder's 1 mrad steps differentiated twice: the filter's cutoff lowered from 20 Hz to
  // 8 Hz (at 20 Hz the quantisation noise in the accelerations biases the inertias by a fifth
  // towards zero), and the rows slower than 0.2 rad/s dropped (about the velocity reversals,
  // where the filter smears the Coulomb step; docs/identification.md).
  const bool draw = figure && !underact::report::find_program("gnuplot").empty();
  const std::string figure_options = " --figure " + dir + "/identification.png --truth " +
                                     UNDERACT_SOURCE_DIR
                                     "/examples/identification/uarm2-plant.yaml";
  auto r = run_command(kUnderact + " identify --robot " + kUarm2 + " --log " + log +
                       " --cutoff 8 --min-speed 0.2 --out " + dir + "/uarm2-identified.yaml" +
                       (draw ? figure_options : ""));
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  if (draw)
    CHECK(read_file(dir + "/identification.png").rfind("\x89PNG\r\n\x1a\n", 0) == 0);
  else if (figure)
    WARN("gnuplot is not on PATH: the figure is not drawn");
  // The plant's base parameters (uarm2: l1 = 0.26, m1 = 1.06, I1 = 0.031, c1 = 0.12; m2 = 0.29,
  // I2 = 0.020, c2 = 0.25), times delta = 1.3.
  const double d = 1.3;
  CHECK(printed_estimate(r.out, "mx1 + 0.26 m2") == Approx(d * 0.2026).epsilon(0.01));
  CHECK(printed_estimate(r.out, "zz1 + 0.0676 m2") == Approx(d * 0.065868).epsilon(0.01));
  CHECK(printed_estimate(r.out, "mx2") == Approx(d * 0.0725).epsilon(0.01));
  CHECK(printed_estimate(r.out, "zz2") == Approx(d * 0.038125).epsilon(0.01));
  // The across moments are zero: within 1 % of the link's first moment.
  CHECK(std::abs(printed_estimate(r.out, "my1")) <= 0.01 * d * 0.2026);
  CHECK(std::abs(printed_estimate(r.out, "my2")) <= 0.01 * d * 0.0725);
  CHECK(printed_estimate(r.out, "fv1") == Approx(0.05).epsilon(0.05));
  CHECK(printed_estimate(r.out, "fc1") == Approx(0.15).epsilon(0.05));
  CHECK(printed_estimate(r.out, "fv2") == Approx(0.002).epsilon(0.05));
  CHECK(printed_estimate(r.out, "fc2") == Approx(0.005).epsilon(0.05));
  // J2 with the identified model: it brakes within 0.05 s of J1.
  const auto [j1, identified] = underact::testing::rerun_j2_with(dir, "uarm2-identified.yaml");
  INFO("J1 " << j1 << " s, J2 with the model identified from the exciting run " << identified
             << " s");
  CHECK(std::abs(identified - j1) <= 0.05);
}

}  // namespace

TEST_CASE("excite writes a scenario of Fourier series within the limits that simulate runs",
          "[cli][excite]") {
  const std::string dir = temp_dir();
  const auto r = run_command(kUnderact + " excite --robot " + kUarm2 + " --out " + dir +
                             "/excite.yaml --duration 5 --restarts 2 --iterations 60");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const double condition = number_after(r.out, "condition number of the base regressor: ");
  CHECK(condition >= 1);
  CHECK(std::isfinite(condition));
  const double peak = number_after(r.out, "peak torque ");
  CHECK(peak <= 5.0);
  const std::string text = read_file(dir + "/excite.yaml");
  CHECK(text.find("type: trajectory") != std::string::npos);
  CHECK(text.find("- fourier:") != std::string::npos);
  const auto s = run_command(kUnderact + " simulate " + dir + "/excite.yaml --out " + dir + "/run");
  INFO(s.out << s.err);
  CHECK(s.exit_code == 0);
  // The plant is the model: the tracker follows the series closely (max error printed in the
  // summary, degrees), the passive joint free throughout.
  const std::string summary = read_file(dir + "/run/summary.json");
  CHECK(summary.find("\"controller\": \"trajectory\"") != std::string::npos);
  // The same seed, the same scenario.
  const auto again = run_command(kUnderact + " excite --robot " + kUarm2 + " --out " + dir +
                                 "/again.yaml --duration 5 --restarts 2 --iterations 60");
  REQUIRE(again.exit_code == 0);
  CHECK(read_file(dir + "/again.yaml") == text);
}

TEST_CASE("excite refuses bad options with exit 2 and writes nothing", "[cli][excite]") {
  const std::string dir = temp_dir();
  const std::string base = kUnderact + " excite --robot " + kUarm2 + " --out " + dir + "/x.yaml";
  auto r = run_command(base + " --duration -1");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--duration: -1 is not in (0, 10000]") != std::string::npos);
  r = run_command(base + " --harmonics 40");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--harmonics: 40 is not in [1, 16]") != std::string::npos);
  r = run_command(base + " --initial-deg 1,2,3");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--initial-deg: 3 values, robot 'uarm2' has 2 joints") != std::string::npos);
  // A torque limit no run can keep (gravity alone needs more).
  r = run_command(base + " --max-torque 0.01 --restarts 1 --iterations 5 --duration 1");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("no run of robot 'uarm2' within its limits was found") != std::string::npos);
  CHECK(r.err.find("joint 'q1''s torque limit") != std::string::npos);
  // A robot spec with a bad value: its file, line and key.
  write_file(dir + "/bad.yaml", read_file(kUarm2) + "  extra: 1\n");
  r = run_command(kUnderact + " excite --robot " + dir + "/bad.yaml --out " + dir + "/x.yaml");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(dir + "/bad.yaml:") != std::string::npos);
  CHECK(!std::filesystem::exists(dir + "/x.yaml"));
  CHECK(!std::filesystem::exists(dir + "/x.yaml.tmp"));
}

TEST_CASE("the loop closed: excite, simulate on the heavier plant, identify, J2 brakes as J1",
          "[cli][excite]") {
  const std::string dir = temp_dir();
  // The plant's encoder: the controller reads counts.
  write_file(dir + "/excite-plant.yaml",
             excite_on_plant(dir, "measurement: {counts_per_rev: 6283}\n"));
  const auto r =
      run_command(kUnderact + " simulate " + dir + "/excite-plant.yaml --out " + dir + "/run");
  REQUIRE(r.exit_code == 0);
  write_file(dir + "/encoder.csv",
             encoder_log(read_file(dir + "/run/trajectory.csv"), {"q1", "q2"}));
  check_identified(dir, dir + "/encoder.csv", true);
}

TEST_CASE("the loop on the real-time controller: excite, uarm on the virtual U-ARM, identify",
          "[cli][excite][uarm]") {
  const std::string dir = temp_dir();
  // The virtual U-ARM's plant is the scenario's; its encoder and DAC the experiment's (6283
  // counts/rev, 12 bits at the 10 N m torque limit). The free link swings past 180 deg.
  write_file(dir + "/excite-plant.yaml", excite_on_plant(dir, ""));
  write_file(dir + "/excite-rt.yaml",
             "scenario: excite-plant.yaml\n"
             "safety: {position_limit_deg: [[-180, 180], [-360, 360]]}\n");
  const auto r = run_command(kUnderact + " uarm --experiment " + dir +
                             "/excite-rt.yaml --clock simulated --out " + dir + "/uarm");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const std::string summary = read_file(dir + "/uarm/summary.json");
  CHECK(summary.find("\"controller\": \"trajectory\"") != std::string::npos);
  CHECK(summary.find("\"tripped\": false") != std::string::npos);
  // The log's positions are the encoders' counts already; its filtered velocities are dropped.
  const std::string log = read_file(dir + "/uarm/log.csv");
  REQUIRE(log.rfind("t,q1,q2,qdot_q1,qdot_q2,tau_q1,applied_q1,s1,brake_q2,safe\n", 0) == 0);
  write_file(dir + "/encoder.csv", encoder_log(log, {"q1", "q2"}));
  check_identified(dir, dir + "/encoder.csv");
}
