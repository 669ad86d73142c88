// The actuator module (§6): reads the torque and brake commands of the arm module ("arm_command")
// and sends them to the hardware through the safety gate: tau saturated at the actuator's limit,
// converted to DAC counts (rounded, clamped to the DAC's range). A non-finite torque trips the
// gate. Writes what it sent to "actuator_output" (r applied torques, r DAC counts).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "runtime/hw/hardware_interface.h"
#include "runtime/rt/module.h"
#include "runtime/rt/safety_gate.h"
#include "runtime/rt/state_table.h"

namespace underact::rt {

class ActuatorModule final : public Module {
 public:
  static constexpr const char* kActuatorOutput = "actuator_output";
  static constexpr int kMax = hw::kMaxJoints;

  /// `torque_limit`: r values, N·m. Reads "arm_command", declares "actuator_output".
  ActuatorModule(hw::HardwareInterface& hardware, SafetyGate& gate, StateTable& table,
                 const Eigen::VectorXd& torque_limit);
  const char* name() const noexcept override { return "actuator"; }
  void cycle(double t) noexcept override;

  /// The largest |torque| sent before the safe state, N·m (r). Read after the run.
  const std::array<double, kMax>& max_abs_torque() const { return max_tau_; }
  /// Cycles whose command was at or beyond the limit, before the safe state (r). Read after
  /// the run: times the actuator's period, summary.json's saturated_time_s.
  const std::array<long, kMax>& saturated_cycles() const { return saturated_; }

 private:
  hw::HardwareInterface& hw_;
  SafetyGate& gate_;
  StateTable::Reader command_;
  StateTable::Writer out_;
  int r_, p_;
  std::array<double, kMax> limit_{}, max_tau_{};
  std::array<long, kMax> saturated_{};
  std::array<double, 3 * kMax> cmd_{};  // tau (r), brakes (p), s (r)
  std::array<double, 2 * kMax> x_{};
  std::array<std::int32_t, kMax> dac_{};
  std::array<std::uint8_t, kMax> brakes_{};
};

}  // namespace underact::rt
