// The numeric reference model: against the closed-form two-link arm, against itself
// (CRBA vs Newton–Euler), by the structural properties of Lagrangian dynamics, and the drawn
// points (joint_positions).
#include "runtime/model/numeric_model.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "tests/support/random_arm.h"

using namespace underact;
using underact::testing::RandomArm;

namespace {

// The two-link arm by hand (q2 relative to link 1), e.g. Spong's textbook form.
struct TwoLink {
  Eigen::Matrix2d M;
  Eigen::Vector2d b;
};
TwoLink closed_form(const model::Params& p, const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
  const double m1 = p.mass[0], m2 = p.mass[1], I1 = p.inertia[0], I2 = p.inertia[1];
  const double l1 = p.length[0], lc1 = p.com[0], lc2 = p.com[1];
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  TwoLink r;
  r.M(0, 0) = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + I1 + I2;
  r.M(0, 1) = r.M(1, 0) = m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2;
  r.M(1, 1) = m2 * lc2 * lc2 + I2;
  const double h = -m2 * l1 * lc2 * s2;
  // Gravity: G = dV/dq with V = -sum m_i g . c_i.
  const double t1 = q[0], t12 = q[0] + q[1];
  const Eigen::Vector2d d1(-std::sin(t1), std::cos(t1)), d12(-std::sin(t12), std::cos(t12));
  const double G1 = -p.gravity.dot(m1 * lc1 * d1 + m2 * (l1 * d1 + lc2 * d12));
  const double G2 = -p.gravity.dot(m2 * lc2 * d12);
  r.b[0] = h * qd[1] * qd[1] + 2 * h * qd[0] * qd[1] + G1;
  r.b[1] = -h * qd[0] * qd[0] + G2;
  return r;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("two-link M and b match the closed form at 200 random states and parameter sets",
          "[model]") {
  RandomArm rnd(1);
  model::NumericData d(2);
  Eigen::MatrixXd M(2, 2);
  Eigen::VectorXd b(2);
  for (int k = 0; k < 200; ++k) {
    const model::Params p = rnd.params(2);
    const Eigen::VectorXd q = rnd.angles(2), qd = rnd.velocities(2);
    mass_matrix(p, d, q, M);
    bias(p, d, q, qd, b);
    const TwoLink ref = closed_form(p, q, qd);
    INFO("sample " << k);
    CHECK(max_abs(M - ref.M) < 1e-12);
    CHECK(max_abs(b - ref.b) < 1e-12);
  }
}

TEST_CASE("uarm2's M and b at a reference state (6 digits)", "[model]") {
  const model::Params p = model::Params::from_spec(
      description::load_robot_spec(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml"));
  model::NumericData d(2);
  Eigen::MatrixXd M(2, 2);
  Eigen::VectorXd b(2);
  const Eigen::Vector2d q(0.3, 0.7), qd(1.1, -0.4);
  mass_matrix(p, d, q, M);
  bias(p, d, q, qd, b);
  CHECK(M(0, 0) == Approx(0.132827).margin(1e-6));
  CHECK(M(0, 1) == Approx(0.052542).margin(1e-6));
  CHECK(M(1, 1) == Approx(0.038125).margin(1e-12));
  CHECK(b[0] == Approx(2.291756).margin(1e-6));
  CHECK(b[1] == Approx(0.398970).margin(1e-6));
}

TEST_CASE("CRBA equals Newton–Euler with unit accelerations, n = 2..8", "[model]") {
  RandomArm rnd(2);
  for (int n = 2; n <= 8; ++n) {
    model::NumericData d(n);
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd tau0(n), tau(n);
    for (int k = 0; k < 20; ++k) {
      // Every second arm with the general geometry (axis signs, zero and across offsets).
      const model::Params p = k % 2 ? rnd.general_params(n) : rnd.params(n);
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n),
                            zero = Eigen::VectorXd::Zero(n);
      mass_matrix(p, d, q, M);
      inverse_dynamics(p, d, q, zero, zero, tau0);  // gravity only
      for (int j = 0; j < n; ++j) {
        inverse_dynamics(p, d, q, zero, Eigen::VectorXd::Unit(n, j), tau);
        CHECK(max_abs(M.col(j) - (tau - tau0)) < 1e-12 * (1 + max_abs(M)));
      }
      // And inverse dynamics is M qdd + b for an arbitrary qdd.
      const Eigen::VectorXd qdd = rnd.velocities(n);
      Eigen::VectorXd b(n);
      bias(p, d, q, qd, b);
      inverse_dynamics(p, d, q, qd, qdd, tau);
      CHECK(max_abs(tau - (M * qdd + b)) < 1e-11 * (1 + max_abs(tau)));
    }
  }
}

TEST_CASE("M is symmetric positive definite", "[model]") {
  RandomArm rnd(3);
  for (int n = 2; n <= 8; ++n) {
    model::NumericData d(n);
    Eigen::MatrixXd M(n, n);
    for (int k = 0; k < 20; ++k) {
      mass_matrix(k % 2 ? rnd.general_params(n) : rnd.params(n), d, rnd.angles(n), M);
      CHECK(max_abs(M - M.transpose()) == 0.0);
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff() > 0.0);
    }
  }
}

TEST_CASE("b - G = C qd and Mdot - 2C is skew-symmetric (Christoffel C from M)", "[model]") {
  RandomArm rnd(4);
  const double h = 1e-5;
  for (int n = 2; n <= 6; ++n) {
    model::NumericData d(n);
    for (int k = 0; k < 10; ++k) {
      const model::Params p = k % 2 ? rnd.general_params(n) : rnd.params(n);
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n),
                            zero = Eigen::VectorXd::Zero(n);
      // dM/dq_k by central differences.
      std::vector<Eigen::MatrixXd> dM(n, Eigen::MatrixXd(n, n));
      Eigen::MatrixXd Mp(n, n), Mm(n, n);
      for (int i = 0; i < n; ++i) {
        mass_matrix(p, d, q + h * Eigen::VectorXd::Unit(n, i), Mp);
        mass_matrix(p, d, q - h * Eigen::VectorXd::Unit(n, i), Mm);
        dM[i] = (Mp - Mm) / (2 * h);
      }
      Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n), Mdot = Eigen::MatrixXd::Zero(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          for (int l = 0; l < n; ++l) {
            C(i, j) += 0.5 * (dM[l](i, j) + dM[j](i, l) - dM[i](j, l)) * qd[l];
            Mdot(i, j) += dM[l](i, j) * qd[l];
          }
      Eigen::VectorXd b(n), G(n);
      bias(p, d, q, qd, b);
      bias(p, d, q, zero, G);
      const Eigen::MatrixXd S = Mdot - 2 * C;
      CHECK(max_abs(S + S.transpose()) < 1e-7 * (1 + max_abs(Mdot)));
      CHECK(max_abs(C * qd - (b - G)) < 1e-7 * (1 + max_abs(b)));
    }
  }
}

TEST_CASE("energy is conserved without torque or friction (RK4, 1 kHz, 2 s)", "[model]") {
  RandomArm rnd(5);
  for (const bool general : {false, true})
    for (int n : {2, 3, 5}) {
      const model::Params p = general ? rnd.general_params(n) : rnd.params(n);
      model::NumericData d(n);
      Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n) * 0.5;
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      const double E0 = total_energy(p, d, q, qd);
      const double dt = 1e-3;
      auto f = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
        return forward_dynamics(p, d, x, v, zero);
      };
      double scale = 0.0;
      for (int step = 0; step < 2000; ++step) {
        const Eigen::VectorXd a1 = f(q, qd);
        const Eigen::VectorXd a2 = f(q + 0.5 * dt * qd, qd + 0.5 * dt * a1);
        const Eigen::VectorXd a3 = f(q + 0.5 * dt * (qd + 0.5 * dt * a1), qd + 0.5 * dt * a2);
        const Eigen::VectorXd a4 = f(q + dt * (qd + 0.5 * dt * a2), qd + dt * a3);
        q += dt * (qd + dt / 6.0 * (a1 + a2 + a3));
        qd += dt / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
        Eigen::MatrixXd M(n, n);
        mass_matrix(p, d, q, M);
        scale = std::max(scale, 0.5 * qd.dot(M * qd));
      }
      INFO("n = " << n << (general ? ", general geometry" : ""));
      CHECK(std::abs(total_energy(p, d, q, qd) - E0) < 1e-6 * (scale + std::abs(E0)));
    }
}

TEST_CASE("J and Jdot*qd match finite differences of the tip (every second arm general)",
          "[model]") {
  RandomArm rnd(6);
  const double h = 1e-6;
  for (int n = 2; n <= 8; ++n) {
    model::NumericData d(n);
    Eigen::MatrixXd J(3, n), Jp(3, n), Jm(3, n);
    Eigen::VectorXd xp(3), xm(3), a(3);
    for (int k = 0; k < 10; ++k) {
      const model::Params p = k % 2 ? rnd.general_params(n) : rnd.params(n);
      const Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n);
      jacobian(p, d, q, J);
      for (int j = 0; j < n; ++j) {
        tip(p, d, q + h * Eigen::VectorXd::Unit(n, j), xp);
        tip(p, d, q - h * Eigen::VectorXd::Unit(n, j), xm);
        CHECK(max_abs((xp - xm) / (2 * h) - J.col(j)) < 1e-8);
      }
      jacobian(p, d, q + h * qd, Jp);
      jacobian(p, d, q - h * qd, Jm);
      jacobian_dot_qd(p, d, q, qd, a);
      CHECK(max_abs((Jp - Jm) / (2 * h) * qd - a) < 1e-7);
    }
  }
}

TEST_CASE("Params::scaled multiplies masses and inertias only", "[model]") {
  RandomArm rnd(7);
  const model::Params p = rnd.params(3);
  const model::Params s = p.scaled(1.3);
  CHECK(max_abs(s.mass - 1.3 * p.mass) < 1e-15);
  CHECK(max_abs(s.inertia - 1.3 * p.inertia) < 1e-15);
  CHECK(s.length == p.length);
  CHECK(s.com == p.com);
  CHECK(s.gravity == p.gravity);
}

TEST_CASE("joint_positions: the base, the joints and the tip, the last one tip() (planar)",
          "[model]") {
  RandomArm rnd(7);
  for (int n = 1; n <= 6; ++n) {
    model::NumericData d(n);
    Eigen::VectorXd x(3);
    for (int k = 0; k < 10; ++k) {
      const model::Params p = k % 2 ? rnd.general_params(n) : rnd.params(n);
      const Eigen::VectorXd q = rnd.angles(n);
      const Eigen::Matrix3Xd points = joint_positions(p, q);
      REQUIRE(points.cols() == n + 2);
      tip(p, d, q, x);
      CHECK(max_abs(points.col(n + 1).head<2>() - x.head<2>()) < 1e-14);
      CHECK(points.row(2).isZero());         // the arm's plane
      CHECK(points.leftCols<2>().isZero());  // the base, and joint 1 at the base
      // Joint 2 at R(theta_1) (l_1, length_across_1) from joint 1 (docs/spec.md, "Frames").
      const double theta1 = p.axis[0] * q[0] + p.zero_offset[0];
      const Eigen::Vector2d joint2 =
          Eigen::Rotation2Dd(theta1) * Eigen::Vector2d(p.length[0], p.length_across[0]);
      CHECK(max_abs(points.col(2).head<2>() - joint2) < 1e-14);
    }
  }
}
