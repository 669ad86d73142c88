// The plant: energy conservation without friction or torque, dissipation by friction, brakes
// that hold, actuator saturation, and no heap allocation in a step.
#include "runtime/sim/plant.h"

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "description/robot_spec.h"
#include "runtime/model/arm_model.h"
#include "runtime/model/numeric_model.h"
#include "tests/support/heap_counter.h"

using namespace underact;
using namespace underact::sim;

namespace {

description::RobotSpec robot(const char* name) {
  return description::load_robot_spec(std::string(UNDERACT_SOURCE_DIR "/robots/") + name);
}

PlantConfig frictionless(const description::RobotSpec& s) {
  PlantConfig c;
  c.friction.joints.assign(s.dof(), JointFriction{});
  c.torque_limit =
      Eigen::VectorXd::Constant(s.actuated_count(), std::numeric_limits<double>::infinity());
  c.disturbance = Disturbance::none(s.dof());
  return c;
}

Plant make_plant(const description::RobotSpec& s, PlantConfig c, Eigen::Vector2d g) {
  model::Params p = model::Params::from_spec(s);
  p.gravity = g;
  return Plant(model::make_model(s, p), std::move(c));
}

double energy(const Plant& plant) {
  model::NumericData d(plant.dof());
  return total_energy(plant.model().params(), d, plant.q(), plant.qd());
}

}  // namespace

TEST_CASE("without friction or torque the energy is conserved over 10 s at 1 kHz", "[sim][plant]") {
  for (const char* name : {"uarm2.yaml", "arm3.yaml"}) {
    for (const Eigen::Vector2d& g : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.0, -9.81)}) {
      const auto s = robot(name);
      Plant plant = make_plant(s, frictionless(s), g);
      const int n = s.dof();
      Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, 0.4, -0.9),
                      qd = Eigen::VectorXd::Constant(n, 1.5);
      plant.reset(0.0, q, qd);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.actuated_count());
      // The scale of the energy: kinetic energy at the start plus the potential's swing.
      model::NumericData d(n);
      const double e0 = energy(plant);
      const double scale = total_energy(plant.model().params(), d, q, qd) -
                           total_energy(plant.model().params(), d, q, Eigen::VectorXd::Zero(n)) +
                           g.norm() * plant.model().params().mass.sum() * 1.0;
      double drift = 0.0, travel = 0.0;
      for (int k = 0; k < 10000; ++k) {
        plant.step(zero, 1e-3);
        drift = std::max(drift, std::abs(energy(plant) - e0));
        travel += std::abs(plant.qd()[n - 1]) * 1e-3;
      }
      INFO(name << " g = " << g.transpose() << " drift " << drift << " scale " << scale);
      CHECK(travel > 5.0);  // it really moved
      CHECK(drift / scale < 1e-6);
      CHECK(plant.time() == Approx(10.0).margin(1e-9));
    }
  }
}

TEST_CASE("friction dissipates energy", "[sim][plant]") {
  const auto s = robot("uarm2.yaml");
  PlantConfig c = frictionless(s);
  c.friction.joints.assign(2, JointFriction{0.01, 0.02});
  Plant plant = make_plant(s, c, Eigen::Vector2d::Zero());
  plant.reset(0.0, Eigen::Vector2d(0.3, -0.5), Eigen::Vector2d(2.0, -3.0));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  double last = energy(plant);
  const double e0 = last;
  bool monotone = true;
  for (int k = 0; k < 5000; ++k) {
    plant.step(zero, 1e-3);
    const double e = energy(plant);
    monotone = monotone && e <= last + 1e-12;
    last = e;
  }
  CHECK(monotone);
  CHECK(last < 0.5 * e0);
}

TEST_CASE("a braked joint does not move and its holding torque balances the load", "[sim][plant]") {
  const auto s = robot("uarm2.yaml");
  Plant plant = make_plant(s, frictionless(s), Eigen::Vector2d(0.0, -9.81));
  plant.reset(0.0, Eigen::Vector2d(0.2, 0.7), Eigen::Vector2d(0.0, 0.0));
  plant.set_brakes({1});
  Eigen::VectorXd tau(1);
  double swing = 0.0;
  for (int k = 0; k < 2000; ++k) {
    tau[0] = 0.5 * std::sin(0.01 * k);
    plant.step(tau, 1e-3);
    REQUIRE(plant.q()[1] == 0.7);
    REQUIRE(plant.qd()[1] == 0.0);
    swing = std::max(swing, std::abs(plant.q()[0] - 0.2));
  }
  CHECK(swing > 0.5);  // the active joint did move
  // Static check: with both joints at rest, the brake carries link 2's gravity torque.
  plant.reset(0.0, Eigen::Vector2d(0.2, 0.7), Eigen::Vector2d(0.0, 0.0));
  plant.set_brakes({1});
  // Hold joint 1 still too by commanding its gravity torque b_1 (with qdd = 0).
  const model::Params& p = plant.model().params();
  model::NumericData d(2);
  Eigen::VectorXd b(2);
  bias(p, d, Eigen::Vector2d(0.2, 0.7), Eigen::Vector2d::Zero(), b);
  tau[0] = b[0];
  plant.step(tau, 1e-3);
  CHECK(plant.holding_torque()[0] == Approx(b[1]).epsilon(1e-9));
  CHECK(plant.q()[0] == Approx(0.2).margin(1e-9));
}

TEST_CASE("engaging a brake on a moving joint stops it and keeps the other joints consistent",
          "[sim][plant]") {
  const auto s = robot("uarm2.yaml");
  Plant plant = make_plant(s, frictionless(s), Eigen::Vector2d::Zero());
  plant.reset(0.0, Eigen::Vector2d(0.2, 0.7), Eigen::Vector2d(1.0, 0.5));
  // An impulse at joint 2 only leaves joint 1's generalised momentum (M qd)_1 unchanged.
  Eigen::MatrixXd M(2, 2);
  model::NumericData d(2);
  mass_matrix(plant.model().params(), d, plant.q(), M);
  const double p1 = M.row(0).dot(plant.qd());
  plant.set_brakes({1});
  CHECK(plant.qd()[1] == 0.0);
  CHECK(M.row(0).dot(plant.qd()) == Approx(p1).epsilon(1e-12));
  plant.set_brakes({0});  // released: moves freely again
  plant.step(Eigen::VectorXd::Constant(1, 0.3), 1e-3);
  CHECK(plant.qd()[1] != 0.0);
}

TEST_CASE("actuator torques are saturated at the limits", "[sim][plant]") {
  const auto s = robot("arm3.yaml");
  PlantConfig c = frictionless(s);
  c.torque_limit = Eigen::Vector2d(2.0, 0.5);
  Plant plant = make_plant(s, c, Eigen::Vector2d(0.0, -9.81));
  plant.reset(0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  plant.step(Eigen::Vector2d(10.0, -0.1), 1e-3);
  CHECK(plant.applied_torque()[0] == 2.0);
  CHECK(plant.applied_torque()[1] == -0.1);
  plant.step(Eigen::Vector2d(-10.0, 7.0), 1e-3);
  CHECK(plant.applied_torque()[0] == -2.0);
  CHECK(plant.applied_torque()[1] == 0.5);
  plant.step(Eigen::Vector2d(std::nan(""), 0.0), 1e-3);  // a non-finite command is not applied
  CHECK(plant.applied_torque()[0] == 0.0);
}

TEST_CASE("the zero-order hold integrates one period in substeps", "[sim][plant]") {
  // A free two-link arm in the horizontal plane under a constant torque: 1 step of 1 ms with 4
  // substeps equals 4 steps of 0.25 ms with 1 substep each.
  const auto s = robot("uarm2.yaml");
  PlantConfig c4 = frictionless(s), c1 = frictionless(s);
  c4.substeps = 4;
  c1.substeps = 1;
  Plant a = make_plant(s, c4, Eigen::Vector2d::Zero()),
        b = make_plant(s, c1, Eigen::Vector2d::Zero());
  a.reset(0.0, Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.3, 0.4));
  b.reset(0.0, Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.3, 0.4));
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(1, 0.7);
  a.step(tau, 1e-3);
  for (int k = 0; k < 4; ++k) b.step(tau, 0.25e-3);
  CHECK((a.q() - b.q()).norm() < 1e-15);
  CHECK((a.qd() - b.qd()).norm() < 1e-14);
}

TEST_CASE("disturbances act on the plant: a constant and a sinusoidal torque", "[sim][plant]") {
  // A passive joint in the horizontal plane, at rest, with no actuator torque: only the
  // disturbance can move it. Over 1 ms the velocity is qdd * dt with qdd = M^-1 d.
  const auto s = robot("uarm2.yaml");
  PlantConfig c = frictionless(s);
  c.disturbance.constant = Eigen::Vector2d(0.0, 0.05);
  c.disturbance.sine_amplitude = Eigen::Vector2d(0.02, 0.0);
  c.disturbance.sine_period = 0.004;  // at t = 1 ms the sine is at its peak
  Plant plant = make_plant(s, c, Eigen::Vector2d::Zero());
  plant.reset(0.0, Eigen::Vector2d(0.3, 0.4), Eigen::Vector2d::Zero());
  Eigen::MatrixXd M(2, 2);
  model::NumericData d(2);
  mass_matrix(plant.model().params(), d, plant.q(), M);
  const Eigen::Vector2d qdd0 = M.ldlt().solve(Eigen::Vector2d(0.0, 0.05));
  const Eigen::Vector2d qdd1 = M.ldlt().solve(Eigen::Vector2d(0.02, 0.05));
  plant.step(Eigen::VectorXd::Zero(1), 1e-3);
  // The mean acceleration over [0, 1 ms] lies between the two (the sine rises from 0 to 0.02).
  for (int i = 0; i < 2; ++i) {
    const double a = plant.qd()[i] / 1e-3;
    CHECK(a >= std::min(qdd0[i], qdd1[i]) - 1e-6);
    CHECK(a <= std::max(qdd0[i], qdd1[i]) + 1e-6);
  }
  CHECK(plant.qd()[0] != Approx(qdd0[0] * 1e-3).epsilon(1e-3));  // the sine did act
}

TEST_CASE("a plant step allocates nothing", "[sim][plant][alloc]") {
  const auto s = robot("arm3.yaml");
  PlantConfig c = frictionless(s);
  c.friction.joints.assign(3, JointFriction{0.01, 0.02});
  c.disturbance.sine_amplitude = Eigen::Vector3d(0.1, 0.0, 0.05);
  Plant plant = make_plant(s, c, Eigen::Vector2d(0.0, -9.81));
  plant.reset(0.0, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.4, -0.5, 0.6));
  const Eigen::VectorXd tau = Eigen::Vector2d(0.3, -0.2);
  const std::vector<char> on{1}, off{0};
  Eigen::VectorXd x(3);
  underact::testing::HeapCounter heap;
  for (int k = 0; k < 100; ++k) plant.step(tau, 1e-3);
  plant.set_brakes(on);
  for (int k = 0; k < 100; ++k) plant.step(tau, 1e-3);
  plant.set_brakes(off);
  plant.step(tau, 1e-3);
  plant.tip(x);
  const std::size_t calls = heap.calls();
  CHECK(calls == 0);
}
