// The encoder module (§6): reads the encoder counts, converts them to joint angles
// q_i = counts_i x radians_per_count_i, estimates qdot by a backward difference through a
// first-order low-pass filter (cut-off f_c: qdot += a (dq/dt - qdot), a = dt / (dt + 1/(2 pi f_c)))
// and writes (q, qdot) to the table variable "joint_state" (2n values), stamped with its cycle.
// A failed hardware read publishes nothing, so the data go stale and the watchdog trips.
#pragma once

#include <array>
#include <cstdint>

#include "runtime/hw/hardware_interface.h"
#include "runtime/rt/module.h"
#include "runtime/rt/state_table.h"

namespace underact::rt {

class EncoderModule final : public Module {
 public:
  static constexpr const char* kJointState = "joint_state";
  static constexpr int kMax = hw::kMaxJoints;

  /// Declares "joint_state" in `table`. Throws std::invalid_argument on a bad cut-off or n > 8.
  EncoderModule(hw::HardwareInterface& hardware, StateTable& table, double cutoff_hz);
  const char* name() const noexcept override { return "encoder"; }
  void cycle(double t) noexcept override;

 private:
  hw::HardwareInterface& hw_;
  StateTable::Writer out_;
  int n_;
  double tau_f_;  // 1 / (2 pi f_c)
  bool primed_ = false;
  double t_prev_ = 0.0;
  std::array<std::int64_t, kMax> counts_{};
  std::array<double, kMax> q_prev_{};
  std::array<double, 2 * kMax> x_{};  // q, qdot
};

}  // namespace underact::rt
