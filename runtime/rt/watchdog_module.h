// The watchdog: a high-priority periodic module that latches the safe state (safety_gate.h)
//  - when a monitored module has not completed a cycle for `timeout` seconds (a stall, or a
//    module that keeps missing its deadlines),
//  - when the encoder's joint state is older than `stale` seconds,
//  - when a stop is requested (SIGINT, SIGTERM: the signal number in `stop_signal`),
//  - at `end_time` (the end of the run: Fault::shutdown),
// and, once latched, re-asserts the safe command every cycle.
#pragma once

#include <atomic>
#include <vector>

#include "runtime/rt/executive.h"
#include "runtime/rt/module.h"
#include "runtime/rt/safety_gate.h"
#include "runtime/rt/state_table.h"

namespace underact::rt {

struct WatchdogConfig {
  double timeout = 0.05;  ///< s without a completed cycle of a monitored module
  double stale = 0.05;    ///< s: maximum age of the joint state
  double end_time = 1e300;
};

class WatchdogModule final : public Module {
 public:
  /// `monitored`: task indices of `executive`; `stop_signal`: 0 while running, else the signal.
  WatchdogModule(const Executive& executive, std::vector<int> monitored, SafetyGate& gate,
                 const StateTable& table, const std::atomic<int>& stop_signal,
                 WatchdogConfig config);
  const char* name() const noexcept override { return "watchdog"; }
  void cycle(double t) noexcept override;

 private:
  const Executive& executive_;
  std::vector<int> monitored_;
  SafetyGate& gate_;
  StateTable::Reader joint_state_;
  const std::atomic<int>& stop_signal_;
  WatchdogConfig config_;
  double x_[StateTable::kMaxWidth];
};

}  // namespace underact::rt
