// identification.h on logs of a plant integrated here: uarm2 with every mass and inertia 1.3
// times the spec's (the paper's delta), viscous and Coulomb friction, joint 1 driven by a sum of
// sines held over each period, the passive joint 2 free or braked. The base parameters come
// back, and predict the logged torques; an unexcited joint, a missing column and a short log are
// refused; the zero-phase filter has zero phase and the Butterworth's gain.
#include "runtime/ident/identification.h"

#include <fmt/format.h>

#include <Eigen/Core>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "description/robot_description.h"
#include "runtime/model/arm_model.h"
#include "runtime/model/regressor.h"
#include "tests/support/run_command.h"

using namespace underact;
using namespace underact::ident;

namespace {

const description::RobotSpec& ident_spec() {
  static const description::RobotSpec spec =
      description::load_robot_description(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
  return spec;
}

struct Plant {
  model::Params params = model::Params::from_spec(ident_spec()).scaled(1.3);
  Eigen::Vector2d viscous{0.05, 0.01}, coulomb{0.10, 0.02};
  double smoothing = 1e-3;  // the Coulomb part's tanh, rad/s
};

// A log of `seconds` at 1 kHz (RK4 at 0.1 ms, the torque held over each millisecond) as
// trajectory.csv has it: t, q1, q2, qdot_q1, qdot_q2, tau_q1, brake_q2.
// The plant is integrated with uarm2's compiled-in kernels (equal to the numeric model to 1e-10,
// generated_model_test.cc): the numeric model would take most of this file's time under the
// sanitizers.
io::CsvTable plant_log(const Plant& plant, double seconds, bool braked, double phase) {
  auto model = model::make_model(ident_spec(), plant.params, model::Backend::generated);
  const double dt = 1e-3, h = dt / 10;
  Eigen::Vector2d q(0.3, -0.4), qd(0, 0), qdd, tau;
  auto f = [&](const Eigen::Vector2d& x, const Eigen::Vector2d& v, Eigen::Vector2d& a) {
    Eigen::Vector2d t = tau;
    for (int i = 0; i < 2; ++i)
      t[i] -= plant.viscous[i] * v[i] + plant.coulomb[i] * std::tanh(v[i] / plant.smoothing);
    if (braked) {  // joint 2 held: joint 1 alone
      Eigen::MatrixXd M(2, 2);
      Eigen::VectorXd b(2);
      model->dynamics(x, Eigen::Vector2d(v[0], 0.0), M, b);
      a = {(t[0] - b[0]) / M(0, 0), 0.0};
    } else {
      Eigen::VectorXd out(2);
      model->forward_dynamics(x, v, t, out);
      a = out;
    }
  };
  io::CsvTable log;
  log.file = "plant.csv";
  log.columns = {"t", "q1", "q2", "qdot_q1", "qdot_q2", "tau_q1", "brake_q2"};
  const long samples = std::lround(seconds / dt);
  for (long k = 0; k <= samples; ++k) {
    const double t = k * dt;
    tau = {2.0 * std::sin(1.3 * t + phase) + 1.5 * std::sin(3.1 * t + 2 * phase) +
               0.8 * std::sin(7.7 * t),
           0.0};
    for (double v : {t, q[0], q[1], qd[0], qd[1], tau[0], braked ? 1.0 : 0.0})
      log.values.push_back(v);
    for (int s = 0; s < 10; ++s) {  // RK4
      Eigen::Vector2d a1, a2, a3, a4;
      f(q, qd, a1);
      f(q + 0.5 * h * qd, qd + 0.5 * h * a1, a2);
      f(q + 0.5 * h * (qd + 0.5 * h * a1), qd + 0.5 * h * a2, a3);
      f(q + h * (qd + 0.5 * h * a2), qd + h * a3, a4);
      q += h * qd + h * h / 6 * (a1 + a2 + a3);
      qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    }
  }
  return log;
}

Identification identify_plant(const Plant& plant, const std::vector<io::CsvTable>& tables,
                              const io::CsvTable* validation, const IdentificationOptions& o) {
  auto model = model::make_numeric_model(ident_spec(), model::Params::from_spec(ident_spec()));
  std::vector<LogSamples> logs;
  for (const auto& t : tables) logs.push_back(log_samples(t, ident_spec()));
  std::optional<LogSamples> v;
  if (validation) v = log_samples(*validation, ident_spec());
  return identify(*model, logs, v ? &*v : nullptr, o, plant.viscous, plant.coulomb);
}

}  // namespace

TEST_CASE("identify recovers the plant's base parameters from its logs", "[identify]") {
  const Plant plant;
  const std::vector<io::CsvTable> logs{plant_log(plant, 8.0, false, 0.0)};
  const io::CsvTable other = plant_log(plant, 4.0, false, 1.0);
  auto truth_model = model::make_numeric_model(ident_spec(), plant.params);
  for (const double cutoff : {0.0, 20.0}) {
    IdentificationOptions o;
    o.cutoff_hz = cutoff;
    const Identification id = identify_plant(plant, logs, &other, o);
    const Eigen::VectorXd truth =
        id.base.of(model::parameter_vector(plant.params, plant.viscous, plant.coulomb));
    INFO("cutoff " << cutoff << " Hz, condition " << id.condition);
    CHECK(id.names.size() == 10);  // uarm2 under gravity (docs/identification.md)
    CHECK(id.rows > 10000);
    CHECK(std::isfinite(id.condition));
    for (std::size_t j = 0; j < id.names.size(); ++j) {
      const auto k = static_cast<Eigen::Index>(j);
      const std::string& name = id.names[j];
      INFO(name << ": " << id.estimate[k] << " +- " << id.deviation[k] << ", truth " << truth[k]
                << ", spec " << id.prior[k]);
      // The inertial parameters within 1 %, friction within 5 % (the filter smears the torque's
      // Coulomb steps at the reversals); a first moment across the link, zero here, within 1 %
      // of the one along it (my1 beside mx1).
      const bool friction = name.rfind("fv", 0) == 0 || name.rfind("fc", 0) == 0;
      double scale = std::abs(truth[k]);
      if (name.rfind("my", 0) == 0)
        for (std::size_t a = 0; a < id.names.size(); ++a)
          if (id.names[a].rfind("mx" + name.substr(2, 1), 0) == 0)
            scale = std::abs(truth[static_cast<Eigen::Index>(a)]);
      CHECK(std::abs(id.estimate[k] - truth[k]) <= (friction ? 0.05 : 0.01) * scale);
      CHECK(id.deviation[k] >= 0);
    }
    CHECK(id.validation_error < 0.01);
  }
}

TEST_CASE("predicted_torques with the plant's base parameters gives its logged torques",
          "[identify]") {
  // No filter on the noise-free log: the edges are 2 samples; joint 1's prediction, the mean of
  // the two torques held over its acceleration's span, within 1 % of the logged (rms), and the
  // free passive joint's, whose torque is zero, within 1 % of joint 1's.
  const Plant plant;
  const io::CsvTable table = plant_log(plant, 4.0, false, 0.5);
  const LogSamples log = log_samples(table, ident_spec());
  auto model = model::make_numeric_model(ident_spec(), model::Params::from_spec(ident_spec()));
  const coupling::BaseParameters base = model_base_parameters(*model);
  const Eigen::VectorXd truth =
      base.of(model::parameter_vector(plant.params, plant.viscous, plant.coulomb));
  IdentificationOptions o;
  o.cutoff_hz = 0;
  o.min_speed = 0;
  const TorquePrediction p = predicted_torques(*model, base, truth, log, o);
  const Eigen::Index m = log.q.rows() - 4;
  REQUIRE(p.t.size() == m);
  REQUIRE(p.logged.rows() == m);
  REQUIRE(p.predicted.rows() == m);
  CHECK(p.t[0] == table.at(2, 0));
  CHECK(p.t[m - 1] == table.at(static_cast<std::size_t>(m + 1), 0));
  CHECK(p.logged.col(0).cwiseEqual(log.tau.col(0).segment(2, m)).all());
  const double norm = p.logged.col(0).norm();
  CHECK((p.predicted.col(0) - p.logged.col(0)).norm() <= 0.01 * norm);
  CHECK(p.predicted.col(1).norm() <= 0.01 * norm);
}

TEST_CASE("identify names the base parameters a braked passive joint leaves unexcited",
          "[identify]") {
  const Plant plant;
  // Joint 2 braked throughout: its rows are dropped and link 2's own parameters (its first
  // moments and inertia, its friction) are not determined.
  const std::vector<io::CsvTable> logs{plant_log(plant, 3.0, true, 0.0)};
  CHECK_THROWS_WITH(identify_plant(plant, logs, nullptr, {}),
                    Catch::Contains("plant.csv: the logs do not excite every base parameter") &&
                        Catch::Contains("fv2") && Catch::Contains("fc2"));
}

TEST_CASE("log_samples names the file and the column a log lacks, and refuses short logs",
          "[identify]") {
  const Plant plant;
  io::CsvTable log = plant_log(plant, 0.1, false, 0.0);
  io::CsvTable renamed = log;
  renamed.columns[5] = "torque_q1";
  CHECK_THROWS_WITH(log_samples(renamed, ident_spec()),
                    Catch::Contains("plant.csv: no column 'tau_q1'"));
  io::CsvTable short_log = log;
  short_log.values.resize(2 * log.columns.size());
  CHECK_THROWS_WITH(log_samples(short_log, ident_spec()), Catch::Contains("2 samples"));
  // 101 samples: too few for the 20 Hz filter's edges (2 x 102) and the differences.
  auto model = model::make_numeric_model(ident_spec(), model::Params::from_spec(ident_spec()));
  CHECK_THROWS_WITH(identify(*model, {log_samples(log, ident_spec())}, nullptr, {},
                             Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)),
                    Catch::Contains("101 samples, fewer than"));
  io::CsvTable jump = log;
  jump.values[3 * log.columns.size()] += 0.5e-3;  // t of the fourth sample
  CHECK_THROWS_WITH(
      log_samples(jump, ident_spec()),
      Catch::Contains("plant.csv:5: column 't'") && Catch::Contains("the samples must be uniform"));
}

namespace {

// `table` without its rows [first, first + count): samples a real-clock run missed.
io::CsvTable without_rows(io::CsvTable table, std::size_t first, std::size_t count) {
  const std::size_t c = table.columns.size();
  const auto at = [&](std::size_t row) {
    return table.values.begin() + static_cast<long>(row * c);
  };
  table.values.erase(at(first), at(first + count));
  return table;
}

}  // namespace

TEST_CASE("a log is cut at its missed samples and identified piece by piece", "[identify]") {
  const Plant plant;
  const io::CsvTable whole = plant_log(plant, 8.0, false, 0.0);
  // 5 samples missed at row 3000, 2 at 6000; 2 more at 6100 leave a piece of 98 samples between,
  // too short for the 20 Hz filter's edges (2 x 102 and 3): left out.
  const io::CsvTable cut =
      without_rows(without_rows(without_rows(whole, 6100, 2), 6000, 2), 3000, 5);
  const LogSamples s = log_samples(cut, ident_spec());
  CHECK(s.pieces == std::vector<Eigen::Index>{0, 3000, 5995, 6093});
  CHECK(s.missed == 9);
  CHECK(s.q.rows() == static_cast<Eigen::Index>(cut.rows()));
  CHECK(s.t[3000] == whole.at(3005, 0));
  IdentificationOptions o;
  o.cutoff_hz = 20;
  const Identification id = identify_plant(plant, {cut}, nullptr, o);
  CHECK(id.short_samples == 98);
  const Eigen::VectorXd truth =
      id.base.of(model::parameter_vector(plant.params, plant.viscous, plant.coulomb));
  for (std::size_t j = 0; j < id.names.size(); ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    const std::string& name = id.names[j];
    INFO(name << ": " << id.estimate[k] << ", truth " << truth[k]);
    // As from the whole log: the inertial parameters within 1 %, friction within 5 %, and a
    // moment across the link (zero) within 1 % of link 1's along it.
    const bool friction = name.rfind("fv", 0) == 0 || name.rfind("fc", 0) == 0;
    const double scale = name.rfind("my", 0) == 0 ? std::abs(truth[0]) : std::abs(truth[k]);
    CHECK(std::abs(id.estimate[k] - truth[k]) <= (friction ? 0.05 : 0.01) * scale);
  }
  // A step that is not a whole number of periods is refused; so is a log of short pieces only.
  io::CsvTable odd = cut;
  odd.values[3000 * odd.columns.size()] -= 0.5e-3;  // 5.5 periods after the row before
  CHECK_THROWS_WITH(log_samples(odd, ident_spec()),
                    Catch::Contains("plant.csv:3002: column 't'") &&
                        Catch::Contains("nor a whole number of them"));
  const io::CsvTable shreds =
      without_rows(without_rows(plant_log(plant, 0.3, false, 0.0), 200, 2), 100, 2);
  auto model = model::make_numeric_model(ident_spec(), model::Params::from_spec(ident_spec()));
  CHECK_THROWS_WITH(identify(*model, {log_samples(shreds, ident_spec())}, nullptr, o,
                             Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)),
                    Catch::Contains("no piece between its missed samples has the 207 samples"));
}

TEST_CASE("applied_ is the torque held before its row: a row takes the next row's", "[identify]") {
  // underact uarm's applied_NAME is what the actuators report at the start of the arm's cycle,
  // the torque held over the period before; tau_NAME (and simulate's) is held over the next.
  const Plant plant;
  const io::CsvTable commanded = plant_log(plant, 0.5, false, 0.0);
  io::CsvTable reported = commanded;
  const std::size_t c = reported.columns.size(), tau = 5;
  reported.columns[tau] = "applied_q1";
  for (std::size_t k = reported.rows(); k-- > 1;)
    reported.values[k * c + tau] = reported.values[(k - 1) * c + tau];
  reported.values[tau] = 0.0;  // before the run: nothing applied yet
  const LogSamples a = log_samples(commanded, ident_spec()),
                   b = log_samples(reported, ident_spec());
  const Eigen::Index m = a.q.rows();
  REQUIRE(b.q.rows() == m - 1);  // the last row has no next
  CHECK(b.q == a.q.topRows(m - 1));
  CHECK(b.tau == a.tau.topRows(m - 1));
  CHECK(b.pieces == std::vector<Eigen::Index>{0});
}

TEST_CASE("the zero-phase filter has no phase lag and the Butterworth's squared gain",
          "[identify]") {
  const double dt = 1e-3, fc = 20.0;
  const int m = 20000;
  for (const double f : {2.0, 20.0, 60.0}) {
    Eigen::MatrixXd x(m, 1);
    for (int k = 0; k < m; ++k) x(k, 0) = std::sin(2 * M_PI * f * k * dt);
    Eigen::MatrixXd y = x;
    zero_phase_lowpass(y, dt, fc);
    // Away from the edges: y = g x, g = 1 / (1 + (f_w / fc)^4) with the bilinear transform's
    // warped frequency tan(pi f dt) / tan(pi fc dt) in place of f / fc; no phase.
    const double w = std::tan(M_PI * f * dt) / std::tan(M_PI * fc * dt);
    const double gain = 1.0 / (1.0 + std::pow(w, 4));
    const auto mid = y.middleRows(5000, 10000), xin = x.middleRows(5000, 10000);
    INFO("f = " << f << " Hz");
    CHECK((mid - gain * xin).cwiseAbs().maxCoeff() <= 1e-6);
  }
}

TEST_CASE("the spec under the logs' gravity, and the spec's friction as the prior", "[identify]") {
  const description::RobotSpec& spec = ident_spec();
  CHECK(spec_under_gravity(spec, {}).gravity == spec.gravity);
  const description::RobotSpec flat = spec_under_gravity(spec, {0.0, 0.0});
  CHECK(flat.gravity == std::array<double, 2>{0.0, 0.0});
  CHECK(flat.joints.size() == spec.joints.size());
  CHECK_THROWS_WITH(spec_under_gravity(spec, {0.0, 0.0, -9.81}),
                    "expected 2 values for the planar arm 'uarm2', got 3");
  CHECK_THROWS_WITH(spec_under_gravity(spec, {0.0, NAN}), Catch::Contains("is not a number"));
  description::RobotSpec rubbing = spec;
  rubbing.joints[1].friction.viscous = 0.02;
  rubbing.joints[0].friction.coulomb = 0.3;
  const auto [viscous, coulomb] = spec_friction(rubbing);
  CHECK(viscous[1] == 0.02);
  CHECK(coulomb[0] == 0.3);
  CHECK(viscous[0] == spec.joints[0].friction.viscous);
}
