// A module of the real-time controller (§6): a periodic piece of work that reads the state table
// at the start of its cycle and writes it at the end. The executive (executive.h) releases each
// module at its own rate on its own thread; cycle() must not allocate, block or do I/O (the
// logger, the one low-priority module that writes a file, is the exception and is unmonitored).
#pragma once

namespace underact::rt {

class Module {
 public:
  virtual ~Module() = default;
  virtual const char* name() const noexcept = 0;
  /// One cycle, released at t (seconds since the run's start).
  virtual void cycle(double t) noexcept = 0;
};

}  // namespace underact::rt
