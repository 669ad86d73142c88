// The numeric model and torque laws allocate nothing once their workspace exists.
#include <catch2/catch.hpp>

#include "runtime/model/arm_model.h"
#include "tests/support/heap_counter.h"
#include "tests/support/random_arm.h"
#include "tests/support/random_spec.h"

using namespace underact;
using underact::testing::HeapCounter;

TEST_CASE("ArmModel (numeric) calls allocate nothing", "[model][alloc]") {
  underact::testing::RandomArm rnd(31);
  for (int n : {2, 3, 6}) {
    const auto s = underact::testing::random_spec(rnd, n);
    auto m = model::make_numeric_model(s, rnd.params(n));
    const int r = m->partition().r();
    Eigen::VectorXd q = rnd.angles(n), qd = rnd.velocities(n), acc = rnd.vector(r, 1);
    Eigen::MatrixXd M(n, n), J(3, n);
    Eigen::VectorXd b(n), x(3), a(3), tau(r), qdd(n), hold(m->partition().p());
    const model::Params other = rnd.params(n);
    HeapCounter heap;
    m->mass_matrix(q, M);
    m->bias(q, qd, b);
    m->tip(q, x);
    m->jacobian(q, J);
    m->jacobian_dot_qd(q, qd, a);
    m->forward_dynamics(q, qd, b, qdd);
    m->braked_forward_dynamics(q, qd, b, tau, hold);
    m->joint_torque(q, qd, acc, tau);
    m->braked_torque(q, qd, acc, tau);
    if (m->partition().has_cartesian()) m->cartesian_torque(q, qd, acc, tau);
    m->set_params(other);
    const std::size_t calls = heap.calls();  // before INFO, which allocates
    INFO("n = " << n);
    CHECK(calls == 0);
  }
}
