// The linearisation (runtime/model/linearization.h): A and B against central differences of the
// model's own forward dynamics (every joint free, and with the passive joints braked), on both
// backends; the zero-order hold of a double integrator in closed form; the controllability
// rank of a controllable and an uncontrollable pair; the refusals.
#include "runtime/model/linearization.h"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <random>
#include <stdexcept>

#include "tests/support/control_fixtures.h"

using namespace underact;
using underact::testing::robot_spec;

namespace {

/// qdd of the free joints of `lin` at x + dx with input tau_a: the forward dynamics with every
/// joint free, or the braked one (every passive joint braked) when lin holds the actuated only.
Eigen::VectorXd free_qdd(model::ArmModel& m, const model::LinearModel& lin,
                         const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Eigen::VectorXd& tau_a) {
  const model::Partition& part = m.partition();
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(part.n);
  for (int k = 0; k < part.r(); ++k) tau[part.actuated[k]] = tau_a[k];
  if (static_cast<int>(lin.joints.size()) == part.n) {
    Eigen::VectorXd qdd(part.n);
    m.forward_dynamics(q, qd, tau, qdd);
    return qdd;
  }
  Eigen::VectorXd qa_dd(part.r()), hold(part.p());
  m.braked_forward_dynamics(q, qd, tau, qa_dd, hold);
  return qa_dd;
}

/// [A B] by central differences of f(x, u) = (qd, qdd) over the free joints' state.
Eigen::MatrixXd central_differences(model::ArmModel& m, const model::LinearModel& lin,
                                    const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const Eigen::VectorXd& tau_a) {
  const int s = static_cast<int>(lin.joints.size()), r = m.partition().r();
  Eigen::MatrixXd AB(2 * s, 2 * s + r);
  const double h = 1e-6;
  for (int c = 0; c < 2 * s + r; ++c) {
    Eigen::VectorXd fp(2 * s), fm(2 * s);
    for (const int sign : {1, -1}) {
      Eigen::VectorXd qq = q, vv = qd, uu = tau_a;
      if (c < s)
        qq[lin.joints[c]] += sign * h;
      else if (c < 2 * s)
        vv[lin.joints[c - s]] += sign * h;
      else
        uu[c - 2 * s] += sign * h;
      Eigen::VectorXd f(2 * s);
      for (int i = 0; i < s; ++i) f[i] = vv[lin.joints[i]];
      f.tail(s) = free_qdd(m, lin, qq, vv, uu);
      (sign > 0 ? fp : fm) = f;
    }
    AB.col(c) = (fp - fm) / (2 * h);
  }
  return AB;
}

}  // namespace

TEST_CASE("linearize: A and B equal central differences of the forward dynamics, free and braked") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (const char* name : {"uarm2", "arm3"}) {
    const description::RobotSpec spec = robot_spec(name);
    for (const model::Backend backend : {model::Backend::numeric, model::Backend::generated}) {
      auto model = model::make_model(spec, model::Params::from_spec(spec), backend);
      const int n = spec.dof(), r = spec.actuated_count();
      for (int trial = 0; trial < 5; ++trial) {
        Eigen::VectorXd q(n), qd(n), tau(r);
        for (int i = 0; i < n; ++i) q[i] = u(rng), qd[i] = u(rng);
        for (int i = 0; i < r; ++i) tau[i] = 3 * u(rng);
        for (const bool braked : {false, true}) {
          const model::LinearModel lin = linearize(
              *model, q, qd, tau, braked ? model->partition().passive : std::vector<int>{});
          const int s = static_cast<int>(lin.joints.size());
          CHECK(s == (braked ? r : n));
          Eigen::MatrixXd AB(2 * s, 2 * s + r);
          AB << lin.A, lin.B;
          // The braked model's rates of the locked joints are zero: differences at qd with them so.
          Eigen::VectorXd qd_eff = qd;
          if (braked)
            for (int j : model->partition().passive) qd_eff[j] = 0;
          const Eigen::MatrixXd fd = central_differences(*model, lin, q, qd_eff, tau);
          INFO(name << " " << model->backend() << (braked ? " braked" : " free") << " trial "
                    << trial);
          CHECK((AB - fd).cwiseAbs().maxCoeff() <= 1e-6 * (1 + fd.cwiseAbs().maxCoeff()));
          CHECK(lin.qdd.size() == s);
        }
      }
    }
  }
}

TEST_CASE("discretize: the zero-order hold of a double integrator, and controllability's rank") {
  model::LinearModel c;
  c.joints = {0};
  c.inputs = {0};
  c.A = (Eigen::MatrixXd(2, 2) << 0, 1, 0, 0).finished();
  c.B = (Eigen::MatrixXd(2, 1) << 0, 1).finished();
  const double dt = 0.01;
  const model::LinearModel d = discretize(c, dt);
  CHECK(d.dt == dt);
  CHECK((d.A - (Eigen::MatrixXd(2, 2) << 1, dt, 0, 1).finished()).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((d.B - (Eigen::MatrixXd(2, 1) << dt * dt / 2, dt).finished()).cwiseAbs().maxCoeff() <
        1e-15);
  CHECK(controllability(c).rank == 2);
  CHECK(controllability(d).rank == 2);
  model::LinearModel pushed_position = c;  // u acts on the position only: the rate never moves
  pushed_position.B = (Eigen::MatrixXd(2, 1) << 1, 0).finished();
  const model::Controllability p = controllability(pushed_position);
  CHECK(p.rank == 1);
  CHECK(p.smallest == 0.0);
  CHECK_THROWS_AS(discretize(d, dt), std::invalid_argument);
  CHECK_THROWS_AS(discretize(c, 0.0), std::invalid_argument);
}

TEST_CASE("linearize: the pendubot upright is controllable, its braked arm too, and the refusals") {
  const description::RobotSpec spec = robot_spec("uarm2");
  auto model = model::make_model(spec, model::Params::from_spec(spec));
  const Eigen::VectorXd q = Eigen::Vector2d(1.5707963267948966, 0), zero = Eigen::VectorXd::Zero(2);
  const model::LinearModel up = linearize(*model, q, zero, Eigen::VectorXd::Zero(1));
  CHECK(up.qdd.cwiseAbs().maxCoeff() < 1e-12);  // an equilibrium
  CHECK(controllability(up).rank == 4);
  // Upright is unstable: A has an eigenvalue with a positive real part.
  CHECK(up.A.eigenvalues().real().maxCoeff() > 1.0);
  const model::LinearModel braked = linearize(*model, q, zero, Eigen::VectorXd::Zero(1), {1});
  CHECK(braked.joints == std::vector<int>{0});
  CHECK(controllability(braked).rank == 2);
  CHECK_THROWS_AS(linearize(*model, q, zero, Eigen::VectorXd::Zero(1), {0}), std::invalid_argument);
  CHECK_THROWS_AS(linearize(*model, q, zero, Eigen::VectorXd::Zero(2)), std::invalid_argument);
}
