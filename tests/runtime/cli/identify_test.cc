// `underact identify`: on J2's simulated log (the plant's masses and inertias 1.3 times the
// spec's, viscous 0.001 and Coulomb 0.002 friction), the base parameters it prints are the
// plant's; bad logs are exit 2 naming the file and the line or the column; --figure draws the
// PNG (a bad --figure or --truth: exit 2 naming the option and the value, nothing written).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "runtime/report/gnuplot.h"
#include "tests/support/identify_output.h"
#include "tests/support/run_command.h"

using underact::testing::kScenarios;
using underact::testing::kUnderact;
using underact::testing::read_file;
using underact::testing::run_command;
using underact::testing::temp_dir;
using underact::testing::write_file;

namespace {

const std::string kRobot = " --robot " UNDERACT_SOURCE_DIR "/robots/uarm2.yaml";

// J2's trajectory.csv, simulated once.
const std::string& j2_log() {
  static const std::string log = [] {
    const std::string dir = temp_dir() + "/j2";
    const auto r = run_command(kUnderact + " simulate " + kScenarios + "J2.yaml --out " + dir);
    REQUIRE(r.exit_code == 0);
    return dir + "/trajectory.csv";
  }();
  return log;
}

double estimate(const std::string& out, const std::string& name) {
  return underact::testing::printed_estimate(out, name);
}

}  // namespace

TEST_CASE("identify on J2's log prints the plant's base parameters", "[cli][identify]") {
  const auto r = run_command(kUnderact + " identify" + kRobot + " --log " + j2_log() +
                             " --validate " + j2_log());
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("condition number of the weighted base regressor: ") != std::string::npos);
  CHECK(r.out.find("10 base parameters of 12") != std::string::npos);
  // The plant: the spec's masses and inertias times 1.3 (J2's delta), so its base parameters
  // are 1.3 times the spec's (uarm2: l1 = 0.26, m2 = 0.29, lc2 = 0.25, I2 = 0.020).
  CHECK(estimate(r.out, "mx2") == Approx(1.3 * 0.29 * 0.25).epsilon(0.01));
  CHECK(estimate(r.out, "zz2") == Approx(1.3 * (0.020 + 0.29 * 0.25 * 0.25)).epsilon(0.01));
  CHECK(estimate(r.out, "fv1") == Approx(0.001).epsilon(0.05));
  CHECK(estimate(r.out, "fc1") == Approx(0.002).epsilon(0.05));
  CHECK(r.out.find("validation (") != std::string::npos);
}

TEST_CASE("identify --out writes a spec with a consistent full parameter set that check takes",
          "[cli][identify]") {
  const std::string out = temp_dir() + "/uarm2-identified.yaml";
  auto r = run_command(kUnderact + " identify" + kRobot + " --log " + j2_log() + " --out " + out);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("wrote " + out + ": a full, physically consistent parameter set") !=
        std::string::npos);
  const std::string text = read_file(out);
  CHECK(text.find("# uarm2 identified by underact identify from ") == 0);
  CHECK(text.find("#   viscous: [") != std::string::npos);
  CHECK(text.find("name: uarm2") != std::string::npos);
  r = run_command(kUnderact + " check " + out);
  CHECK(r.exit_code == 0);
}

TEST_CASE("identify --out on a URDF writes an overlay whose parameters are the identified ones",
          "[cli][identify]") {
  // The U-ARM as a URDF (tests/urdf/uarm2.urdf): its overlay names the URDF and replaces each
  // link's inertial values and each joint's friction; identified again from the same log, the
  // overlay's own base parameters (the spec column) are the estimates.
  const std::string dir = temp_dir();
  const std::string urdf = " --robot " UNDERACT_SOURCE_DIR "/tests/urdf/uarm2.urdf";
  auto r = run_command(kUnderact + " identify" + urdf + " --log " + j2_log() + " --out " + dir +
                       "/uarm2-overlay.yaml");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const std::string first = r.out;
  const std::string text = read_file(dir + "/uarm2-overlay.yaml");
  CHECK(text.find("# uarm2 identified by underact identify from ") == 0);
  CHECK(text.find("urdf: ") != std::string::npos);
  CHECK(text.find("joints:") != std::string::npos);
  r = run_command(kUnderact + " check " + dir + "/uarm2-overlay.yaml");
  CHECK(r.exit_code == 0);
  r = run_command(kUnderact + " identify --robot " + dir + "/uarm2-overlay.yaml --log " + j2_log());
  REQUIRE(r.exit_code == 0);
  // The spec column: the last number of the parameter's line.
  auto spec_value = [](const std::string& out, const std::string& name) {
    const std::size_t at = out.find("\n  " + name + " ");
    REQUIRE(at != std::string::npos);
    const std::string line = out.substr(at + 1, out.find('\n', at + 1) - at - 1);
    return std::stod(line.substr(line.find_last_of(' ') + 1));
  };
  for (const char* name : {"mx2", "zz2", "mx1 + 0.26 m2", "zz1 + 0.0676 m2", "fv1", "fc1"}) {
    INFO(name);
    CHECK(spec_value(r.out, name) == Approx(estimate(first, name)).epsilon(1e-3));
  }
  // The overlay's joints: key is checked as the rest of an overlay: a joint it does not have.
  write_file(dir + "/bad-overlay.yaml",
             "urdf: " UNDERACT_SOURCE_DIR "/tests/urdf/uarm2.urdf\njoints:\n  elbow: {}\n");
  r = run_command(kUnderact + " check " + dir + "/bad-overlay.yaml");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("bad-overlay.yaml:3") != std::string::npos);
  CHECK(r.err.find("elbow") != std::string::npos);
}

TEST_CASE("J2 rerun with the model identified from its log brakes as J1 does", "[cli][identify]") {
  // J2: the plant 1.3 times the controller's model (the spec). Identified from J2's own log
  // and given to the controller as its model, the run is J1's again: the brake within 0.05 s
  // of J1's brake time.
  const std::string dir = temp_dir();
  auto r = run_command(kUnderact + " identify" + kRobot + " --log " + j2_log() + " --out " + dir +
                       "/uarm2-identified.yaml");
  REQUIRE(r.exit_code == 0);
  const auto [j1, identified] = underact::testing::rerun_j2_with(dir, "uarm2-identified.yaml");
  const auto brake_time = underact::testing::summary_brake_time;
  const double j2_time =
      brake_time(read_file(j2_log().substr(0, j2_log().rfind('/')) + "/summary.json"));
  INFO("J1 " << j1 << " s, J2 " << j2_time << " s, J2 with the identified model " << identified
             << " s");
  CHECK(std::abs(identified - j1) <= 0.05);
}

TEST_CASE("identify refuses bad logs with exit 2 naming the file and the column",
          "[cli][identify]") {
  const std::string dir = temp_dir();
  std::string text = read_file(j2_log());
  // A value that is not a number on line 3.
  std::string bad = text;
  const std::size_t line3 = bad.find('\n', bad.find('\n') + 1) + 1;
  bad.replace(line3, bad.find(',', line3) - line3, "abc");
  write_file(dir + "/bad.csv", bad);
  auto r = run_command(kUnderact + " identify" + kRobot + " --log " + dir + "/bad.csv");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(dir + "/bad.csv:3: column 't': 'abc' is not a finite number") !=
        std::string::npos);
  // A log without the torques.
  write_file(dir + "/no_tau.csv", "t,q1,q2\n0,0,0\n0.001,0,0\n0.002,0,0\n");
  r = run_command(kUnderact + " identify" + kRobot + " --log " + dir + "/no_tau.csv");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("no_tau.csv: no column 'tau_q1'") != std::string::npos);
  // A file that is not there.
  r = run_command(kUnderact + " identify" + kRobot + " --log " + dir + "/none.csv");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("none.csv:0: cannot be read") != std::string::npos);
  // Too few samples.
  write_file(dir + "/short.csv",
             text.substr(0, text.find('\n') + 1) + "0,0,0,0,0,0,0,0,0,0,0,0,0,0\n");
  r = run_command(kUnderact + " identify" + kRobot + " --log " + dir + "/short.csv");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("short.csv: 1 samples") != std::string::npos);
}

TEST_CASE("identify names the base parameters a log leaves unexcited", "[cli][identify]") {
  // The arm at rest: nothing moves, so nothing is excited (every row is slower than the
  // minimum speed: too few rows).
  const std::string dir = temp_dir();
  std::string log = "t,q1,q2,qdot_q1,qdot_q2,tau_q1,brake_q2\n";
  for (int k = 0; k < 2000; ++k) log += std::to_string(k * 0.001) + ",0.1,0.2,0,0,0.5,1\n";
  write_file(dir + "/rest.csv", log);
  auto r = run_command(kUnderact + " identify" + kRobot + " --log " + dir + "/rest.csv");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("rest.csv: 0 rows for 10 base parameters") != std::string::npos);
  // Only q1 moving, q2 braked (J2's first second has it free, the rest braked: the log cut to
  // its braked part).
  const std::string full = read_file(j2_log());
  std::string braked = full.substr(0, full.find('\n') + 1);
  std::istringstream in(full.substr(full.find('\n') + 1));
  for (std::string line; std::getline(in, line);) {
    // brake_q2 is column 8 (t, q1, q2, qdot_q1, qdot_q2, tau_q1, s1, brake_q2).
    std::size_t at = 0;
    for (int c = 0; c < 7; ++c) at = line.find(',', at) + 1;
    if (line.compare(at, 2, "1,") == 0) braked += line + "\n";
  }
  write_file(dir + "/braked.csv", braked);
  r = run_command(kUnderact + " identify" + kRobot + " --log " + dir + "/braked.csv");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("the logs do not excite every base parameter") != std::string::npos);
  CHECK(r.err.find("fv2") != std::string::npos);
}

TEST_CASE("identify --gravity: a U-ARM log of the horizontal plane under its own gravity",
          "[cli][identify]") {
  // A log records no gravity: EJ2 runs in the horizontal plane (gravity 0, 0) while uarm2's
  // spec hangs in the vertical one. Under the spec's gravity the regressor has gravity columns
  // the log cannot fit (10 base parameters); under the run's, link 1's first moments drop out
  // (8) and the condition number falls.
  const std::string dir = temp_dir() + "/ej2";
  auto r =
      run_command(kUnderact + " uarm --experiment EJ2 --clock simulated --duration 3 --out " + dir);
  REQUIRE(r.exit_code == 0);
  const std::string log = " --log " + dir + "/log.csv";
  auto condition = [](const std::string& out) {
    const std::string key = "condition number of the weighted base regressor: ";
    const std::size_t at = out.find(key);
    REQUIRE(at != std::string::npos);
    return std::stod(out.substr(at + key.size()));
  };
  const auto vertical = run_command(kUnderact + " identify" + kRobot + log);
  REQUIRE(vertical.exit_code == 0);
  CHECK(vertical.out.find("10 base parameters of 12") != std::string::npos);
  const auto flat = run_command(kUnderact + " identify" + kRobot + log + " --gravity 0,0");
  INFO(flat.out << flat.err);
  REQUIRE(flat.exit_code == 0);
  CHECK(flat.out.find("8 base parameters of 12") != std::string::npos);
  CHECK(condition(flat.out) < condition(vertical.out) / 3);
  // A value per axis of the arm's plane, numbers only.
  r = run_command(kUnderact + " identify" + kRobot + log + " --gravity 0,0,-9.81");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--gravity: expected 2 values for the planar arm 'uarm2', got 3") !=
        std::string::npos);
  r = run_command(kUnderact + " identify" + kRobot + log + " --gravity 0,nan");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--gravity") != std::string::npos);
}

TEST_CASE("identify --figure draws the torques and the parameters as one PNG", "[cli][identify]") {
  if (underact::report::find_program("gnuplot").empty()) {
    WARN("gnuplot is not on PATH: not run");  // Catch2 2 has no SKIP
    return;
  }
  const std::string dir = temp_dir();
  const std::string urdf = UNDERACT_SOURCE_DIR "/tests/urdf/uarm2.urdf";
  auto r = run_command(kUnderact + " identify" + kRobot + " --log " + j2_log() + " --validate " +
                       j2_log() + " --figure " + dir + "/id.png --truth " + urdf);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("wrote " + dir + "/id.png: the torques on " + j2_log() +
                   ", logged and predicted; the base parameters against the truth (" + urdf +
                   ")") != std::string::npos);
  CHECK(read_file(dir + "/id.png").rfind("\x89PNG\r\n\x1a\n", 0) == 0);
  // Only the PNG: the script and its data were drawn in a folder since removed.
  CHECK(std::distance(std::filesystem::directory_iterator(dir),
                      std::filesystem::directory_iterator()) == 1);
  // Without --truth the reference is the spec, and says so.
  r = run_command(kUnderact + " identify" + kRobot + " --log " + j2_log() + " --figure " + dir +
                  "/spec.png");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("the base parameters against the spec (") != std::string::npos);
}

TEST_CASE("identify refuses a bad --figure or --truth with exit 2, writing nothing",
          "[cli][identify]") {
  const std::string dir = temp_dir() + "/bad";
  std::filesystem::create_directories(dir);
  const std::string base = kUnderact + " identify" + kRobot + " --log " + j2_log();
  auto r = run_command(base + " --figure " + dir + "/id.svg");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--figure: '" + dir + "/id.svg' is not a .png file") != std::string::npos);
  r = run_command(base + " --figure " + dir + "/none/id.png");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--figure: '" + dir + "/none/id.png': its folder '" + dir +
                   "/none' does not exist") != std::string::npos);
  r = run_command(base + " --figure " + dir + "/id.png --truth " + dir + "/missing.yaml");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--truth: " + dir + "/missing.yaml") != std::string::npos);
  const std::string arm3 = UNDERACT_SOURCE_DIR "/robots/arm3.yaml";
  r = run_command(base + " --figure " + dir + "/id.png --truth " + arm3);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--truth: '" + arm3 + "' is robot 'arm3' of joints") != std::string::npos);
  r = run_command(base + " --truth " + arm3);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--truth: " + arm3 + ": the reference of --figure's parameters") !=
        std::string::npos);
  CHECK(std::filesystem::is_empty(dir));
}

TEST_CASE("identify --figure without gnuplot: exit 1 before the work, saying so",
          "[cli][identify]") {
  const std::string dir = temp_dir();
  const auto r = run_command("PATH=" + dir + " " + kUnderact + " identify" + kRobot + " --log " +
                             j2_log() + " --figure " + dir + "/id.png");
  CHECK(r.exit_code == 1);
  CHECK(r.err ==
        "underact: failure: 'gnuplot' was not found on PATH: --figure needs gnuplot (Debian: "
        "apt-get install gnuplot-nox)\n");
  CHECK(r.out.empty());
  CHECK(std::filesystem::is_empty(dir));
}
