// One U-ARM experiment on the real-time controller: assembles the hardware (the virtual U-ARM),
// the state table, the modules (encoder, arm, actuator, watchdog, logger) and the executive,
// runs the controlled phase, latches the safe state, and reports summary.json (the keys of
// docs/scenario.md plus timing, safety and the virtual arm's true final state).
//
//   modules and the state table (one writer per variable):
//     plant    (virtual arm, 10 kHz)  integrates the true arm; its registers are the hardware
//     encoder  (2 kHz)   counts -> q, filtered qdot        writes joint_state
//     arm      (1 kHz)   VSC + braking sequence (20)/(21), or an exciting run's tracker
//                        (brakes released)                 reads joint_state, writes arm_command
//     actuator (2 kHz)   saturation, DAC counts, brakes    reads arm_command, writes
//     actuator_output watchdog (1 kHz)   heartbeats, stale data, signals   latches the safety gate
//     logger   (50 Hz)   drains the log ring to the CSV
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "runtime/hw/virtual_uarm.h"
#include "runtime/io/json.h"
#include "runtime/rt/actuator_module.h"
#include "runtime/rt/arm_module.h"
#include "runtime/rt/encoder_module.h"
#include "runtime/rt/executive.h"
#include "runtime/rt/experiment_config.h"
#include "runtime/rt/log_ring.h"
#include "runtime/rt/logger_module.h"
#include "runtime/rt/plant_module.h"
#include "runtime/rt/safety_gate.h"
#include "runtime/rt/state_table.h"
#include "runtime/rt/watchdog_module.h"
#include "runtime/sim/run_summary.h"

namespace underact::rt {

struct ExperimentResult {
  /// What the simulator reports too (sim/run_summary.h): brake times as commanded by the arm
  /// module, settling, the final error as measured by the encoders, the peak torques as sent to
  /// the amplifiers, the controlled phase's length.
  sim::RunSummary summary;
  std::string hardware = "virtual", clock;
  std::vector<double> brake_engaged_s;   ///< when the virtual brake actually held
  Eigen::VectorXd true_final_error_deg;  ///< q^d - q of the virtual arm's true state
  Fault fault = Fault::none;             ///< why the safe state was latched
  std::string fault_detail;
  double safe_at_s = 0.0;
  bool safe_state = false;           ///< the arm ended with zero torque and every brake on
  Eigen::VectorXd final_torque;      ///< what the virtual arm applied last (r)
  std::vector<double> final_brakes;  ///< the virtual brakes at the end (p)
  std::vector<TaskTiming> timing;
  bool mlockall = false;
  long log_rows = 0, log_dropped = 0;
};

struct ExperimentOptions {
  ClockMode clock = ClockMode::real;
  double duration = 0.0;                          ///< > 0 overrides the experiment's
  const std::atomic<int>* stop_signal = nullptr;  ///< SIGINT/SIGTERM number, 0 while running
};

/// Everything one experiment runs: the virtual arm, the state table, the safety gate, the log
/// ring, the modules and the executive with their tasks, wired together. Tests drive the
/// modules' cycles directly through it.
class UarmRig {
 public:
  /// `duration`: the controlled phase, s; `log`: where the logger writes the CSV.
  UarmRig(const ExperimentConfig& config, double duration, std::FILE* log,
          const std::atomic<int>& stop_signal);

  /// Runs the executive until the safe state has been held for safe_hold, then reports.
  ExperimentResult run(ClockMode clock);

  hw::VirtualUarm& hardware() { return *hw_; }
  StateTable& table() { return table_; }
  SafetyGate& gate() { return *gate_; }
  EncoderModule& encoder() { return *encoder_; }
  ArmModule& arm() { return *arm_; }
  ActuatorModule& actuator() { return *actuator_; }
  WatchdogModule& watchdog() { return *watchdog_; }
  LoggerModule& logger() { return *logger_; }
  Executive& executive() { return exec_; }

 private:
  const ExperimentConfig& cfg_;
  double duration_;
  std::vector<std::string> names_;
  std::unique_ptr<hw::VirtualUarm> hw_;
  std::unique_ptr<PlantModule> plant_;
  StateTable table_;
  std::unique_ptr<SafetyGate> gate_;
  LogRing ring_;
  std::unique_ptr<EncoderModule> encoder_;
  std::unique_ptr<ArmModule> arm_;
  std::unique_ptr<ActuatorModule> actuator_;
  std::unique_ptr<LoggerModule> logger_;
  Executive exec_;
  std::unique_ptr<WatchdogModule> watchdog_;
};

/// Runs the experiment, writing the log CSV to `log` (open for writing). Throws
/// std::runtime_error if the log cannot be written.
ExperimentResult run_experiment(const ExperimentConfig& config, const ExperimentOptions& options,
                                std::FILE* log);

/// summary.json of a run: the simulator's keys (sim::to_json), then the real-time ones.
io::Json to_json(const ExperimentResult& r);

}  // namespace underact::rt
