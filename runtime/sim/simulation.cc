#include "runtime/sim/simulation.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "description/units.h"
#include "runtime/control/controller_factory.h"
#include "runtime/io/csv.h"
#include "runtime/sim/diagnosis.h"
#include "runtime/sim/gain_matching.h"
#include "runtime/sim/log_columns.h"

namespace underact::sim {

std::unique_ptr<Plant> make_plant(const Scenario& sc, int substeps) {
  model::Params truth = plant_params(sc);  // delta_on: plant scales the true arm (§5)
  truth.gravity = sc.plant_gravity;  // the tilt is the plant's; the controller does not know it
  PlantConfig cfg{sc.friction, sc.torque_limit, sc.disturbance,
                  substeps > 0 ? substeps : sc.substeps};
  return std::make_unique<Plant>(model::make_model(sc.robot, truth, sc.backend), std::move(cfg));
}

std::unique_ptr<model::ArmModel> make_controller_model(const Scenario& sc) {
  // Uncertainty (§5): delta_on: controller scales the model's masses and inertias.
  return model::make_model(sc.robot, controller_params(sc), sc.backend);
}

int TrajectoryLog::column(const std::string& name) const {
  for (int c = 0; c < static_cast<int>(columns.size()); ++c)
    if (columns[c] == name) return c;
  return -1;
}

Simulation::Simulation(const Scenario& sc, PidTuning tuning)
    : scenario_(sc),
      gain_scale_(std::isnan(tuning.gain_scale) ? sc.controller.gain_scale : tuning.gain_scale),
      matched_peak_torque_(tuning.matched_peak_torque),
      measurement_(sc.measurement, sc.robot.dof()),
      actuation_(sc.actuation, sc.robot.actuated_count()),
      measuring_(sc.measurement.active()),
      actuating_(sc.actuation.active()) {
  plant_ = make_plant(scenario_);
  const model::Partition& part = plant_->model().partition();
  q_read_.resize(part.n);
  qd_read_.resize(part.n);
  tau_out_.resize(part.r());
  steps_ = std::lround(scenario_.duration / scenario_.period);
  LogColumns cols(LogColumns::joint_names(scenario_.robot), part);
  cols.time_and_state().actuated("tau_").surfaces().passive("brake_").passive("hold_").tip();
  if (scenario_.controller.cartesian())
    cols.task_references();
  else
    cols.joints("ref_");
  log_.columns = cols.names();
  log_.rows.resize(steps_ / scenario_.log_every + 2, static_cast<int>(log_.columns.size()));
  q_.resize(part.n);
  qd_.resize(part.n);
  x_.resize(3);
  lower_ = Eigen::VectorXd::Constant(part.n, -std::numeric_limits<double>::infinity());
  upper_ = Eigen::VectorXd::Constant(part.n, std::numeric_limits<double>::infinity());
  if (scenario_.stop_at_joint_limits)
    for (int i = 0; i < part.n; ++i)
      if (const auto& lim = scenario_.robot.joints[i].limits)
        lower_[i] = (*lim)[0], upper_[i] = (*lim)[1];
  reset();
}

void Simulation::reset() {
  plant_->reset(0.0, scenario_.q0, scenario_.qd0);
  controller_ = control::make_controller(scenario_.controller, make_controller_model(scenario_),
                                         scenario_.q0, gain_scale_);
  measurement_.reset();
  actuation_.reset();
  step_ = 0;
  log_.count = 0;
  limit_ = JointLimitHit{};
  finished_ = false;
  metrics_.reset(plant_->model().partition(),
                 scenario_.controller.braking()
                     ? std::optional<control::BrakeThresholds>(scenario_.controller.brake)
                     : std::nullopt);
}

void Simulation::control_at(double t, bool measured) noexcept {
  q_ = plant_->q();
  qd_ = plant_->qd();
  if (measuring_ && measured) {
    measurement_.measure(q_, qd_, q_read_, qd_read_);
    controller_->step(t, q_read_, qd_read_, scenario_.period);
  } else {
    controller_->step(t, q_, qd_, scenario_.period);
  }
  const std::vector<char>& cmd = controller_->brakes();
  metrics_.observe_brakes(t, cmd);
  plant_->set_brakes(cmd);
}

void Simulation::log_row(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) noexcept {
  if (log_.count >= log_.rows.rows()) return;
  const int n = static_cast<int>(q.size());
  const model::Partition& part = plant_->model().partition();
  const int r = part.r(), p = part.p();
  auto row = log_.rows.row(log_.count++);
  int c = 0;
  row[c++] = t;
  row.segment(c, n) = q.transpose(), c += n;
  row.segment(c, n) = qd.transpose(), c += n;
  row.segment(c, r) = plant_->applied_torque().transpose(), c += r;
  row.segment(c, r) = controller_->surface().transpose(), c += r;
  for (int k = 0; k < p; ++k) row[c++] = plant_->brakes()[k] ? 1.0 : 0.0;
  row.segment(c, p) = plant_->holding_torque().transpose(), c += p;
  row.segment(c, 3) = x_.transpose(), c += 3;
  const Eigen::VectorXd& ref = controller_->reference();
  row.segment(c, ref.size()) = ref.transpose();
}

void Simulation::update_metrics(double t) noexcept {
  const Eigen::VectorXd& e = controller_->error();
  const bool cart = controller_->cartesian();
  metrics_.observe_error(t, e.size() ? e.cwiseAbs().maxCoeff() : 0.0,
                         cart ? scenario_.task_tolerance : scenario_.angle_tolerance, cart);
  metrics_.observe_joints(q_);
  if (scenario_.controller.braking()) metrics_.observe_brake_window(e, qd_);
}

void Simulation::step() noexcept {
  if (done()) return;
  const double t = step_ * scenario_.period;
  control_at(t);
  update_metrics(t);
  plant_->tip(x_);
  metrics_.observe_command(controller_->tau(), plant_->config().torque_limit);
  if (actuating_) {
    actuation_.apply(controller_->tau(), tau_out_);
    plant_->step(tau_out_, scenario_.period);
  } else {
    plant_->step(controller_->tau(), scenario_.period);
  }
  metrics_.observe_torques(plant_->applied_torque(), plant_->holding_torque());
  if (step_ % scenario_.log_every == 0) log_row(t, q_, qd_);
  ++step_;
  check_joint_limits(step_ * scenario_.period);
}

void Simulation::check_joint_limits(double t) noexcept {
  const auto q = plant_->q();
  for (int i = 0; i < q.size(); ++i) {
    const bool below = q[i]<lower_[i], above = q[i]> upper_[i];
    if (!below && !above) continue;
    const description::JointSpec& j = scenario_.robot.joints[i];
    limit_.prismatic =
        j.spatial.type == description::JointType::prismatic && scenario_.robot.spatial;
    const double unit = limit_.prismatic ? 1.0 : kDegPerRad;
    limit_.time_s = t;
    limit_.position = q[i] * unit;
    limit_.limit = (below ? lower_[i] : upper_[i]) * unit;
    limit_.index = i;
    return;
  }
}

void Simulation::finish() noexcept {
  if (finished_) return;
  finished_ = true;
  const double t = step_ * scenario_.period;
  control_at(t, false);  // the final errors of the true state, not of a measurement
  update_metrics(t);
  plant_->tip(x_);
  log_row(t, q_, qd_);
}

void Simulation::run() {
  reset();
  while (!done()) step();
  finish();
}

RunSummary Simulation::summary() const {
  RunSummary s;
  s.scenario = scenario_.name;
  s.controller = controller_name(scenario_.controller.type);
  s.backend = plant_->model().backend();
  s.delta = scenario_.delta;
  s.brake_times_s = metrics_.brake_times();
  s.duration_s = step_ * scenario_.period;
  s.settle_time_s = metrics_.settle_time(s.duration_s, scenario_.period);
  // The braking sequence is part of the paper's joint-space task only (not of the Cartesian
  // one, nor of the LQR's balancing, which leaves the passive joints free).
  const bool cart = controller_->cartesian();
  s.converged = finished_ && !limit_.reached() && metrics_.settled(s.duration_s) &&
                (!scenario_.controller.braking() || metrics_.all_braked());
  s.joint_limit = limit_;
  if (limit_.reached()) s.joint_limit.joint = scenario_.robot.joints[limit_.index].name;
  const Eigen::VectorXd& e = controller_->error();
  if (cart) {
    s.final_task_error_m = e;
    s.max_task_error_m = metrics_.max_task_error();
  } else {
    s.final_error_deg = e * kDegPerRad;
    for (int i = 0; i < e.size(); ++i)  // a spatial arm's prismatic joint: metres
      if (scenario_.robot.spatial &&
          scenario_.robot.joints[i].spatial.type == description::JointType::prismatic)
        s.final_error_deg[i] = e[i];
  }
  s.max_abs_torque = metrics_.max_abs_torque();
  s.max_abs_holding_torque = metrics_.max_abs_holding_torque();
  s.singular_steps = controller_->singular_steps();
  if (scenario_.controller.pid_law()) s.gain_scale = gain_scale_;
  s.matched_peak_torque = matched_peak_torque_;
  metrics_.fill(s, scenario_.period);
  if (!s.converged)
    s.diagnosis = diagnose(s, scenario_.controller.type == control::ControllerType::lqr
                                  ? balancing_context(scenario_.robot)
                                  : diagnosis_context(scenario_.robot, scenario_.params, !cart));
  return s;
}

std::unique_ptr<Simulation> run_scenario(const Scenario& sc) {
  if (sc.match_peak_torque) {
    Simulation vsc(*sc.match_peak_torque);
    vsc.run();
    const double target = vsc.summary().peak_torque();
    // §5 of the paper: the PID saturated at the VSC's peak torque, at the smallest gain scale of
    // the growing branch that reaches it (runtime/sim/gain_matching.h).
    const Scenario pid = saturated_at(sc, target);
    const GainMatch m = match_peak_torque(pid, target);
    if (!m.matched)
      throw std::runtime_error(fmt::format(
          "{}: no PID gain scale reaches the peak torque {:.6g} N·m of {}: searched scales {:.6g} "
          "to {:.6g}, peak torques {:.6g} and {:.6g} N·m (the PID's own torque_limit is {:.6g} "
          "N·m)",
          sc.file, target, sc.match_peak_torque->name, m.searched_from, m.searched_to, m.peak_from,
          m.peak_to, sc.torque_limit.maxCoeff()));
    auto sim = std::make_unique<Simulation>(pid, PidTuning{m.gain_scale, target});
    sim->run();
    return sim;
  }
  auto sim = std::make_unique<Simulation>(sc);
  sim->run();
  return sim;
}

void write_trajectory_csv(std::ostream& out, const TrajectoryLog& log) {
  out << io::csv_header(log.columns);
  fmt::memory_buffer buf;
  for (int i = 0; i < log.count; ++i) {
    buf.clear();
    const Eigen::RowVectorXd row = log.rows.row(i);
    io::append_csv_row(buf, row.data(), static_cast<int>(row.size()));
    out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  }
}

}  // namespace underact::sim
