#include "runtime/rt/uarm_experiment.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "description/units.h"
#include "runtime/control/controller_factory.h"
#include "runtime/hw/virtual_uarm.h"
#include "runtime/rt/actuator_module.h"
#include "runtime/rt/arm_module.h"
#include "runtime/rt/encoder_module.h"
#include "runtime/rt/log_ring.h"
#include "runtime/rt/logger_module.h"
#include "runtime/rt/rt_privileges.h"
#include "runtime/rt/state_table.h"
#include "runtime/rt/watchdog_module.h"
#include "runtime/sim/diagnosis.h"
#include "runtime/sim/simulation.h"

namespace underact::rt {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kLogCapacity = 1 << 14;  // records: 16 s of the arm at 1 kHz

std::string describe_fault(Fault f, int detail, const Executive& exec,
                           const std::vector<std::string>& names) {
  switch (f) {
    case Fault::stall:
      return fmt::format("module '{}' stalled", exec.timing()[detail].name);
    case Fault::position_limit:
      return fmt::format("joint {} beyond its position limit", names[detail]);
    case Fault::velocity_limit:
      return fmt::format("joint {} beyond its velocity limit", names[detail]);
    case Fault::non_finite:
      return detail ? "non-finite torque command" : "non-finite measurement";
    case Fault::signal:
      return fmt::format("signal {}", detail);
    case Fault::stale_encoder:
      return "encoder data stale";
    case Fault::shutdown:
      return "end of the run";
    case Fault::none:
      return "";
  }
  return "";
}

}  // namespace

UarmRig::UarmRig(const ExperimentConfig& cfg, double duration, std::FILE* log,
                 const std::atomic<int>& stop)
    : cfg_(cfg), duration_(duration), ring_(kLogCapacity) {
  const sim::Scenario& sc = cfg.scenario;
  for (const auto& j : sc.robot.joints) names_.push_back(j.name);
  hw_ = std::make_unique<hw::VirtualUarm>(sim::make_plant(sc, sc.substeps), sc.q0, cfg.virtual_arm);
  plant_ = std::make_unique<PlantModule>(*hw_);
  gate_ = std::make_unique<SafetyGate>(*hw_);
  encoder_ = std::make_unique<EncoderModule>(*hw_, table_, cfg.velocity_cutoff_hz);
  arm_ = std::make_unique<ArmModule>(
      control::make_joint_controller(sc.controller, sim::make_controller_model(sc), sc.q0,
                                     sc.controller.gain_scale),
      *gate_, table_, cfg.limits, ring_, 1.0 / cfg.arm.rate_hz, sc.angle_tolerance,
      cfg.brake_settle);
  actuator_ = std::make_unique<ActuatorModule>(*hw_, *gate_, table_, sc.torque_limit);
  arm_->connect(table_);
  logger_ = std::make_unique<LoggerModule>(ring_, log, arm_->log_columns(names_));
  encoder_->cycle(0.0);  // a first joint state before any module reads it

  // Added in the order the simulated clock runs simultaneous releases: world, sense, think, act.
  exec_.add(*plant_, 1.0 / cfg.plant.rate_hz, cfg.plant.priority);
  const int i_encoder = exec_.add(*encoder_, 1.0 / cfg.encoder.rate_hz, cfg.encoder.priority);
  const int i_arm = exec_.add(*arm_, 1.0 / cfg.arm.rate_hz, cfg.arm.priority);
  const int i_actuator = exec_.add(*actuator_, 1.0 / cfg.actuator.rate_hz, cfg.actuator.priority);
  WatchdogConfig wd = cfg.supervision;
  wd.end_time = duration;
  watchdog_ = std::make_unique<WatchdogModule>(
      exec_, std::vector<int>{i_encoder, i_arm, i_actuator}, *gate_, table_, stop, wd);
  exec_.add(*watchdog_, 1.0 / cfg.watchdog.rate_hz, cfg.watchdog.priority);
  exec_.add(*logger_, 1.0 / cfg.logger.rate_hz, cfg.logger.priority);
  if (!cfg.stall_task.empty()) {
    const int i = cfg.stall_task == "encoder" ? i_encoder
                  : cfg.stall_task == "arm"   ? i_arm
                                              : i_actuator;
    exec_.inject_stall(i, cfg.stall_at, cfg.stall_for);
  }
}

ExperimentResult UarmRig::run(ClockMode clock) {
  ExperimentResult res;
  if (clock == ClockMode::real) res.mlockall = lock_memory();
  SafetyGate& gate = *gate_;
  // The controlled phase, then the safe state held for safe_hold (so the brakes' delay has
  // passed and the log shows it). A backstop in the main thread latches the gate if the
  // watchdog itself never did.
  const double backstop = duration_ + 0.5;
  exec_.run(clock, [&](double t) {
    if (!gate.tripped() && t > backstop) gate.trip(Fault::shutdown, 0, t);
    return !(gate.tripped() && t >= gate.at() + cfg_.safe_hold);
  });
  gate.hold_safe();
  if (!logger_->flush()) throw std::runtime_error("cannot write the log");

  // The report.
  const sim::Scenario& sc = cfg_.scenario;
  const ArmMetrics& m = arm_->metrics();
  const model::Partition& part = arm_->controller().model().partition();
  const double arm_period = 1.0 / cfg_.arm.rate_hz;
  sim::RunSummary& s = res.summary;
  s.scenario = cfg_.name;
  s.controller = sim::controller_name(sc.controller.type);
  s.backend = arm_->controller().model().backend();
  s.delta = sc.delta;
  s.brake_times_s = m.run.brake_times();
  s.duration_s = m.last_t;
  s.settle_time_s = m.run.settle_time(m.last_t, arm_period);
  s.final_error_deg = m.final_error * kDegPerRad;
  s.max_abs_torque.resize(part.r());
  for (int k = 0; k < part.r(); ++k) s.max_abs_torque[k] = actuator_->max_abs_torque()[k];
  s.max_abs_holding_torque = Eigen::VectorXd::Constant(part.p(), kNaN);  // not measured
  s.singular_steps = arm_->controller().singular_steps();
  res.clock = clock == ClockMode::real ? "real" : "simulated";
  res.brake_engaged_s = hw_->brake_engaged_at();
  const hw::VirtualArmState truth = hw_->state();
  const Eigen::VectorXd& ref = arm_->controller().reference();
  res.true_final_error_deg.resize(part.n);
  for (int i = 0; i < part.n; ++i) res.true_final_error_deg[i] = (ref[i] - truth.q[i]) * kDegPerRad;
  res.final_torque.resize(part.r());
  bool zero = true, braked = true;
  for (int k = 0; k < part.r(); ++k) {
    res.final_torque[k] = truth.tau[k];
    zero = zero && truth.tau[k] == 0.0;
  }
  for (int k = 0; k < part.p(); ++k) {
    res.final_brakes.push_back(truth.brakes[k]);
    braked = braked && truth.brakes[k] == 1.0;
  }
  res.safe_state = zero && braked;
  res.fault = gate.fault();
  res.fault_detail = describe_fault(res.fault, gate.detail(), exec_, names_);
  res.safe_at_s = gate.at();
  s.converged =
      res.fault == Fault::shutdown && m.run.settled(m.last_t) && m.run.all_braked() && m.cycles > 0;
  m.run.fill(s, arm_period);
  // The actuator module saturates, at its own rate.
  for (int k = 0; k < part.r(); ++k)
    s.saturated_time_s[k] =
        static_cast<double>(actuator_->saturated_cycles()[k]) / cfg_.actuator.rate_hz;
  if (!s.converged) {
    s.diagnosis = sim::diagnose(s, sim::diagnosis_context(sc.robot, sc.params, true));
    if (res.fault != Fault::shutdown) s.diagnosis = res.fault_detail + "; " + s.diagnosis;
  }
  res.timing = exec_.timing();
  res.log_rows = logger_->rows();
  res.log_dropped = ring_.dropped();
  return res;
}

ExperimentResult run_experiment(const ExperimentConfig& cfg, const ExperimentOptions& opt,
                                std::FILE* log) {
  static const std::atomic<int> kNoSignal{0};
  UarmRig rig(cfg, opt.duration > 0.0 ? opt.duration : cfg.duration, log,
              opt.stop_signal ? *opt.stop_signal : kNoSignal);
  return rig.run(opt.clock);
}

io::Json to_json(const ExperimentResult& r) {
  io::Json j = sim::to_json(r.summary);
  auto list = [](const std::vector<double>& v) {
    io::Json a = io::Json::array();
    for (double x : v) a.push_back(io::number(x));
    return a;
  };
  j["hardware"] = r.hardware;
  j["clock"] = r.clock;
  j["brake_engaged_s"] = list(r.brake_engaged_s);
  j["true_final_error_deg"] = io::vector(r.true_final_error_deg);
  const bool fault = r.fault != Fault::shutdown && r.fault != Fault::none;
  io::Json& safety = j["safety"];
  safety["tripped"] = fault;
  safety["fault"] = fault_name(r.fault);
  safety["detail"] = r.fault_detail;
  safety["at_s"] = io::number(r.safe_at_s);
  safety["safe_state"] = r.safe_state;
  safety["final_torque"] = io::vector(r.final_torque);
  safety["final_brakes"] = list(r.final_brakes);
  j["mlockall"] = r.mlockall;
  j["log_rows"] = r.log_rows;
  j["log_dropped"] = r.log_dropped;
  io::Json& timing = j["timing"];
  timing = io::Json::object();
  for (const TaskTiming& t : r.timing) {
    io::Json& e = timing[t.name];
    e["period_s"] = io::number(t.period_s);
    e["priority"] = t.priority;
    e["sched_fifo"] = t.fifo;
    e["cycles"] = t.cycles;
    e["overruns"] = t.overruns;
    e["missed"] = t.missed;
    e["jitter_p50_us"] = io::number(t.jitter_p50_us);
    e["jitter_p99_us"] = io::number(t.jitter_p99_us);
    e["jitter_max_us"] = io::number(t.jitter_max_us);
  }
  return j;
}

}  // namespace underact::rt
