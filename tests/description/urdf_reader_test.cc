// The URDF reader as a whole: URDFs of the Table 1 arms give the YAML specs field by field; a
// URDF with rotated and offset frames gives its values in the spec's frames and the M and b
// MuJoCo computes from the same file; a robot's name becomes a C prefix; mutated URDFs load or
// fail with a SpecError. Each part's own cases are in urdf_<part>_test.cc.
#include "description/urdf_reader.h"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "description/robot_description.h"
#include "description/robot_spec.h"
#include "description/units.h"
#include "description/yaml_node.h"
#include "runtime/model/numeric_model.h"
#include "tests/description/urdf_test_support.h"
#include "tests/support/mutate.h"
#include "tests/support/run_command.h"

using underact::kPi;
using underact::description::load_robot_description;
using underact::description::load_robot_spec;
using underact::description::parse_robot_description;
using underact::description::parse_urdf;
using underact::description::RobotSpec;
using underact::description::SpecError;
using underact::testing::kUrdfDir;

namespace {

void require_same_spec(const RobotSpec& a, const RobotSpec& b) {
  REQUIRE(a.name == b.name);
  CHECK(a.gravity[0] == b.gravity[0]);
  CHECK(a.gravity[1] == b.gravity[1]);
  REQUIRE(a.dof() == b.dof());
  for (int i = 0; i < a.dof(); ++i) {
    INFO("joint " << i);
    const auto &x = a.joints[i], &y = b.joints[i];
    CHECK(x.name == y.name);
    CHECK(x.actuated == y.actuated);
    CHECK(x.axis == y.axis);
    CHECK(x.zero_offset == y.zero_offset);
    CHECK(x.limits.has_value() == y.limits.has_value());
    CHECK(x.torque_limit.has_value() == y.torque_limit.has_value());
    if (x.torque_limit && y.torque_limit) CHECK(*x.torque_limit == *y.torque_limit);
    CHECK(x.friction.viscous == y.friction.viscous);
    CHECK(x.friction.coulomb == y.friction.coulomb);
    CHECK(x.link.mass == y.link.mass);
    CHECK(x.link.inertia == y.link.inertia);
    CHECK(x.link.length == y.link.length);
    CHECK(x.link.length_across == y.link.length_across);
    CHECK(x.link.com == y.link.com);
    CHECK(x.link.com_across == y.link.com_across);
  }
  CHECK(a.controlled == b.controlled);
  CHECK(a.cartesian == b.cartesian);
  CHECK(a.has_general_geometry() == b.has_general_geometry());
}

/// M and b of a spec by the planar convention of docs/spec.md ("Frames"), written here from
/// the definitions (independent of the generator and of runtime/model): each link's COM
/// position and Jacobian, M = sum m Jc^T Jc + I Jw^T Jw, b = sum m Jc^T (Jc_dot qd - g).
void planar_dynamics(const RobotSpec& s, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                     Eigen::MatrixXd& M, Eigen::VectorXd& b) {
  const int n = s.dof();
  M.setZero(n, n);
  b.setZero(n);
  const Eigen::Vector2d g(s.gravity[0], s.gravity[1]);
  std::vector<double> theta(n), omega(n);
  std::vector<Eigen::Vector2d> joint(n);
  auto rot = [](double a, double x, double y) {
    return Eigen::Vector2d(std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y);
  };
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const auto& j = s.joints[i];
    theta[i] = (i ? theta[i - 1] : 0.0) + j.axis * q[i] + j.zero_offset;
    omega[i] = (i ? omega[i - 1] : 0.0) + j.axis * qd[i];
    joint[i] = p;
    p += rot(theta[i], j.link.length, j.link.length_across);
  }
  for (int i = 0; i < n; ++i) {
    const auto& l = s.joints[i].link;
    const Eigen::Vector2d c = joint[i] + rot(theta[i], l.com, l.com_across);
    Eigen::MatrixXd Jc = Eigen::MatrixXd::Zero(2, n);
    Eigen::RowVectorXd Jw = Eigen::RowVectorXd::Zero(n);
    for (int k = 0; k <= i; ++k) {
      const Eigen::Vector2d r = c - joint[k];
      Jc.col(k) = s.joints[k].axis * Eigen::Vector2d(-r.y(), r.x());
      Jw[k] = s.joints[k].axis;
    }
    // The COM's acceleration at zero joint accelerations: -omega_k^2 times each segment.
    Eigen::Vector2d acc = Eigen::Vector2d::Zero();
    for (int k = 0; k < i; ++k) acc -= omega[k] * omega[k] * (joint[k + 1] - joint[k]);
    acc -= omega[i] * omega[i] * (c - joint[i]);
    M += l.mass * Jc.transpose() * Jc + l.inertia * Jw.transpose() * Jw;
    b += l.mass * Jc.transpose() * (acc - g);
  }
}

struct Mujoco {
  explicit Mujoco(const std::string& path) {
    char error[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    INFO(error);
    REQUIRE(m);
    d = mj_makeData(m);
  }
  ~Mujoco() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  void evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::MatrixXd& M,
                Eigen::VectorXd& b) {
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = q[i];
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = qd[i];
    mj_forward(m, d);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(m->nv, m->nv);
    mj_fullM(m, full.data(), d->qM);
    M = full;
    b = Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, m->nv);
  }
  mjModel* m = nullptr;
  mjData* d = nullptr;
};

}  // namespace

TEST_CASE("the URDF of uarm2 gives robots/uarm2.yaml field by field", "[urdf]") {
  const RobotSpec yaml = load_robot_spec(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
  const RobotSpec urdf = load_robot_description(kUrdfDir + "uarm2.urdf");
  require_same_spec(urdf, yaml);
  CHECK(urdf.file == kUrdfDir + "uarm2.urdf");
  CHECK_FALSE(urdf.has_general_geometry());
}

TEST_CASE("the URDF of arm3 gives robots/arm3.yaml field by field", "[urdf]") {
  require_same_spec(load_robot_description(kUrdfDir + "arm3.urdf"),
                    load_robot_spec(UNDERACT_SOURCE_DIR "/robots/arm3.yaml"));
}

TEST_CASE("a URDF's rotated, offset frames: its values in the spec's frames", "[urdf]") {
  const RobotSpec s = load_robot_description(kUrdfDir + "tilted3.urdf");
  CHECK(s.name == "tilted_3r_arm");
  REQUIRE(s.dof() == 3);
  CHECK(s.joints[0].name == "shoulder");
  CHECK(s.joints[0].axis == 1);
  CHECK(s.joints[1].axis == -1);  // elbow's axis points along -y, the others along +y
  CHECK(s.joints[2].axis == 1);
  CHECK(s.joints[0].actuated);
  CHECK_FALSE(s.joints[1].actuated);  // no command interface in <ros2_control>
  CHECK(s.joints[2].actuated);
  // Both origins turn by their yaw about the link frames' z, which points along -n.
  CHECK(s.joints[1].zero_offset == Approx(-0.4).margin(1e-12));
  CHECK(s.joints[2].zero_offset == Approx(-0.3).margin(1e-12));
  REQUIRE(s.joints[0].limits);
  CHECK((*s.joints[0].limits)[0] == -2.0);
  CHECK((*s.joints[0].limits)[1] == 2.5);
  CHECK_FALSE(s.joints[1].limits);  // continuous
  CHECK(*s.joints[0].torque_limit == 12.0);
  CHECK_FALSE(s.joints[1].torque_limit);  // passive: its effort is not a torque limit
  CHECK(s.joints[0].friction.viscous == 0.1);
  CHECK(s.joints[0].friction.coulomb == 0.05);
  // Link 2 carries the motor: the masses add.
  CHECK(s.joints[1].link.mass == 1.0);
  // Seen from +y (joint 1's axis), up is +z and the base x axis the world's -x; link 1's x axis
  // is the mount's, pitched by 0.3 about y: at 0.3 + pi from the base x axis.
  CHECK(s.joints[0].zero_offset == Approx(0.3 - kPi).margin(1e-12));
  CHECK(s.gravity[0] == 0.0);
  CHECK(s.gravity[1] == -9.81);
  CHECK(s.has_general_geometry());
}

TEST_CASE("a URDF's rotated, offset frames give the M and b MuJoCo computes from the file",
          "[urdf][mujoco]") {
  // MuJoCo reads the URDF itself (its own parser, its own treatment of the fixed links and the
  // inertial frames); the spec's M and b come from the planar definitions above.
  const std::string path = kUrdfDir + "tilted3.urdf";
  const RobotSpec s = load_robot_description(path);
  Mujoco mj(path);
  REQUIRE(mj.m->nv == 3);
  std::mt19937 rng(111);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-4.0, 4.0);
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(3), qd(3);
    for (int i = 0; i < 3; ++i) q[i] = angle(rng), qd[i] = rate(rng);
    Eigen::MatrixXd M, Mm;
    Eigen::VectorXd b, bm;
    planar_dynamics(s, q, qd, M, b);
    mj.evaluate(q, qd, Mm, bm);
    INFO("q = " << q.transpose() << ", qd = " << qd.transpose() << "\nM =\n"
                << M << "\nMuJoCo's M =\n"
                << Mm << "\nb = " << b.transpose() << "\nMuJoCo's b = " << bm.transpose());
    INFO("M - MuJoCo's M =\n" << (M - Mm) << "\nb - MuJoCo's b = " << (b - bm).transpose());
    // MuJoCo diagonalises each full inertia tensor iteratively (mju_eig3) when it compiles the
    // model, which leaves the moments about 3e-11 kg m^2 (1e-10 of M) off; b, which holds no
    // moment of inertia in a planar arm, agrees to rounding.
    CHECK((M - Mm).cwiseAbs().maxCoeff() < 1e-9 * Mm.cwiseAbs().maxCoeff());
    CHECK((b - bm).cwiseAbs().maxCoeff() < 1e-12 * bm.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("the numeric model of a rotated, offset URDF gives MuJoCo's M and b", "[urdf]") {
  const std::string path = kUrdfDir + "tilted3.urdf";
  const underact::model::Params p =
      underact::model::Params::from_spec(load_robot_description(path));
  underact::model::NumericData d(3);
  Mujoco mj(path);
  std::mt19937 rng(112);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-4.0, 4.0);
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(3), qd(3), b(3), bm;
    for (int i = 0; i < 3; ++i) q[i] = angle(rng), qd[i] = rate(rng);
    Eigen::MatrixXd M(3, 3), Mm;
    underact::model::mass_matrix(p, d, q, M);
    underact::model::bias(p, d, q, qd, b);
    mj.evaluate(q, qd, Mm, bm);
    INFO("q = " << q.transpose() << ", qd = " << qd.transpose());
    CHECK((M - Mm).cwiseAbs().maxCoeff() < 1e-9 * Mm.cwiseAbs().maxCoeff());  // as above
    CHECK((b - bm).cwiseAbs().maxCoeff() < 1e-12 * bm.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("the URDFs of uarm2 and arm3 give MuJoCo's M and b by the planar definitions",
          "[urdf][mujoco]") {
  for (const char* name : {"uarm2.urdf", "arm3.urdf"}) {
    INFO(name);
    const RobotSpec s = load_robot_description(kUrdfDir + name);
    Mujoco mj(kUrdfDir + name);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int k = 0; k < 20; ++k) {
      Eigen::VectorXd q(s.dof()), qd(s.dof());
      for (int i = 0; i < s.dof(); ++i) q[i] = u(rng), qd[i] = u(rng);
      Eigen::MatrixXd M, Mm;
      Eigen::VectorXd b, bm;
      planar_dynamics(s, q, qd, M, b);
      mj.evaluate(q, qd, Mm, bm);
      CHECK((M - Mm).cwiseAbs().maxCoeff() < 1e-12);
      CHECK((b - bm).cwiseAbs().maxCoeff() < 1e-10);
    }
  }
}

TEST_CASE("a URDF's robot name becomes a C prefix", "[urdf]") {
  using underact::description::sanitise_spec_name;
  CHECK(sanitise_spec_name("UR5e") == "ur5e");
  CHECK(sanitise_spec_name("my-arm v2") == "my_arm_v2");
  CHECK(sanitise_spec_name("3dof") == "urdf_3dof");
  CHECK(sanitise_spec_name("") == "robot");
}

TEST_CASE("a URDF through load_robot_description: by extension, a file error names it", "[urdf]") {
  CHECK(underact::description::is_urdf_path("a/b.URDF"));
  CHECK(underact::description::is_urdf_path("b.xml"));
  CHECK_FALSE(underact::description::is_urdf_path("b.yaml"));
  CHECK_THROWS_WITH(load_robot_description("/nonexistent/arm.urdf"),
                    "/nonexistent/arm.urdf: error: cannot open file");
  // A YAML spec still reads as before.
  CHECK(parse_robot_description(
            underact::testing::read_file(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml"), "uarm2.yaml")
            .name == "uarm2");
}

TEST_CASE("mutated URDFs load or fail with a SpecError, 3000 cases", "[urdf][fuzz]") {
  const std::string seed = underact::testing::read_file(kUrdfDir + "tilted3.urdf");
  std::mt19937 rng(20261214);
  int loaded = 0, rejected = 0;
  for (int k = 0; k < 3000; ++k) {
    const std::string text = underact::testing::mutate(seed, rng, 3, " <>/=\"'0123456789.-e");
    try {
      const RobotSpec s = parse_urdf(text, "fuzz.urdf");
      REQUIRE(s.dof() >= 2);
      ++loaded;
    } catch (const SpecError& e) {
      REQUIRE(std::string(e.what()).rfind("fuzz.urdf:", 0) == 0);
      ++rejected;
    } catch (const std::exception& e) {
      FAIL("unexpected exception " << e.what() << " for:\n" << text);
    }
  }
  CHECK(loaded > 100);
  CHECK(rejected > 100);
}
