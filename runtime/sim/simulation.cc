#include "runtime/sim/simulation.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "runtime/control/cartesian_controller.h"
#include "runtime/control/joint_controller.h"
#include "runtime/control/pid.h"
#include "runtime/control/vsc.h"
#include "runtime/report/json.h"
#include "runtime/sim/gain_matching.h"

namespace underact::sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::unique_ptr<control::AccelerationLaw> make_law(const Scenario& sc, bool braked,
                                                   double gain_scale) {
  if (is_pid(sc.controller))
    return std::make_unique<control::PidLaw>((braked ? sc.pid_braked : sc.pid).scaled(gain_scale));
  return std::make_unique<control::VscLaw>(braked ? sc.vsc_braked : sc.vsc);
}

}  // namespace

std::unique_ptr<Plant> make_plant(const Scenario& sc, int substeps) {
  Params truth = sc.params;
  truth.gravity = sc.plant_gravity;  // the tilt is the plant's; the controller does not know it
  PlantConfig cfg{sc.friction, sc.torque_limit, sc.disturbance, substeps > 0 ? substeps : sc.substeps};
  return std::make_unique<Plant>(make_model(sc.robot, truth), std::move(cfg));
}

std::unique_ptr<control::Controller> make_controller(const Scenario& sc, double gain_scale) {
  if (std::isnan(gain_scale)) gain_scale = sc.gain_scale;
  // Uncertainty (§5): the controller's masses and inertias are delta times the true ones.
  std::unique_ptr<ArmModel> model = make_model(sc.robot, sc.params.scaled(sc.delta));
  std::vector<control::Reference> refs = sc.references;
  if (is_cartesian(sc.controller)) {
    Eigen::VectorXd x0(3);
    std::unique_ptr<ArmModel> kin = make_model(sc.robot, sc.params);
    kin->tip(sc.q0, x0);
    for (int k = 0; k < static_cast<int>(refs.size()); ++k) refs[k].anchor(x0[sc.robot.cartesian[k]]);
    return std::make_unique<control::CartesianController>(std::move(model), std::move(refs),
                                                          make_law(sc, false, gain_scale));
  }
  for (int i = 0; i < static_cast<int>(refs.size()); ++i) refs[i].anchor(sc.q0[i]);
  return std::make_unique<control::JointController>(std::move(model), std::move(refs),
                                                    make_law(sc, false, gain_scale),
                                                    make_law(sc, true, gain_scale), sc.brake,
                                                    sc.wrap_after_brake);
}

int TrajectoryLog::column(const std::string& name) const {
  for (int c = 0; c < static_cast<int>(columns.size()); ++c)
    if (columns[c] == name) return c;
  return -1;
}

Simulation::Simulation(const Scenario& sc, double gain_scale)
    : scenario_(sc), gain_scale_(std::isnan(gain_scale) ? sc.gain_scale : gain_scale) {
  plant_ = make_plant(scenario_);
  controller_ = make_controller(scenario_, gain_scale_);
  const spec::RobotSpec& robot = scenario_.robot;
  const Partition& part = plant_->model().partition();
  const int n = robot.dof(), r = part.r(), p = part.p();
  steps_ = std::lround(scenario_.duration / scenario_.period);
  // Columns: t, q, qdot, tau, s, brakes, holding torques, tip, references.
  auto& cols = log_.columns;
  cols.push_back("t");
  for (const auto& j : robot.joints) cols.push_back(j.name);
  for (const auto& j : robot.joints) cols.push_back("qdot_" + j.name);
  for (int k : part.actuated) cols.push_back("tau_" + robot.joints[k].name);
  for (int k = 0; k < r; ++k) cols.push_back(fmt::format("s{}", k + 1));
  for (int k : part.passive) cols.push_back("brake_" + robot.joints[k].name);
  for (int k : part.passive) cols.push_back("hold_" + robot.joints[k].name);
  for (const char* c : {"x", "y", "phi"}) cols.push_back(c);
  if (controller_->cartesian())
    for (int c : part.cartesian) cols.push_back(fmt::format("ref_{}", spec::task_coordinate_name(c)));
  else
    for (const auto& j : robot.joints) cols.push_back("ref_" + j.name);
  log_.rows.resize(steps_ / scenario_.log_every + 2, static_cast<int>(cols.size()));
  q_.resize(n);
  qd_.resize(n);
  x_.resize(3);
  max_tau_.resize(r);
  max_hold_.resize(p);
  brake_times_.resize(p);
  reset();
}

void Simulation::reset() {
  plant_->reset(0.0, scenario_.q0, scenario_.qd0);
  controller_ = make_controller(scenario_, gain_scale_);
  step_ = 0;
  log_.count = 0;
  last_unsettled_ = 0.0;
  ever_unsettled_ = false;
  finished_ = false;
  std::fill(brake_times_.begin(), brake_times_.end(), kNaN);
  max_tau_.setZero();
  max_hold_.setZero();
  max_task_error_ = 0.0;
}

void Simulation::control_at(double t) noexcept {
  q_ = plant_->q();
  qd_ = plant_->qd();
  controller_->step(t, q_, qd_, scenario_.period);
  const std::vector<char>& cmd = controller_->brakes();
  for (int k = 0; k < static_cast<int>(cmd.size()); ++k)
    if (cmd[k] && !plant_->brakes()[k]) brake_times_[k] = t;
  plant_->set_brakes(cmd);
}

void Simulation::log_row(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) noexcept {
  if (log_.count >= log_.rows.rows()) return;
  const int n = static_cast<int>(q.size());
  const int r = static_cast<int>(max_tau_.size()), p = static_cast<int>(max_hold_.size());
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
  const double tol = cart ? scenario_.task_tolerance : scenario_.angle_tolerance;
  const double err = e.size() ? e.cwiseAbs().maxCoeff() : 0.0;
  if (cart) max_task_error_ = std::max(max_task_error_, err);
  if (!(err < tol)) {
    last_unsettled_ = t;
    ever_unsettled_ = true;
  }
}

void Simulation::step() noexcept {
  if (done()) return;
  const double t = step_ * scenario_.period;
  control_at(t);
  update_metrics(t);
  plant_->tip(x_);
  plant_->step(controller_->tau(), scenario_.period);
  max_tau_ = max_tau_.cwiseMax(plant_->applied_torque().cwiseAbs());
  max_hold_ = max_hold_.cwiseMax(plant_->holding_torque().cwiseAbs());
  if (step_ % scenario_.log_every == 0) log_row(t, q_, qd_);
  ++step_;
}

void Simulation::finish() noexcept {
  if (finished_) return;
  finished_ = true;
  const double t = step_ * scenario_.period;
  control_at(t);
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
  s.controller = controller_name(scenario_.controller);
  s.backend = plant_->model().backend();
  s.delta = scenario_.delta;
  s.brake_times_s = brake_times_;
  s.duration_s = step_ * scenario_.period;
  const bool settled = !ever_unsettled_ || last_unsettled_ < s.duration_s;
  s.settle_time_s = !ever_unsettled_ ? 0.0 : (settled ? last_unsettled_ + scenario_.period : kNaN);
  bool all_braked = true;  // the braking sequence is part of the joint-space task only
  if (!controller_->cartesian())
    for (double b : brake_times_) all_braked = all_braked && !std::isnan(b);
  s.converged = finished_ && settled && all_braked;
  const Eigen::VectorXd& e = controller_->error();
  if (controller_->cartesian()) {
    s.final_task_error_m = e;
    s.max_task_error_m = max_task_error_;
  } else {
    s.final_error_deg = e * (180.0 / M_PI);
  }
  s.max_abs_torque = max_tau_;
  s.max_abs_holding_torque = max_hold_;
  s.singular_steps = controller_->singular_steps();
  if (is_pid(scenario_.controller)) s.gain_scale = gain_scale_;
  s.matched_peak_torque = matched_peak_torque_;
  return s;
}

std::unique_ptr<Simulation> run_scenario(const Scenario& sc) {
  double gain_scale = kNaN, target = kNaN;
  if (sc.match_peak_torque) {
    Simulation vsc(*sc.match_peak_torque);
    vsc.run();
    target = vsc.summary().peak_torque();
    const GainMatch m = match_peak_torque(sc, target);
    if (!m.matched)
      throw std::runtime_error(fmt::format(
          "{}: no PID gain scale gives the peak torque {} N·m of {} (closest: {} N·m at scale {})",
          sc.file, target, sc.match_peak_torque->name, m.peak_torque, m.gain_scale));
    gain_scale = m.gain_scale;
  }
  auto sim = std::make_unique<Simulation>(sc, gain_scale);
  sim->set_matched_peak_torque(target);
  sim->run();
  return sim;
}

void write_trajectory_csv(std::ostream& out, const TrajectoryLog& log) {
  std::string line;
  for (std::size_t c = 0; c < log.columns.size(); ++c) line += (c ? "," : "") + log.columns[c];
  out << line << '\n';
  fmt::memory_buffer buf;
  for (int i = 0; i < log.count; ++i) {
    buf.clear();
    for (Eigen::Index c = 0; c < log.rows.cols(); ++c)
      fmt::format_to(std::back_inserter(buf), "{}{:.17g}", c ? "," : "", log.rows(i, c));
    buf.push_back('\n');
    out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  }
}

void write_summary_json(std::ostream& out, const RunSummary& s) {
  using json::number;
  std::string brakes = "[";
  for (std::size_t k = 0; k < s.brake_times_s.size(); ++k)
    brakes += (k ? "," : "") + number(s.brake_times_s[k]);
  brakes += "]";
  const bool cart = s.final_task_error_m.size() > 0;
  out << "{\n"
      << "  \"scenario\": " << json::string(s.scenario) << ",\n"
      << "  \"controller\": " << json::string(s.controller) << ",\n"
      << "  \"backend\": " << json::string(s.backend) << ",\n"
      << "  \"delta\": " << number(s.delta) << ",\n"
      << "  \"converged\": " << (s.converged ? "true" : "false") << ",\n"
      << "  \"brake_times_s\": " << brakes << ",\n"
      << "  \"settle_time_s\": " << number(s.settle_time_s) << ",\n"
      << "  \"final_error_deg\": " << (cart ? "null" : json::vector(s.final_error_deg)) << ",\n"
      << "  \"final_task_error_m\": " << (cart ? json::vector(s.final_task_error_m) : "null") << ",\n"
      << "  \"max_abs_torque\": " << json::vector(s.max_abs_torque) << ",\n"
      << "  \"max_task_error_m\": " << number(s.max_task_error_m) << ",\n"
      << "  \"max_abs_holding_torque\": " << json::vector(s.max_abs_holding_torque) << ",\n"
      << "  \"gain_scale\": " << number(s.gain_scale) << ",\n"
      << "  \"matched_peak_torque\": " << number(s.matched_peak_torque) << ",\n"
      << "  \"singular_steps\": " << s.singular_steps << ",\n"
      << "  \"duration_s\": " << number(s.duration_s) << "\n"
      << "}\n";
}

}  // namespace underact::sim
