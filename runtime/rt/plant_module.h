// The plant module: runs the virtual U-ARM's physics (hw/virtual_uarm.h) as a periodic module of
// the executive, at >= 10 kHz, so that the real-time controller meets it through the hardware
// interface only, as it would meet a real board.
#pragma once

#include "runtime/hw/virtual_uarm.h"
#include "runtime/rt/module.h"

namespace underact::rt {

class PlantModule final : public Module {
 public:
  explicit PlantModule(hw::VirtualUarm& arm) : arm_(arm) {}
  const char* name() const noexcept override { return "plant"; }
  void cycle(double t) noexcept override { arm_.advance(t); }

 private:
  hw::VirtualUarm& arm_;
};

}  // namespace underact::rt
