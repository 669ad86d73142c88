// The regressor (runtime/model/regressor.h, the registry's `regressor` kernel): Y pi equals
// the inverse dynamics M qdd + b of eq. (1) plus the joints' friction on random states and
// random parameters, for the numeric backend and the generated kernels (planar, the general
// geometry, spatial with a prismatic joint); Y does not depend on the inertial parameters; the
// base parameters of a two-link planar arm, derived by hand. (No heap call, and the batched
// evaluation: kernel_registry_test.cc, for every kernel.)
#include "runtime/model/regressor.h"

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <string>
#include <vector>

#include "description/robot_description.h"
#include "runtime/coupling/base_parameters.h"
#include "runtime/model/generated_model.h"
#include "tests/support/random_arm.h"
#include "tests/support/test_robots.h"

using namespace underact;

namespace {

struct RegressorRobot {
  description::RobotSpec spec;
  const model::KernelTable* table;
};

// uarm2 and arm3 (robots/), tgeom3 (axis signs, zero and across offsets) and tspatial3
// (spatial, a prismatic joint): the robots generated with their regressor.
std::vector<RegressorRobot> regressor_robots() {
  std::vector<RegressorRobot> out;
  for (const char* name : {"uarm2", "arm3"})
    out.push_back({description::load_robot_description(
                       fmt::format("{}/robots/{}.yaml", UNDERACT_SOURCE_DIR, name)),
                   model::find_compiled_robot(name)});
  for (const model::KernelTable* t :
       {&model::kernel_table_tgeom3(), &model::kernel_table_tspatial3()})
    out.push_back({description::load_robot_spec(
                       fmt::format("{}/tests/specs/{}.yaml", UNDERACT_SOURCE_DIR, t->name)),
                   t});
  return out;
}

double regressor_sign(double v) { return v > 0.0 ? 1.0 : v < 0.0 ? -1.0 : 0.0; }

}  // namespace

TEST_CASE("Y pi equals M qdd + b plus friction on random states and parameters, both backends",
          "[regressor]") {
  underact::testing::RandomArm rnd(2024);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0), f(0.0, 1.5);
  for (const RegressorRobot& r : regressor_robots()) {
    REQUIRE(r.table != nullptr);
    const int n = r.spec.dof();
    for (int set = 0; set < 10; ++set) {
      const model::Params p = rnd.params(r.spec);
      Eigen::VectorXd viscous(n), coulomb(n);
      for (int i = 0; i < n; ++i) viscous[i] = f(rng), coulomb[i] = f(rng);
      const Eigen::VectorXd pi = model::parameter_vector(p, viscous, coulomb);
      auto num = model::make_numeric_model(r.spec, p);
      auto gen = model::make_generated_model(*r.table, r.spec, p);
      REQUIRE(gen->has_regressor());
      REQUIRE(pi.size() == num->regressor_columns());
      Eigen::MatrixXd Yn(n, pi.size()), Yg(n, pi.size()), M(n, n);
      Eigen::VectorXd b(n);
      for (int s = 0; s < 10; ++s) {
        Eigen::VectorXd q(n), qd(n), qdd(n);
        for (int i = 0; i < n; ++i) q[i] = u(rng), qd[i] = u(rng), qdd[i] = u(rng);
        if (s == 0) qd[0] = 0.0;  // sign(0) = 0: no Coulomb friction at rest
        num->dynamics(q, qd, M, b);
        Eigen::VectorXd tau = M * qdd + b;
        for (int i = 0; i < n; ++i)
          tau[i] += viscous[i] * qd[i] + coulomb[i] * regressor_sign(qd[i]);
        num->regressor(q, qd, qdd, Yn);
        gen->regressor(q, qd, qdd, Yg);
        INFO(r.spec.name << " set " << set << " state " << s);
        const double scale = tau.cwiseAbs().maxCoeff();
        CHECK((Yn * pi - tau).cwiseAbs().maxCoeff() <= 1e-10 * scale);
        CHECK((Yg * pi - tau).cwiseAbs().maxCoeff() <= 1e-10 * scale);
        CHECK((Yg - Yn).cwiseAbs().maxCoeff() <= 1e-10 * Yn.cwiseAbs().maxCoeff());
      }
    }
  }
}

TEST_CASE("the regressor does not depend on the inertial parameters", "[regressor]") {
  underact::testing::RandomArm rnd(99);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (const RegressorRobot& r : regressor_robots()) {
    const int n = r.spec.dof();
    const model::Params p = rnd.params(r.spec);
    model::Params other = p;  // other masses, COMs and inertias, the same geometry and gravity
    other.mass *= 2.5;
    other.com *= 0.5;
    other.inertia *= 3.0;
    if (p.spatial()) {
      other.com3 *= -1.0;
      other.inertia3 *= 2.0;
    }
    auto a = model::make_generated_model(*r.table, r.spec, p),
         c = model::make_generated_model(*r.table, r.spec, other);
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) q[i] = u(rng), qd[i] = u(rng), qdd[i] = u(rng);
    Eigen::MatrixXd Ya(n, a->regressor_columns()), Yc(n, a->regressor_columns());
    a->regressor(q, qd, qdd, Ya);
    c->regressor(q, qd, qdd, Yc);
    INFO(r.spec.name);
    CHECK(Ya == Yc);
  }
}

TEST_CASE("parameter_vector moves the inertia to the link frame's origin", "[regressor]") {
  model::Params p = model::Params::sized(1);
  p.mass[0] = 2.0;
  p.com[0] = 0.3;
  p.com_across[0] = -0.1;
  p.inertia[0] = 0.05;
  const Eigen::VectorXd pi = model::parameter_vector(p, Eigen::VectorXd::Constant(1, 0.4),
                                                     Eigen::VectorXd::Constant(1, 0.7));
  // m, m l_c, m l_across, I + m (l_c² + l_across²), fv, fc.
  CHECK(pi.size() == 6);
  CHECK(pi[0] == 2.0);
  CHECK(pi[1] == Approx(0.6));
  CHECK(pi[2] == Approx(-0.2));
  CHECK(pi[3] == Approx(0.05 + 2.0 * 0.1));
  CHECK(pi[4] == 0.4);
  CHECK(pi[5] == 0.7);
  CHECK(model::regressor_parameter_names(2, false) ==
        std::vector<std::string>{"m1", "mx1", "my1", "zz1", "fv1", "fc1", "m2", "mx2", "my2", "zz2",
                                 "fv2", "fc2"});
}

TEST_CASE("a two-link planar arm has 10 base parameters under gravity and 8 without",
          "[regressor][base]") {
  // By hand. Link 1 turns about the fixed joint 1: its mass, at that joint, never moves (m1's
  // column vanishes), and its inertial forces have the moment zz1 qdd1 about the joint, so its
  // first moments mx1, my1 act on tau only through gravity. Link 2's mass sits at joint 2, the
  // point (l1, 0) of link 1: a point mass there is a first moment l1 m2 along link 1 and an
  // inertia l1² m2 about joint 1, so m2's column is l1 col(mx1) + l1² col(zz1). The other
  // columns are independent: under gravity mx1, my1, zz1, mx2, my2, zz2 and the four friction
  // coefficients (10 of 12), with mx1 + l1 m2 and zz1 + l1² m2 regrouped; without gravity mx1
  // and my1 vanish too and m2 regroups into zz1 alone (8 of 12).
  const double l1 = 0.7;
  for (const double g : {9.81, 0.0}) {
    model::Params p = model::Params::sized(2);
    p.length << l1, 0.5;
    p.gravity = {0.0, -g};
    model::RegressorData d(p);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    const int states = 30;
    Eigen::MatrixXd W(2 * states, 12), Y(2, 12);
    for (int s = 0; s < states; ++s) {
      Eigen::VectorXd q(2), qd(2), qdd(2);
      for (int i = 0; i < 2; ++i) q[i] = u(rng), qd[i] = u(rng), qdd[i] = u(rng);
      regressor(p, d, q, qd, qdd, Y);
      W.middleRows(2 * s, 2) = Y;
    }
    const auto b = coupling::base_parameters(W, coupling::regressor_priority(2, false));
    const auto names = model::regressor_parameter_names(2, false);
    INFO("g = " << g << "\n" << coupling::format_base_parameters(b, names));
    std::vector<std::string> base, dependent;
    for (int c : b.base) base.push_back(names[c]);
    for (int c : b.dependent) dependent.push_back(names[c]);
    // pi's layout per joint: m, mx, my, zz, fv, fc; m2 is column 6, mx1 1, zz1 3.
    const auto col = [&](const std::vector<int>& v, int c) {
      return static_cast<int>(std::find(v.begin(), v.end(), c) - v.begin());
    };
    const int m2 = col(b.dependent, 6);
    if (g != 0.0) {
      CHECK(base == std::vector<std::string>{"mx1", "my1", "zz1", "fv1", "fc1", "mx2", "my2", "zz2",
                                             "fv2", "fc2"});
      CHECK(dependent == std::vector<std::string>{"m1", "m2"});
      CHECK(b.beta(col(b.base, 1), m2) == Approx(l1).epsilon(1e-12));
    } else {
      CHECK(base ==
            std::vector<std::string>{"zz1", "fv1", "fc1", "mx2", "my2", "zz2", "fv2", "fc2"});
      CHECK(dependent == std::vector<std::string>{"m1", "mx1", "my1", "m2"});
    }
    CHECK(b.beta(col(b.base, 3), m2) == Approx(l1 * l1).epsilon(1e-12));
    CHECK(b.beta.col(col(b.dependent, 0)).isZero(0.0));  // m1: not in tau
    // The base columns reproduce Y pi for any pi.
    const Eigen::VectorXd pi = Eigen::VectorXd::Random(12);
    CHECK((b.base_columns(W) * b.of(pi) - W * pi).cwiseAbs().maxCoeff() <=
          1e-12 * (W * pi).cwiseAbs().maxCoeff());
  }
}
