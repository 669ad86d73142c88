// The logger: the one low-priority, unmonitored module. Each cycle it drains the log ring
// (log_ring.h) into a CSV file (a header, then one row per record, 17 significant digits).
// The real-time modules never wait for it; if it falls behind, the ring drops records and
// counts them.
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <string>
#include <vector>

#include "runtime/rt/log_ring.h"
#include "runtime/rt/module.h"

namespace underact::rt {

class LoggerModule final : public Module {
 public:
  /// Writes the header to `file` (owned by the caller, open for writing).
  LoggerModule(LogRing& ring, std::FILE* file, const std::vector<std::string>& columns);
  const char* name() const noexcept override { return "logger"; }
  void cycle(double t) noexcept override;
  /// Drains what is left and flushes the file; false if a write failed.
  bool flush() noexcept;
  long rows() const { return rows_; }

 private:
  LogRing& ring_;
  std::FILE* file_;
  fmt::memory_buffer buf_;
  LogRecord record_;
  long rows_ = 0;
  bool ok_ = true;
};

}  // namespace underact::rt
