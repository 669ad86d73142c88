// The trajectory tracker (runtime/control/trajectory_controller.h): on the model's own arm its
// torque gives the actuated joints the required acceleration with the passive joint free
// (tau_p = 0 in eq. (2)), the brakes stay released, the passive joints have no error, and a
// step allocates nothing.
#include "runtime/control/trajectory_controller.h"

#include <catch2/catch.hpp>
#include <stdexcept>

#include "runtime/control/controller_factory.h"
#include "tests/support/control_fixtures.h"
#include "tests/support/heap_counter.h"

using namespace underact;
using namespace underact::control;
using underact::testing::HeapCounter;
using underact::testing::kDt;
using underact::testing::robot_spec;
using underact::testing::spec_model;

namespace {
PidGains pd(int r, double kp, double kd) {
  return {Eigen::MatrixXd::Identity(r, r) * kp, Eigen::MatrixXd::Identity(r, r) * kd,
          Eigen::MatrixXd::Zero(r, r)};
}
}  // namespace

TEST_CASE("the trajectory tracker's torque moves the actuated joints as required, the passive free",
          "[control][trajectory]") {
  for (const char* name : {"uarm2", "arm3"}) {
    INFO(name);
    const description::RobotSpec spec = robot_spec(name);
    const int n = spec.dof(), r = spec.actuated_count();
    std::vector<Reference> refs;
    const double a[] = {0.4, -0.3}, b[] = {0.2, 0.1};
    for (int k = 0; k < r; ++k) refs.push_back(Reference::fourier(0.1 * k, 0.3, a, b, 2));
    TrajectoryController c(spec_model(spec), refs, pd(r, 100.0, 20.0));
    std::unique_ptr<model::ArmModel> plant = spec_model(spec);
    Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, 0.3, -0.5),
                    qd = Eigen::VectorXd::LinSpaced(n, -0.2, 0.4);
    HeapCounter heap;
    c.step(0.8, q, qd, kDt);
    CHECK(heap.calls() == 0);
    CHECK(c.status() == 0);
    // The plant's forward dynamics under tau = (tau_a, 0): the actuated joints' accelerations
    // are the law's, q_dd^d + K_d e_dot + K_p e.
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(n), qdd(n);
    const model::Partition& part = plant->partition();
    for (int k = 0; k < r; ++k) tau[part.actuated[k]] = c.tau()[k];
    plant->forward_dynamics(q, qd, tau, qdd);
    for (int k = 0; k < r; ++k) {
      const int j = part.actuated[k];
      const ReferenceSample d = refs[k].evaluate(0.8);
      const double want = d.acceleration + 20.0 * (d.rate - qd[j]) + 100.0 * (d.value - q[j]);
      CHECK(qdd[j] == Approx(want).margin(1e-9));
      CHECK(c.error()[j] == Approx(d.value - q[j]));
    }
    for (int j : part.passive) {
      CHECK(c.error()[j] == 0.0);
      CHECK(c.reference()[j] == q[j]);
    }
    for (char braked : c.brakes()) CHECK(braked == 0);
  }
}

TEST_CASE("the trajectory tracker is made from its spec and refuses wrong sizes",
          "[control][trajectory]") {
  const description::RobotSpec spec = robot_spec("uarm2");
  ControllerSpec cs;
  cs.type = ControllerType::trajectory;
  const double a[] = {0.4}, b[] = {0.2};
  cs.references = {Reference::fourier(0.0, 0.5, a, b, 1)};
  cs.pid = pd(1, 50.0, 10.0);
  std::unique_ptr<Controller> c = make_controller(cs, spec_model(spec), Eigen::Vector2d(0, 0), 1.0);
  CHECK(!c->cartesian());
  CHECK(std::string(controller_name(cs.type)) == "trajectory");
  CHECK_THROWS_AS(TrajectoryController(spec_model(spec), {}, pd(1, 1, 1)), std::invalid_argument);
  CHECK_THROWS_AS(TrajectoryController(spec_model(spec), cs.references, pd(2, 1, 1)),
                  std::invalid_argument);
}
