// The paper's claims, judged on hand-built reproductions (no run): each claim holds on numbers
// that meet it and fails on numbers that do not, and says what it was judged on.
#include "runtime/report/claims.h"

#include <catch2/catch.hpp>
#include <limits>
#include <string>
#include <vector>

using namespace underact;
using report::Claim;
using report::Reproduction;

namespace {

/// Every run of reproduction_runs(), with numbers that meet every claim: the VSC runs braked
/// and settled, J1-PID converged and J2-PID not, the Cartesian PIDs 5 times the VSC's error.
Reproduction meeting_every_claim() {
  Reproduction rep;
  for (const std::string& name : report::reproduction_runs()) {
    report::ReproducedRun r;
    r.scenario.name = name;
    sim::RunSummary& s = r.summary;
    const bool pid = name.find("-PID") != std::string::npos;
    s.converged = name != "J2-PID";
    s.brake_times_s = {name == "J2-PID" ? std::numeric_limits<double>::quiet_NaN() : 1.39};
    s.final_error_deg = Eigen::Vector2d(0.01, name == "J2-PID" ? 2.5 : -0.005);
    s.max_task_error_m = pid ? 0.02 : 0.004;
    s.max_abs_torque = Eigen::VectorXd::Constant(1, 2.0);
    s.gain_scale = pid ? 3.0 : std::numeric_limits<double>::quiet_NaN();
    s.duration_s = 3.0;
    rep.runs.push_back(std::move(r));
  }
  report::PidSweepPoint j1{"J1-PID", 4.0, 2.0, {}}, j2{"J2-PID", 4.0, 2.0, {}};
  j1.summary.converged = true;
  rep.pid_sweep = {j1, j2};
  return rep;
}

const Claim& claim(const std::vector<Claim>& claims, const std::string& key) {
  for (const Claim& c : claims)
    if (c.key == key) return c;
  FAIL("no claim " << key);
  return claims.front();
}

sim::RunSummary& summary(Reproduction& rep, const std::string& name) {
  for (report::ReproducedRun& r : rep.runs)
    if (r.scenario.name == name) return r.summary;
  FAIL("no run " << name);
  return rep.runs.front().summary;
}

}  // namespace

TEST_CASE("the claims hold on numbers that meet them, with what they were judged on",
          "[report][claims]") {
  const Reproduction rep = meeting_every_claim();
  CHECK(report::pid_error_ratio(rep, "C1") == Approx(5.0));
  const std::vector<Claim> claims = report::check_claims(rep);
  CHECK(claims.size() == 6);
  for (const Claim& c : claims) {
    INFO(c.key << ": " << c.measured);
    CHECK(c.holds);
    CHECK_FALSE(c.text.empty());
  }
  CHECK(claim(claims, "vsc_joint_converges").measured.find("J2: braked at 1.390 s") !=
        std::string::npos);
  CHECK(claim(claims, "pid_j2_fails").measured.find("never braked, |q~2| = 2.500°") !=
        std::string::npos);
  CHECK(claim(claims, "pid_same_saturation").measured ==
        "converged: J1-PID at λ = 4; J2-PID at λ = none");
  CHECK(claim(claims, "pid_error_ratio").measured.find("C2: PID/VSC = 5.00 (λ = 3)") !=
        std::string::npos);
}

TEST_CASE("each claim fails on numbers that do not meet it", "[report][claims]") {
  Reproduction rep = meeting_every_claim();
  summary(rep, "J3").final_error_deg[1] = report::kNegligibleErrorDeg;  // not below the bound
  summary(rep, "J1-PID").converged = false;
  summary(rep, "J2-PID").brake_times_s[0] = 2.0;  // the passive joint reached its set-point
  rep.pid_sweep[1].summary.converged = true;      // J2-PID converged under the same saturation
  summary(rep, "C2").max_task_error_m = report::kTrackingBoundM;
  summary(rep, "C1-PID").max_task_error_m = 0.002;  // below 3 times the VSC's 0.004
  const std::vector<Claim> claims = report::check_claims(rep);
  for (const Claim& c : claims) {
    INFO(c.key << ": " << c.measured);
    CHECK_FALSE(c.holds);
  }
  CHECK(claims.size() == 6);
}
