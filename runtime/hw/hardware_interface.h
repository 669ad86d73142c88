// The seam between the U-ARM controller and an arm: encoders, motor amplifiers, brakes. The
// virtual U-ARM (virtual_uarm.h) is one implementation; a real board's driver is another
// (docs/uarm.md, "What a real driver implements", lists what it must do).
//
// Every method is called from a real-time thread (the encoder module reads, the actuator module
// and the safety gate write) and must be noexcept, non-blocking (no lock that a lower-priority
// thread may hold, no sleeping, no syscalls that may block) and allocation-free. Reads and
// writes of different methods may come from different threads at the same time.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace underact::hw {

/// The most joints the real-time controller and the virtual arm take: their buffers are fixed
/// arrays of this size, so that no cycle allocates.
inline constexpr int kMaxJoints = 8;

/// What the controller needs to know of the hardware; fixed for the hardware's lifetime.
struct HardwareInfo {
  std::string name;                        ///< "virtual", or the board's name
  int dof = 0, actuated = 0, passive = 0;  ///< n, r, p (spec order of the joints)
  std::vector<double> radians_per_count;   ///< n: q_i = counts_i x this (homing is the driver's)
  int dac_min = 0, dac_max = 0;            ///< the amplifier command's range, counts
  std::vector<double> torque_per_count;    ///< r: N·m per DAC count (amplifier gain x K_t)
};

class HardwareInterface {
 public:
  virtual ~HardwareInterface() = default;
  virtual const HardwareInfo& info() const noexcept = 0;

  /// Latches the n encoder counts (one consistent sample); false if the board could not be read
  /// (the encoder module then publishes nothing and the data go stale).
  virtual bool read_encoders(std::span<std::int64_t> counts) noexcept = 0;
  /// Sets the r amplifier commands (DAC counts, already within [dac_min, dac_max]).
  virtual void write_amplifiers(std::span<const std::int32_t> dac) noexcept = 0;
  /// Engages (1) or releases (0) the p brakes of the passive joints.
  virtual void write_brakes(std::span<const std::uint8_t> engage) noexcept = 0;
};

}  // namespace underact::hw
