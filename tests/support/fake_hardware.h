// A HardwareInterface for the safety tests: it records every amplifier and brake write, reads
// fixed encoder counts, and can run a hook inside an amplifier write (to trip a gate while a
// command is being written).
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "runtime/hw/hardware_interface.h"

namespace underact::testing {

class FakeHardware final : public hw::HardwareInterface {
 public:
  /// n joints, r actuators, p brakes.
  FakeHardware(int n, int r, int p) {
    info_.name = "fake";
    info_.dof = n;
    info_.actuated = r;
    info_.passive = p;
    info_.radians_per_count.assign(static_cast<std::size_t>(n), 1e-4);
    info_.dac_min = -2048;
    info_.dac_max = 2047;
    info_.torque_per_count.assign(static_cast<std::size_t>(r), 1e-3);
  }

  const hw::HardwareInfo& info() const noexcept override { return info_; }
  bool read_encoders(std::span<std::int64_t> counts) noexcept override {
    std::fill(counts.begin(), counts.end(), 0);
    return true;
  }
  void write_amplifiers(std::span<const std::int32_t> dac) noexcept override {
    amplifiers.emplace_back(dac.begin(), dac.end());
    if (during_amplifier_write) during_amplifier_write();
  }
  void write_brakes(std::span<const std::uint8_t> engage) noexcept override {
    brakes.emplace_back(engage.begin(), engage.end());
  }

  /// The last writes are the safe command: r zero DAC counts and p engaged brakes.
  bool last_is_safe() const {
    return !amplifiers.empty() && !brakes.empty() &&
           amplifiers.back() == std::vector<std::int32_t>(info_.actuated, 0) &&
           brakes.back() == std::vector<std::uint8_t>(info_.passive, 1);
  }

  std::vector<std::vector<std::int32_t>> amplifiers;  ///< every amplifier write, in order
  std::vector<std::vector<std::uint8_t>> brakes;      ///< every brake write, in order
  std::function<void()> during_amplifier_write;       ///< run inside each amplifier write

 private:
  hw::HardwareInfo info_;
};

}  // namespace underact::testing
