#include "runtime/rt/experiment_config.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "description/units.h"
#include "description/yaml_node.h"
#include "runtime/sim/yaml_values.h"

namespace underact::rt {

namespace {

using sim::Node;
constexpr double kMaxPlantRk4StepsPerS = 1e6;

std::vector<double> to_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

sim::Scenario load_scenario_at(const Node& n) {
  std::string text;
  const std::string path = n.read_named_file("scenario", text);
  return sim::parse_scenario(text, path);  // its own errors name its own lines
}

struct NamedTask {
  const char* key;
  TaskSchedule* task;
};

/// rates_hz and priorities: per module.
void read_schedule(const Node& root, ExperimentConfig& x) {
  const NamedTask tasks[] = {{"plant", &x.plant},       {"encoder", &x.encoder},
                             {"arm", &x.arm},           {"actuator", &x.actuator},
                             {"watchdog", &x.watchdog}, {"logger", &x.logger}};
  if (root.has("rates_hz")) {
    const Node rates = root["rates_hz"];
    rates.expect_map({}, {"plant", "encoder", "arm", "actuator", "watchdog", "logger"});
    for (const NamedTask& t : tasks)
      if (rates.has(t.key)) {
        const Node v = rates[t.key];
        t.task->rate_hz = v.as_positive();
        if (t.task->rate_hz > 100000.0 || t.task->rate_hz < 1.0)
          v.fail(fmt::format("must be within 1..100000 Hz, got {}", v.describe()));
      }
    if (rates.has("plant") && x.plant.rate_hz < 10000.0)
      rates["plant"].fail(fmt::format("the virtual arm runs at 10000 Hz or more, got {}",
                                      rates["plant"].describe()));
  }
  if (root.has("priorities")) {
    const Node pr = root["priorities"];
    pr.expect_map({}, {"plant", "encoder", "arm", "actuator", "watchdog", "logger"});
    for (const NamedTask& t : tasks)
      if (pr.has(t.key)) t.task->priority = sim::integer_in(pr[t.key], 0, 99);
  }
}

/// safety: the watchdog's limits and the joints' position and velocity limits.
void read_safety(const Node& root, ExperimentConfig& x) {
  const sim::Scenario& sc = x.scenario;
  const int n = sc.robot.dof();
  x.limits.lower = Eigen::VectorXd::Constant(n, -kPi);
  x.limits.upper = Eigen::VectorXd::Constant(n, kPi);
  x.limits.velocity = Eigen::VectorXd::Constant(n, 4.0 * kPi);
  if (root.has("safety")) {
    const Node s = root["safety"];
    s.expect_map({}, {"watchdog_timeout_s", "stale_encoder_s", "position_limit_deg",
                      "velocity_limit_deg_s", "safe_hold_s"});
    if (s.has("watchdog_timeout_s")) x.supervision.timeout = s["watchdog_timeout_s"].as_positive();
    if (s.has("stale_encoder_s")) x.supervision.stale = s["stale_encoder_s"].as_positive();
    if (s.has("safe_hold_s")) x.safe_hold = s["safe_hold_s"].as_positive();
    if (s.has("velocity_limit_deg_s"))
      x.limits.velocity =
          sim::read_scalar_or_vector(s["velocity_limit_deg_s"], n, sim::positive, kRadPerDeg);
    if (s.has("position_limit_deg")) {
      const Node pl = s["position_limit_deg"];
      pl.expect_sequence(n);
      for (int i = 0; i < n; ++i) {
        const Node pair = pl.at(i);
        pair.expect_sequence(2);
        x.limits.lower[i] = kRadPerDeg * pair.at(0).as_double();
        x.limits.upper[i] = kRadPerDeg * pair.at(1).as_double();
        if (!(x.limits.lower[i] < x.limits.upper[i]))
          pair.fail(fmt::format("needs lower < upper, got [{}, {}]", pair.at(0).describe(),
                                pair.at(1).describe()));
        if (!(sc.q0[i] > x.limits.lower[i] && sc.q0[i] < x.limits.upper[i]))
          pair.fail(fmt::format("the initial angle {}° is outside [{}, {}]", sc.q0[i] * kDegPerRad,
                                pair.at(0).describe(), pair.at(1).describe()));
      }
    }
  }
  const double slowest = std::max({1.0 / x.encoder.rate_hz, 1.0 / x.arm.rate_hz,
                                   1.0 / x.actuator.rate_hz, 1.0 / x.watchdog.rate_hz});
  // Where a timeout that does not fit the rates was set (or the root, for a default).
  auto safety_node = [&](const char* key) {
    return root.has("safety") && root["safety"].has(key) ? root["safety"][key] : root;
  };
  if (!(x.supervision.timeout > 2.0 * slowest))
    safety_node("watchdog_timeout_s")
        .fail(fmt::format("watchdog_timeout_s {} s must exceed two periods of the slowest "
                          "monitored module ({} s)",
                          x.supervision.timeout, 2.0 * slowest));
  if (!(x.supervision.stale > 2.0 / x.encoder.rate_hz))
    safety_node("stale_encoder_s")
        .fail(fmt::format("stale_encoder_s {} s must exceed two encoder periods ({} s)",
                          x.supervision.stale, 2.0 / x.encoder.rate_hz));
}

/// virtual_arm: the simulated board's encoders, DAC, brakes and physics steps.
void read_virtual_arm(const Node& root, ExperimentConfig& x) {
  const sim::Scenario& sc = x.scenario;
  const int n = sc.robot.dof(), r = sc.robot.actuated_count();
  hw::VirtualArmConfig& va = x.virtual_arm;
  va.plant_period_s = 1.0 / x.plant.rate_hz;
  va.counts_per_rev = std::vector<double>(n, 6283.0);
  va.full_scale_torque = std::vector<double>(r, 5.0);
  for (int k = 0; k < r; ++k)
    if (std::isfinite(sc.torque_limit[k])) va.full_scale_torque[k] = sc.torque_limit[k];
  int substeps = 2;
  if (root.has("virtual_arm")) {
    const Node v = root["virtual_arm"];
    v.expect_map({},
                 {"counts_per_rev", "dac_bits", "full_scale_torque", "brake_delay_s", "substeps"});
    if (v.has("counts_per_rev")) {
      va.counts_per_rev = to_std(sim::read_scalar_or_vector(v["counts_per_rev"], n, sim::positive));
      for (double c : va.counts_per_rev)
        if (c < 4.0 || c != std::floor(c))
          v["counts_per_rev"].fail(
              fmt::format("must be whole counts >= 4, got {}", v["counts_per_rev"].describe()));
    }
    if (v.has("dac_bits")) va.dac_bits = sim::integer_in(v["dac_bits"], 2, 24);
    if (v.has("full_scale_torque"))
      va.full_scale_torque =
          to_std(sim::read_scalar_or_vector(v["full_scale_torque"], r, sim::positive));
    if (v.has("brake_delay_s")) va.brake_delay_s = v["brake_delay_s"].as_non_negative();
    if (v.has("substeps")) {
      const Node s = v["substeps"];
      substeps = sim::integer_in(s, 1, 100);
      if (x.plant.rate_hz * substeps > kMaxPlantRk4StepsPerS)
        s.fail(
            fmt::format("the virtual arm would take more than {:g} RK4 steps per second "
                        "(plant rate {} Hz x substeps), got {}",
                        kMaxPlantRk4StepsPerS, x.plant.rate_hz, s.describe()));
    }
  }
  x.scenario.substeps = substeps;  // the virtual arm's RK4 steps per plant period
}

/// fault: {stall, at_s, for_s}, a drill.
void read_fault(const Node& root, ExperimentConfig& x) {
  if (!root.has("fault")) return;
  const Node f = root["fault"];
  f.expect_map({"stall", "at_s", "for_s"}, {});
  const Node s = f["stall"];
  x.stall_task = s.as_string();
  if (x.stall_task != "encoder" && x.stall_task != "arm" && x.stall_task != "actuator")
    s.fail(fmt::format("unknown module '{}' (one of: encoder, arm, actuator)", x.stall_task));
  x.stall_at = f["at_s"].as_non_negative(kMaxExperimentDuration);
  x.stall_for = f["for_s"].as_positive(kMaxExperimentDuration);
}

ExperimentConfig read_experiment(const Node& root) {
  root.expect_map({"scenario"}, {"name", "duration_s", "rates_hz", "priorities", "encoder",
                                 "safety", "virtual_arm", "fault", "brake_settle_s"});
  ExperimentConfig x;
  x.file = root.file();
  x.name = root.has("name") ? root["name"].as_folder_name()  // runs/NAME by default
                            : std::filesystem::path(x.file).stem().string();
  const Node sn = root["scenario"];
  x.scenario = load_scenario_at(sn);
  const sim::Scenario& sc = x.scenario;
  if (!sc.controller.braking() && sc.controller.type != control::ControllerType::trajectory)
    sn.fail(
        fmt::format("the U-ARM controller runs the joint-space laws with the braking "
                    "sequence (joint_vsc, joint_pid) or an exciting run's tracker (trajectory, "
                    "underact excite); '{}' is {}",
                    sn.as_string(), sim::controller_name(sc.controller.type)));
  // The real-time run has its own encoder and actuator models (`encoder`, the virtual arm's).
  if (sc.measurement.active() || sc.actuation.active())
    sn.fail(
        fmt::format("'{}' sets the simulation's measurement or actuation keys; the "
                    "real-time run has its own encoder and actuators (the experiment's "
                    "`encoder`)",
                    sn.as_string()));
  const int n = sc.robot.dof();
  if (n > hw::kMaxJoints)
    sn.fail(
        fmt::format("the real-time controller takes at most {} joints, got {}", hw::kMaxJoints, n));
  if (root.has("duration_s"))
    x.duration = root["duration_s"].as_positive(kMaxExperimentDuration);
  else if (sc.duration > kMaxExperimentDuration)
    sn.fail(
        fmt::format("the scenario's duration_s {} s exceeds the real-time limit of {} s: give "
                    "the experiment a duration_s",
                    sc.duration, kMaxExperimentDuration));
  else
    x.duration = sc.duration;
  read_schedule(root, x);
  if (root.has("encoder")) {
    const Node e = root["encoder"];
    e.expect_map({}, {"velocity_cutoff_hz"});
    if (e.has("velocity_cutoff_hz")) x.velocity_cutoff_hz = e["velocity_cutoff_hz"].as_positive();
  }
  if (root.has("brake_settle_s")) x.brake_settle = root["brake_settle_s"].as_non_negative();
  read_safety(root, x);
  read_virtual_arm(root, x);
  read_fault(root, x);
  return x;
}

}  // namespace

ExperimentConfig parse_experiment(const std::string& yaml, const std::string& file) {
  return read_experiment(description::parse_yaml(yaml, file));
}

ExperimentConfig load_experiment(const std::string& path) {
  return read_experiment(description::load_yaml_file(path));
}

}  // namespace underact::rt
