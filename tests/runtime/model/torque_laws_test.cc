// The numeric torque laws (20), (21), (12) by their defining properties, through ArmModel.
#include "runtime/model/torque_laws.h"

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

#include "runtime/model/arm_model.h"
#include "tests/support/random_arm.h"
#include "tests/support/random_spatial_arm.h"
#include "tests/support/random_spec.h"

using namespace underact;
using underact::testing::RandomArm;

namespace {

// Full joint torque from the r actuated ones (zero at the passive joints, eq. 2).
Eigen::VectorXd embed(const model::Partition& part, const Eigen::VectorXd& tau_a) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(part.n);
  for (int i = 0; i < part.r(); ++i) tau[part.actuated[i]] = tau_a[i];
  return tau;
}

Eigen::VectorXd qdd_of(model::ArmModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                       const Eigen::VectorXd& tau) {
  const int n = m.dof();
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd b(n);
  m.mass_matrix(q, M);
  m.bias(q, qd, b);
  return M.llt().solve(tau - b);
}

/// eq. (12) on a spatial arm at a random state: J qdd + Jdot qd has the asked xa_dd in the rows
/// x_a (positions, or the angular rows 3..5 for roll, pitch, yaw). 0 where the law is singular.
int spatial_law_holds(const description::RobotSpec& s, RandomArm& rnd) {
  const int n = s.dof(), r = s.actuated_count();
  auto m = model::make_numeric_model(s, rnd.params(s));
  const model::Partition& part = m->partition();
  const Eigen::VectorXd q = underact::testing::random_positions(rnd, s), qd = rnd.velocities(n),
                        xa_dd = rnd.vector(r, 5);
  Eigen::VectorXd tau_a(r);
  if (m->cartesian_torque(q, qd, xa_dd, tau_a) != model::kTorqueOk) return 0;
  const Eigen::VectorXd qdd = qdd_of(*m, q, qd, embed(part, tau_a));
  Eigen::MatrixXd J(6, n);
  Eigen::VectorXd a(6);
  m->jacobian(q, J);
  m->jacobian_dot_qd(q, qd, a);
  const Eigen::VectorXd xdd = J * qdd + a;
  for (int i = 0; i < r; ++i)
    CHECK(xdd[part.cartesian[i]] ==
          Approx(xa_dd[i]).margin(1e-6 * (1 + tau_a.cwiseAbs().maxCoeff())));
  return 1;
}

}  // namespace

TEST_CASE("eq. (20) yields the asked qc_dd in the forward dynamics", "[model][laws]") {
  RandomArm rnd(21);
  int checked = 0;
  for (int n = 2; n <= 7; ++n)
    for (int k = 0; k < 30; ++k) {
      const description::RobotSpec s = underact::testing::random_spec(rnd, n);
      auto m = model::make_numeric_model(s, rnd.params(n));
      const model::Partition& part = m->partition();
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n),
                            qc_dd = rnd.vector(part.r(), 5);
      Eigen::VectorXd tau_a(part.r());
      REQUIRE(m->joint_torque(q, qd, qc_dd, tau_a) == model::kTorqueOk);
      const Eigen::VectorXd qdd = qdd_of(*m, q, qd, embed(part, tau_a));
      for (int i = 0; i < part.r(); ++i)
        CHECK(qdd[part.controlled[i]] == Approx(qc_dd[i]).margin(1e-8));
      ++checked;
    }
  CHECK(checked == 180);
}

TEST_CASE("eq. (21) yields the asked qa_dd with the passive joints locked", "[model][laws]") {
  RandomArm rnd(22);
  for (int n = 2; n <= 7; ++n)
    for (int k = 0; k < 30; ++k) {
      const description::RobotSpec s = underact::testing::random_spec(rnd, n);
      auto m = model::make_numeric_model(s, rnd.params(n));
      const model::Partition& part = m->partition();
      const int r = part.r();
      Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n), qa_dd = rnd.vector(r, 5);
      Eigen::VectorXd tau_a(r);
      REQUIRE(m->braked_torque(q, qd, qa_dd, tau_a) == model::kTorqueOk);
      // Locked: passive velocities zero, and the reduced dynamics M_aa qa_dd + b_a = tau_a.
      for (int j : part.passive) qd[j] = 0.0;
      Eigen::MatrixXd M(n, n), Maa(r, r);
      Eigen::VectorXd b(n), ba(r);
      m->mass_matrix(q, M);
      m->bias(q, qd, b);
      for (int i = 0; i < r; ++i) {
        ba[i] = b[part.actuated[i]];
        for (int j = 0; j < r; ++j) Maa(i, j) = M(part.actuated[i], part.actuated[j]);
      }
      const Eigen::VectorXd got = Maa.llt().solve(tau_a - ba);
      CHECK((got - qa_dd).cwiseAbs().maxCoeff() < 1e-8);
    }
}

TEST_CASE("eq. (12) yields the asked xa_dd", "[model][laws]") {
  RandomArm rnd(23);
  int checked = 0;
  for (int n = 2; n <= 3; ++n)
    for (int k = 0; k < 100; ++k) {
      const description::RobotSpec s = underact::testing::random_spec(rnd, n);
      auto m = model::make_numeric_model(s, rnd.params(n));
      const model::Partition& part = m->partition();
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n),
                            xa_dd = rnd.vector(part.r(), 5);
      Eigen::VectorXd tau_a(part.r());
      if (m->cartesian_torque(q, qd, xa_dd, tau_a) != model::kTorqueOk) continue;
      const Eigen::VectorXd qdd = qdd_of(*m, q, qd, embed(part, tau_a));
      Eigen::MatrixXd J(3, n);
      Eigen::VectorXd a(3);
      m->jacobian(q, J);
      m->jacobian_dot_qd(q, qd, a);
      const Eigen::VectorXd xdd = J * qdd + a;
      for (int i = 0; i < part.r(); ++i)
        CHECK(xdd[part.cartesian[i]] ==
              Approx(xa_dd[i]).margin(1e-6 * (1 + tau_a.cwiseAbs().maxCoeff())));
      ++checked;
    }
  CHECK(checked > 190);
}

TEST_CASE("eq. (12) on spatial arms yields the asked xa_dd, n = 2..6", "[model][laws][spatial]") {
  RandomArm rnd(24);
  int checked = 0;
  for (int n = 2; n <= 6; ++n)
    for (int k = 0; k < 20; ++k) {
      description::RobotSpec s = underact::testing::random_spatial_arm(rnd, n);
      // r = min(n - 1, 3) actuated joints at random places (r >= p), x_a r of (x, y, z).
      const int r = std::min(n - 1, 3);
      for (auto& j : s.joints) j.actuated = false;
      for (int c = 0; c < r;) {
        const int i = rnd.integer(0, n - 1);
        if (!s.joints[i].actuated) s.joints[i].actuated = true, ++c;
      }
      s.controlled = s.actuated_joints();
      std::vector<int> coords = {0, 1, 2};
      for (int i = 2; i > 0; --i) std::swap(coords[i], coords[rnd.integer(0, i)]);
      s.cartesian.assign(coords.begin(), coords.begin() + r);
      INFO("n = " << n << ", arm " << k);
      checked += spatial_law_holds(s, rnd);
    }
  CHECK(checked > 95);
}

TEST_CASE("eq. (12) on spatial arms with the tip's orientation in x_a, n = 4..7",
          "[model][laws][spatial]") {
  // x_a = roll, pitch, yaw (the angular rows of J) and n - 4 of x, y, z: r = n - 1.
  RandomArm rnd(26);
  int checked = 0;
  for (int n = 4; n <= 7; ++n)
    for (int k = 0; k < 20; ++k) {
      description::RobotSpec s = underact::testing::random_spatial_arm(rnd, n);
      s.controlled = s.actuated_joints();
      s.cartesian = {3, 4, 5};
      for (int c = 0; c < n - 4; ++c) s.cartesian.push_back(c);
      const int r = n - 1;
      INFO("n = " << n << ", arm " << k);
      REQUIRE(s.actuated_count() == r);
      checked += spatial_law_holds(s, rnd);
    }
  CHECK(checked > 60);  // 66 of 80: the rest singular (random axes rarely span the rotations)
}

TEST_CASE("eq. (12) in joint space gives the torque of the K = J^-1 form of a planar arm",
          "[model][laws][spatial]") {
  // The paper's form (8)-(12) on a planar arm, and the joint-space form on the same arm written
  // as a spatial one (x_a among x, y: phi is no spatial coordinate).
  RandomArm rnd(25);
  int checked = 0;
  for (int n = 2; n <= 3; ++n)
    for (int k = 0; k < 40; ++k) {
      description::RobotSpec planar = underact::testing::random_spec(rnd, n);
      planar.cartesian = {rnd.integer(0, 1)};
      if (planar.actuated_count() == 2) planar.cartesian = {1, 0};
      if (planar.actuated_count() == 3) continue;
      const model::Params pp = rnd.general_params(n);
      for (int i = 0; i < n; ++i) planar.joints[i].axis = pp.axis[i] > 0 ? 1 : -1;
      description::RobotSpec spatial = underact::testing::planar_as_spatial(pp);
      for (int i = 0; i < n; ++i) spatial.joints[i].actuated = planar.joints[i].actuated;
      spatial.controlled = planar.controlled;
      spatial.cartesian = planar.cartesian;
      auto mp = model::make_numeric_model(planar, pp);
      auto ms = model::make_numeric_model(spatial, model::Params::from_spec(spatial));
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n),
                            xa_dd = rnd.vector(planar.actuated_count(), 5);
      Eigen::VectorXd tp(xa_dd.size()), ts(xa_dd.size());
      if (mp->cartesian_torque(q, qd, xa_dd, tp) != model::kTorqueOk) continue;
      REQUIRE(ms->cartesian_torque(q, qd, xa_dd, ts) == model::kTorqueOk);
      INFO("n = " << n << ", arm " << k);
      CHECK((tp - ts).cwiseAbs().maxCoeff() <= 1e-9 * (1 + tp.cwiseAbs().maxCoeff()));
      ++checked;
    }
  CHECK(checked > 40);
}

TEST_CASE("singular matrices give status 1 and zero torque, never Inf or NaN", "[model][laws]") {
  // Two links with M_21 = m2 (lc2^2 + l1 lc2 cos q2) + I2 = 0 at cos q2 = -0.7: M_pd = 0.
  description::RobotSpec s = description::parse_robot_spec(R"(name: two
joints:
  - {name: a, actuated: false, link: {mass: 1, inertia: 0.1, length: 1, com: 0.5}}
  - {name: b, actuated: true, link: {mass: 1, inertia: 0.1, length: 1, com: 0.5}}
)",
                                                           "two.yaml");
  auto m = model::make_numeric_model(s, model::Params::from_spec(s));
  Eigen::VectorXd tau_a = Eigen::VectorXd::Constant(1, 42.0);
  const Eigen::Vector2d q(0.3, std::acos(-0.7)), qd(0.5, -1.0);
  CHECK(m->joint_torque(q, qd, Eigen::VectorXd::Constant(1, 1.0), tau_a) == model::kTorqueSingular);
  CHECK(tau_a[0] == 0.0);
  // A straight arm (q2 = 0) has a singular Jacobian.
  tau_a[0] = 42.0;
  CHECK(m->cartesian_torque(Eigen::Vector2d(0.3, 0.0), qd, Eigen::VectorXd::Constant(1, 1.0),
                            tau_a) == model::kTorqueSingular);
  CHECK(tau_a[0] == 0.0);
}
