// The URDF reader: URDFs of the Table 1 arms give the YAML specs field by field; a URDF with
// rotated and offset frames gives the M and b MuJoCo computes from the same file; an overlay
// sets the choices a URDF does not hold; every bad input is a SpecError at its element.
#include "description/urdf_reader.h"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include "description/robot_description.h"
#include "description/robot_spec.h"
#include "description/units.h"
#include "description/yaml_node.h"
#include "runtime/model/numeric_model.h"
#include "tests/support/mutate.h"
#include "tests/support/run_command.h"

using underact::kPi;
using underact::description::load_robot_description;
using underact::description::load_robot_spec;
using underact::description::parse_robot_description;
using underact::description::parse_urdf;
using underact::description::RobotSpec;
using underact::description::SpecError;

namespace {

const std::string kUrdfDir = UNDERACT_SOURCE_DIR "/tests/urdf/";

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

std::string error_of(const std::string& xml, const std::string& file = "arm.urdf") {
  try {
    parse_urdf(xml, file);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "(no error)";
}

// A two-link arm about z (a horizontal arm) to break in the bad-input cases.
const std::string kTwoLink = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base"/>
  <joint name="j1" type="continuous">
    <parent link="base"/>
    <child link="l1"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="l1">
    <inertial><mass value="1"/><origin xyz="0.1 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j2" type="continuous">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0.2 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="l2">
    <inertial><mass value="1"/><origin xyz="0.1 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="l2"/>
    <child link="tip"/>
    <origin xyz="0.2 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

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
  const underact::Params p = underact::Params::from_spec(load_robot_description(path));
  underact::NumericData d(3);
  Mujoco mj(path);
  std::mt19937 rng(112);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-4.0, 4.0);
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(3), qd(3), b(3), bm;
    for (int i = 0; i < 3; ++i) q[i] = angle(rng), qd[i] = rate(rng);
    Eigen::MatrixXd M(3, 3), Mm;
    underact::mass_matrix(p, d, q, M);
    underact::bias(p, d, q, qd, b);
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

TEST_CASE("an overlay sets the name, gravity, passive joints, tip and control of a URDF",
          "[urdf]") {
  const auto dir = underact::testing::temp_dir();
  const std::string overlay = dir + "/arm.yaml";
  underact::testing::write_file(overlay, "urdf: " + kUrdfDir + R"(arm3.urdf
name: lab_arm
gravity: [0, 0, -1.62]
passive: [q2]
tip: {link: link3, xyz: [0.2, 0.0, 0.01]}
control:
  controlled: [q3, q2]
  cartesian: [y, x]
)");
  const RobotSpec s = load_robot_description(overlay);
  CHECK(s.name == "lab_arm");
  CHECK(s.file == overlay);
  CHECK(s.gravity[1] == -1.62);
  CHECK(s.joints[0].actuated);
  CHECK_FALSE(s.joints[1].actuated);
  CHECK(s.joints[2].actuated);
  CHECK(s.joints[2].link.length == 0.2);
  CHECK(s.controlled == std::vector<int>{2, 1});
  CHECK(s.cartesian == std::vector<int>{1, 0});

  // Its own mistakes name the overlay's lines; the URDF's, the URDF's.
  underact::testing::write_file(overlay, "urdf: " + kUrdfDir + "arm3.urdf\npassive: [q9]\n");
  CHECK_THROWS_WITH(load_robot_description(overlay),
                    overlay +
                        ":2:11: error: passive[0]: 'q9' is not a revolute or continuous "
                        "joint of the chain");
  underact::testing::write_file(overlay, "urdf: " + kUrdfDir + "arm3.urdf\ntip: base_link\n");
  CHECK_THROWS_WITH(load_robot_description(overlay),
                    Catch::Contains(overlay + ":2:6: error: tip: 'base_link' is not link 'link3'"));
  underact::testing::write_file(overlay, "urdf: missing.urdf\n");
  CHECK_THROWS_WITH(load_robot_description(overlay),
                    Catch::StartsWith(overlay + ":1:7: error: urdf: cannot read the URDF"));
  underact::testing::write_file(overlay, "urdf: " + kUrdfDir + "arm3.urdf\nmass: 3\n");
  CHECK_THROWS_WITH(load_robot_description(overlay), Catch::Contains("mass"));
  underact::testing::write_file(overlay, "urdf: " + kUrdfDir + "arm3.urdf\npassive: [q1, q2]\n");
  CHECK_THROWS_WITH(load_robot_description(overlay), Catch::Contains("r >= p"));
}

TEST_CASE("a URDF's robot name becomes a C prefix", "[urdf]") {
  using underact::description::sanitise_spec_name;
  CHECK(sanitise_spec_name("UR5e") == "ur5e");
  CHECK(sanitise_spec_name("my-arm v2") == "my_arm_v2");
  CHECK(sanitise_spec_name("3dof") == "urdf_3dof");
  CHECK(sanitise_spec_name("") == "robot");
}

TEST_CASE("a horizontal arm: no gravity in its plane, the base frame the world's x and y",
          "[urdf]") {
  RobotSpec s = parse_urdf(kTwoLink, "a.urdf");
  CHECK(s.gravity == std::array<double, 2>{0.0, 0.0});
  CHECK(s.joints[0].zero_offset == 0.0);
  CHECK(s.joints[1].link.length == 0.2);
  // Joint 1's origin turned by 0.5 about z: link 1 starts at 0.5 rad from the base x axis.
  s = parse_urdf(replaced(kTwoLink, "<axis xyz=\"0 0 1\"/>\n  </joint>\n  <link name=\"l1\">",
                          "<origin rpy=\"0 0 0.5\"/><axis xyz=\"0 0 1\"/>\n  </joint>\n  <link "
                          "name=\"l1\">"),
                 "a.urdf");
  CHECK(s.joints[0].zero_offset == Approx(0.5).margin(1e-15));
  CHECK(s.joints[1].zero_offset == 0.0);
  // Two childless links fixed to the last one: which is the tip must be said.
  const std::string two_tips = replaced(kTwoLink, "</robot>", R"(
  <joint name="cam_joint" type="fixed"><parent link="l2"/><child link="camera"/></joint>
  <link name="camera"/>
</robot>)");
  CHECK_THAT(error_of(two_tips),
             Catch::StartsWith("arm.urdf:19:3: error: which is the tip? links 'tip', 'camera' are "
                               "all fixed to link 'l2' (the last moving link); name one with "
                               "`tip:` in an overlay"));
}

TEST_CASE("actuation: <ros2_control> over <transmission>, all actuated without either", "[urdf]") {
  CHECK(parse_urdf(kTwoLink, "a.urdf").passive_count() == 0);
  const std::string transmission = replaced(kTwoLink, "</robot>", R"(
  <transmission name="t"><joint name="j2"/><actuator name="m"/></transmission>
</robot>)");
  RobotSpec s = parse_urdf(transmission, "a.urdf");
  CHECK_FALSE(s.joints[0].actuated);
  CHECK(s.joints[1].actuated);
  const std::string both = replaced(transmission, "</robot>", R"(
  <ros2_control name="c"><joint name="j1"><command_interface name="effort"/></joint>
    <joint name="j2"><state_interface name="position"/></joint></ros2_control>
</robot>)");
  s = parse_urdf(both, "a.urdf");
  CHECK(s.joints[0].actuated);
  CHECK_FALSE(s.joints[1].actuated);
  CHECK(error_of(replaced(both, "<command_interface name=\"effort\"/>", "")) ==
        "arm.urdf:2:1: error: fewer actuated than passive joints (r = 0, p = 2): r >= p is needed "
        "to control the passive joints (Arai and Tachi, 1991) (passive: the joints without a "
        "<command_interface> in <ros2_control>; an overlay's passive: sets them)");
  CHECK(error_of(replaced(both, "<joint name=\"j2\"><state", "<joint name=\"jx\"><state")) ==
        "arm.urdf:33:5: error: <ros2_control> <joint name=\"jx\">: not a joint of this URDF");
}

TEST_CASE("bad URDFs: an error at the element, with its line", "[urdf]") {
  // Malformed XML: TinyXML's line and column.
  CHECK_THAT(error_of(replaced(kTwoLink, "<link name=\"l1\">", "<link name=\"l1\"")),
             Catch::Equals("arm.urdf:10:5: error: malformed XML: Error reading Attributes."));
  CHECK_THAT(error_of(""), Catch::StartsWith("arm.urdf:1:1: error: malformed XML"));
  CHECK(error_of("<robott name=\"x\"/>") ==
        "arm.urdf:1:1: error: the root element is <robott>; a URDF's is <robot>");
  // Joint types.
  CHECK_THAT(error_of(replaced(kTwoLink, R"(name="j2" type="continuous")",
                               R"(name="j2" type="prismatic")")),
             Catch::StartsWith("arm.urdf:13:3: error: joint 'j2' is prismatic: underact models "
                               "revolute and continuous joints only"));
  CHECK_THAT(error_of(replaced(kTwoLink, R"(name="j1" type="continuous")",
                               R"(name="j1" type="floating")")),
             Catch::StartsWith("arm.urdf:4:3: error: joint 'j1' is floating"));
  CHECK_THAT(
      error_of(replaced(kTwoLink, R"(name="j1" type="continuous")", R"(name="j1" type="planar")")),
      Catch::StartsWith("arm.urdf:4:3: error: joint 'j1' is planar"));
  CHECK(error_of(replaced(kTwoLink, "<origin xyz=\"0.2 0 0\"/>\n    <axis",
                          "<mimic joint=\"j1\"/><origin xyz=\"0.2 0 0\"/>\n    <axis")) ==
        "arm.urdf:16:5: error: joint 'j2' mimics joint 'j1': underact models joints that move "
        "independently (make it fixed, or drop the <mimic>)");
  // Axes that are not parallel; reversed ones are.
  CHECK_THAT(error_of(replaced(kTwoLink, "<origin xyz=\"0.2 0 0\"/>\n    <axis xyz=\"0 0 1\"/>",
                               "<origin xyz=\"0.2 0 0\"/>\n    <axis xyz=\"0 0.01 1\"/>")),
             Catch::StartsWith("arm.urdf:17:5: error: joint 'j2' turns about (0, 0.0099995, "
                               "0.99995) in the root frame, 0.573 degrees from joint 'j1''s"));
  CHECK(parse_urdf(replaced(kTwoLink, "<origin xyz=\"0.2 0 0\"/>\n    <axis xyz=\"0 0 1\"/>",
                            "<origin xyz=\"0.2 0 0\"/>\n    <axis xyz=\"0 0 -2\"/>"),
                   "a.urdf")
            .joints[1]
            .axis == -1);
  // A branch, a loop, two roots, a link hanging from nothing.
  const std::string branch = replaced(kTwoLink, "</robot>", R"(
  <joint name="j3" type="continuous"><parent link="l1"/><child link="l3"/><axis xyz="0 0 1"/></joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
</robot>)");
  CHECK_THAT(error_of(branch),
             Catch::StartsWith("arm.urdf:30:3: error: a branch: joints 'j2' (line 13, from link "
                               "'l1') and 'j3' (from link 'l1') both move links of one body"));
  const std::string loop = replaced(kTwoLink, "</robot>", R"(
  <joint name="back" type="fixed"><parent link="tip"/><child link="l1"/></joint>
</robot>)");
  CHECK_THAT(error_of(loop), Catch::StartsWith("arm.urdf:30:3: error: link 'l1' is the child of "
                                               "joint 'j1' (line 4) and of joint 'back': a "
                                               "kinematic loop"));
  const std::string two_roots =
      replaced(kTwoLink, "</robot>", "  <link name=\"spare\"/>\n</robot>");
  CHECK(error_of(two_roots) ==
        "arm.urdf:29:3: error: more than one root link: 'base' (line 3) and 'spare' are no "
        "joint's child; a URDF is one tree");
  const std::string cycle = replaced(kTwoLink, "</robot>", R"(
  <link name="a"/><link name="b"/>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>
</robot>)");
  CHECK_THAT(error_of(cycle), Catch::StartsWith("arm.urdf:30:3: error: link 'a' does not hang "
                                                "from the root 'base': its joints form a "
                                                "kinematic loop"));
  CHECK_THAT(error_of(replaced(kTwoLink, "<child link=\"l2\"/>", "<child link=\"l9\"/>")),
             Catch::StartsWith("arm.urdf:15:5: error: joint 'j2' names link 'l9', which is not "
                               "defined"));
  // Links without mass.
  const std::string no_inertial = replaced(kTwoLink, R"(<link name="l2">
    <inertial><mass value="1"/><origin xyz="0.1 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>)",
                                           "<link name=\"l2\"/>");
  CHECK_THAT(error_of(no_inertial), Catch::StartsWith("arm.urdf:19:3: error: link 'l2' (moved by "
                                                      "joint 'j2') has no <inertial>"));
  const std::string mesh_only = replaced(
      no_inertial, "<link name=\"l2\"/>",
      "<link name=\"l2\"><visual><geometry><mesh filename=\"l2.stl\"/></geometry></visual></link>");
  CHECK_THAT(error_of(mesh_only),
             Catch::StartsWith("arm.urdf:19:3: error: link 'l2' has geometry (<visual> or "
                               "<collision>) but no <inertial>: a mesh-only link"));
  CHECK_THAT(
      error_of(replaced(kTwoLink,
                        "<mass value=\"1\"/><origin xyz=\"0.1 0 0\"/>\n      "
                        "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" "
                        "iyz=\"0\" izz=\"0.01\"/></inertial>\n  </link>\n  "
                        "<joint name=\"tip_joint\"",
                        "<mass value=\"0\"/><origin xyz=\"0.1 0 0\"/>\n      <inertia "
                        "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" "
                        "izz=\"0.01\"/></inertial>\n  </link>\n  <joint name=\"tip_joint\"")),
      Catch::StartsWith("arm.urdf:20:15: error: link 'l2' <mass>: must be positive"));
  // No tip, a revolute joint without stops, coaxial joints.
  CHECK_THAT(error_of(replaced(kTwoLink, "<joint name=\"tip_joint\"",
                               "<joint name=\"tip_joint\" "
                               "type=\"fixed\"><parent "
                               "link=\"l2\"/><child "
                               "link=\"tip\"/></joint><x")),
             Catch::Contains("malformed XML"));
  const std::string no_tip =
      replaced(replaced(kTwoLink, "<link name=\"tip\"/>\n", ""),
               "<joint name=\"tip_joint\" type=\"fixed\">\n    <parent link=\"l2\"/>\n    <child "
               "link=\"tip\"/>\n    <origin xyz=\"0.2 0 0\"/>\n  </joint>\n",
               "");
  CHECK_THAT(error_of(no_tip), Catch::StartsWith("arm.urdf:19:3: error: no tip: link 'l2' (the "
                                                 "last moving link) has no link fixed to it"));
  CHECK_THAT(
      error_of(
          replaced(kTwoLink, R"(name="j1" type="continuous")", R"(name="j1" type="revolute")")),
      Catch::Equals("arm.urdf:4:3: error: joint 'j1' is revolute but has no <limit lower "
                    "upper effort velocity> (a joint without stops is type=\"continuous\")"));
  CHECK_THAT(error_of(replaced(kTwoLink, "<origin xyz=\"0.2 0 0\"/>\n    <axis",
                               "<origin xyz=\"0 0 0.3\"/>\n    <axis")),
             Catch::StartsWith("arm.urdf:13:3: error: joint 'j2' lies on joint 'j1''s axis"));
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

TEST_CASE("a UTF-8 lead byte at the end of the text is malformed XML, read within the buffer",
          "[urdf][errors]") {
  // TinyXML 2.6 steps a multi-byte character's length from its lead byte, past the text's NUL
  // (a heap-buffer-overflow under ASan before the reader padded the text); found by fuzz_urdf.
  std::ifstream in(kUrdfDir + "regressions/tinyxml-utf8-lead-byte-at-end.urdf", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(text.size() > 2000);
  CHECK_THAT(error_of(text), Catch::Matchers::StartsWith("arm.urdf:1:1: error: malformed XML"));
  for (const char* text : {"<robot name=\"x\"><link\xc8", "<robot name=\"x\"><l\xe2\x82",
                           "<robot name=\"x\"><\xf0\x9f\x98", "<robot name=\"x\xf0"})
    CHECK_THAT(error_of(text), Catch::Matchers::Contains("malformed XML"));
}
