// `underact export SPEC --mjcf FILE`: the MJCF loads in MuJoCo, and MuJoCo's M (mj_fullM) and b
// (qfrc_bias) equal underact's at random states for uarm2, arm3, arms with the general
// geometry and the spatial iiwa7 and spatial4 (URDF); what maps to what (motors, damping,
// frictionloss, ranges, the tip site); the exit codes and nothing written on bad input.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "bench/peers/mujoco_chain.h"
#include "description/robot_description.h"
#include "description/robot_spec.h"
#include "description/units.h"
#include "runtime/model/numeric_model.h"
#include "tests/support/random_arm.h"
#include "tests/support/run_command.h"

using namespace underact;
using underact::testing::run_command;

namespace {

using underact::testing::kUnderact;

// Exports `spec_file` and loads the MJCF in MuJoCo; REQUIREs exit 0.
std::unique_ptr<peers::MujocoChain> exported(const std::string& spec_file, const std::string& dir) {
  const std::string mjcf = dir + "/arm.xml";
  const auto r = run_command(fmt::format("{} export {} --mjcf {}", kUnderact, spec_file, mjcf));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find(mjcf) != std::string::npos);
  CHECK(!std::filesystem::exists(mjcf + ".tmp"));
  return std::make_unique<peers::MujocoChain>(peers::load_mjcf_file(mjcf));
}

// A spec with every mapped key: friction, joint limits, torque limits, the general geometry.
const char* kMapped = R"(name: mapped
gravity: [1.2, -9.7]
joints:
  - name: shoulder
    actuated: true
    torque_limit: 7.5
    friction: {viscous: 0.05, coulomb: 0.15}
    limits_deg: [-90, 120]
    zero_offset_deg: 30
    link: {mass: 1.1, inertia: 0.03, length: [0.3, 0.05], com: [0.12, -0.02]}
  - name: elbow
    actuated: false
    axis: -1
    friction: {viscous: 0.002}
    link: {mass: 0.4, inertia: 0.02, length: 0.25, com: [0.1, 0.03]}
  - name: wrist
    actuated: true
    zero_offset_deg: -45
    link: {mass: 0.3, inertia: 0.01, length: [0.15, -0.02], com: 0.07}
)";

}  // namespace

TEST_CASE("the exported MJCF gives MuJoCo underact's M and b (planar and spatial arms)",
          "[cli][export][mujoco]") {
  const std::string dir = underact::testing::temp_dir();
  underact::testing::write_file(dir + "/mapped.yaml", kMapped);
  underact::testing::RandomArm rnd(61);
  for (const std::string& file :
       {std::string(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml"),
        std::string(UNDERACT_SOURCE_DIR "/robots/arm3.yaml"),
        std::string(UNDERACT_SOURCE_DIR "/tests/specs/tabag3.yaml"),
        std::string(UNDERACT_SOURCE_DIR "/tests/specs/tgeom4.yaml"), dir + "/mapped.yaml",
        std::string(UNDERACT_SOURCE_DIR "/robots/iiwa7.urdf"),
        std::string(UNDERACT_SOURCE_DIR "/robots/spatial4.urdf")}) {
    const auto spec = description::load_robot_description(file);
    const model::Params p = model::Params::from_spec(spec);
    const int n = spec.dof();
    const auto mj = exported(file, dir);
    REQUIRE(mj->model()->nv == n);
    model::NumericData d(n);
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd b(n), x(3);
    double worst_M = 0.0, worst_b = 0.0, worst_tip = 0.0;
    for (int k = 0; k < 50; ++k) {
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
      mj->evaluate(q, qd);
      mass_matrix(p, d, q, M);
      bias(p, d, q, qd, b);
      tip(p, d, q, x);
      const Eigen::MatrixXd Mmj = mj->mass_matrix();
      const Eigen::VectorXd bmj = mj->bias();
      worst_M = std::max(worst_M, (M - Mmj).cwiseAbs().maxCoeff() / Mmj.cwiseAbs().maxCoeff());
      worst_b =
          std::max(worst_b, (b - bmj).cwiseAbs().maxCoeff() / (1.0 + bmj.cwiseAbs().maxCoeff()));
      // The tip site is the tip of docs/spec.md: (x, y) in the plane z = 0, or a spatial
      // arm's (x, y, z).
      const int site = mj_name2id(mj->model(), mjOBJ_SITE, "tip");
      REQUIRE(site >= 0);
      const double* s = mj->data()->site_xpos + 3 * site;
      worst_tip = std::max({worst_tip, std::abs(s[0] - x[0]), std::abs(s[1] - x[1]),
                            std::abs(s[2] - (spec.spatial ? x[2] : 0.0))});
    }
    INFO(spec.name << ": max relative difference M " << worst_M << ", b " << worst_b << "; tip "
                   << worst_tip << " m");
    CHECK(worst_M <= 1e-10);
    CHECK(worst_b <= 1e-10);
    CHECK(worst_tip <= 1e-12);
  }
}

TEST_CASE("the export maps motors, friction, ranges and axes, passive joints have no motor",
          "[cli][export][mujoco]") {
  const std::string dir = underact::testing::temp_dir();
  underact::testing::write_file(dir + "/mapped.yaml", kMapped);
  const auto mj = exported(dir + "/mapped.yaml", dir);
  const mjModel* m = mj->model();
  REQUIRE(m->nu == 2);  // shoulder and wrist; the elbow is passive
  CHECK(m->actuator_trnid[0] == mj_name2id(m, mjOBJ_JOINT, "shoulder"));
  CHECK(m->actuator_trnid[2] == mj_name2id(m, mjOBJ_JOINT, "wrist"));
  CHECK(m->actuator_ctrllimited[0] == 1);
  CHECK(m->actuator_ctrlrange[0] == -7.5);
  CHECK(m->actuator_ctrlrange[1] == 7.5);
  CHECK(m->actuator_ctrllimited[1] == 0);  // no torque limit: unlimited
  CHECK(m->actuator_gear[0] == 1.0);
  CHECK(m->dof_damping[0] == 0.05);
  CHECK(m->dof_frictionloss[0] == 0.15);
  CHECK(m->dof_damping[1] == 0.002);
  CHECK(m->dof_frictionloss[1] == 0.0);
  CHECK(m->jnt_limited[0] == 1);
  CHECK(m->jnt_range[0] == Approx(-kPi / 2).margin(1e-15));
  CHECK(m->jnt_range[1] == Approx(120 * kRadPerDeg).margin(1e-15));
  CHECK(m->jnt_limited[1] == 0);
  CHECK(m->jnt_axis[3 * 1 + 2] == -1.0);  // the elbow's axis -1
  CHECK(m->jnt_axis[3 * 0 + 2] == 1.0);
  CHECK(m->opt.gravity[0] == 1.2);
  CHECK(m->opt.gravity[1] == -9.7);
  CHECK(m->opt.gravity[2] == 0.0);
  // The in-plane moments are the spec's inertia too (they never act).
  CHECK(m->body_inertia[3 * 1 + 0] == Approx(0.03).epsilon(1e-12));
  CHECK(m->body_inertia[3 * 1 + 2] == Approx(0.03).epsilon(1e-12));
}

TEST_CASE("export: exit 2 and nothing written on a bad spec or output path, --mjcf required",
          "[cli][export]") {
  const std::string dir = underact::testing::temp_dir();
  const std::string out = dir + "/arm.xml";
  const std::string bad = dir + "/bad.yaml";
  underact::testing::write_file(bad,
                                "name: bad\njoints:\n  - {name: q1, actuated: true, link: "
                                "{mass: -1, inertia: 1, length: 1, com: 0}}\n");
  auto r = run_command(fmt::format("{} export {} --mjcf {}", kUnderact, bad, out));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("bad.yaml:3:") != std::string::npos);
  CHECK(r.err.find("joints[0].link.mass: must be positive") != std::string::npos);
  CHECK(!std::filesystem::exists(out));
  const std::string uarm2 = UNDERACT_SOURCE_DIR "/robots/uarm2.yaml";
  r = run_command(
      fmt::format("{} export {} --mjcf {}/no/such/folder/arm.xml", kUnderact, uarm2, dir));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("underact: error: --mjcf:") == 0);
  CHECK(r.err.find("does not exist") != std::string::npos);
  r = run_command(fmt::format("{} export {} --mjcf {}", kUnderact, uarm2, dir));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("is a folder, not a file") != std::string::npos);
  r = run_command(fmt::format("{} export {}", kUnderact, uarm2));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--mjcf is required") != std::string::npos);
  r = run_command(fmt::format("{} export {}/missing.yaml --mjcf {}", kUnderact, dir, out));
  CHECK(r.exit_code == 2);
  CHECK(!std::filesystem::exists(out));
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path() != bad;
  CHECK(files == 0);  // nothing but the bad spec: no arm.xml, no arm.xml.tmp
}
