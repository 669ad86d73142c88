#include "runtime/rt/watchdog_module.h"

#include "runtime/rt/encoder_module.h"

namespace underact::rt {

WatchdogModule::WatchdogModule(const Executive& executive, std::vector<int> monitored,
                               SafetyGate& gate, const StateTable& table,
                               const std::atomic<int>& stop_signal, WatchdogConfig config)
    : executive_(executive),
      monitored_(std::move(monitored)),
      gate_(gate),
      joint_state_(table.reader(EncoderModule::kJointState)),
      stop_signal_(stop_signal),
      config_(config) {}

void WatchdogModule::cycle(double t) noexcept {
  if (gate_.tripped()) return gate_.hold_safe();
  if (const int sig = stop_signal_.load(std::memory_order_relaxed)) {
    gate_.trip(Fault::signal, sig, t);
    return;
  }
  for (int task : monitored_) {
    const double beat = executive_.monitor(task).heartbeat.load(std::memory_order_acquire);
    if (t - beat > config_.timeout) {
      gate_.trip(Fault::stall, task, t);
      return;
    }
  }
  if (t - joint_state_.read(x_) > config_.stale) {
    gate_.trip(Fault::stale_encoder, 0, t);
    return;
  }
  if (t >= config_.end_time) gate_.trip(Fault::shutdown, 0, t);
}

}  // namespace underact::rt
