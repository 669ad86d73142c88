// The safety gate: the modules' command passes through until the gate is tripped; the first trip
// wins and records its fault, detail and time; from then on the safe command (zero DAC counts,
// every brake on) is what the hardware last received, also when the trip lands in the middle of
// a command; hold_safe() commands it without tripping.
#include "runtime/rt/safety_gate.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "tests/support/fake_hardware.h"

using namespace underact::rt;
using underact::testing::FakeHardware;

namespace {
const std::vector<std::int32_t> kDac{120, -340};
const std::vector<std::uint8_t> kRelease{0};
}  // namespace

TEST_CASE("the modules' command passes through an untripped gate", "[rt][safety]") {
  FakeHardware hw(3, 2, 1);
  SafetyGate gate(hw);
  CHECK(!gate.tripped());
  CHECK(gate.fault() == Fault::none);
  CHECK(std::isnan(gate.at()));
  gate.command(kDac, kRelease);
  REQUIRE(hw.amplifiers.size() == 1);
  CHECK(hw.amplifiers.back() == kDac);
  CHECK(hw.brakes.back() == kRelease);
}

TEST_CASE("the first trip wins and records why and when, the safe command is the last",
          "[rt][safety]") {
  FakeHardware hw(3, 2, 1);
  SafetyGate gate(hw);
  gate.command(kDac, kRelease);
  CHECK(gate.trip(Fault::velocity_limit, 2, 0.75));
  CHECK(gate.tripped());
  CHECK(hw.last_is_safe());
  CHECK(!gate.trip(Fault::signal, 15, 0.9));  // a later fault does not overwrite the first
  CHECK(gate.fault() == Fault::velocity_limit);
  CHECK(gate.detail() == 2);
  CHECK(gate.at() == 0.75);
  CHECK(hw.last_is_safe());
  // The modules' command no longer reaches the hardware.
  const std::size_t writes = hw.amplifiers.size();
  gate.command(kDac, kRelease);
  CHECK(hw.amplifiers.size() == writes + 1);
  CHECK(hw.last_is_safe());
  for (std::size_t k = 1; k < hw.amplifiers.size(); ++k)  // every write after the first
    CHECK(hw.amplifiers[k] == std::vector<std::int32_t>{0, 0});
}

TEST_CASE("a trip while a command is being written still leaves the safe command last",
          "[rt][safety]") {
  FakeHardware hw(2, 1, 1);
  SafetyGate gate(hw);
  bool tripped_inside = false;
  hw.during_amplifier_write = [&] {
    if (!tripped_inside) {
      tripped_inside = true;
      gate.trip(Fault::stall, 1, 0.2);  // after the module's DAC, before its brakes
    }
  };
  gate.command(std::vector<std::int32_t>{500}, kRelease);
  REQUIRE(tripped_inside);
  CHECK(gate.fault() == Fault::stall);
  CHECK(hw.brakes.size() >= 2);  // the module's release was written, then the safe command
  CHECK(hw.last_is_safe());
}

TEST_CASE("hold_safe commands the safe state without latching it", "[rt][safety]") {
  FakeHardware hw(2, 1, 1);
  SafetyGate gate(hw);
  gate.hold_safe();
  CHECK(hw.last_is_safe());
  CHECK(!gate.tripped());
  gate.command(std::span<const std::int32_t>(kDac.data(), 1), kRelease);  // r = 1
  CHECK(hw.amplifiers.back() == std::vector<std::int32_t>{kDac[0]});
}

TEST_CASE("a gate takes at most 8 actuators and 8 brakes, faults have names", "[rt][safety]") {
  FakeHardware big(9, 9, 0);
  CHECK_THROWS_WITH(SafetyGate(big), "safety gate: at most 8 actuators and 8 brakes");
  CHECK(std::string(fault_name(Fault::stale_encoder)) == "stale_encoder");
  CHECK(std::string(fault_name(Fault::shutdown)) == "shutdown");
}
