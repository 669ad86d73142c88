// A single-producer single-consumer ring of fixed-size log records, preallocated: the arm
// module pushes one record per cycle (never blocking: a full ring drops the record and counts
// it), the low-priority logger pops them and writes the file.
#pragma once

#include <atomic>
#include <cstddef>
#include <vector>

namespace underact::rt {

struct LogRecord {
  static constexpr int kMaxValues = 48;
  int count = 0;
  double value[kMaxValues];
};

class LogRing {
 public:
  /// `capacity` records (rounded up to a power of two).
  explicit LogRing(std::size_t capacity) {
    std::size_t c = 1;
    while (c < capacity) c <<= 1;
    slots_.resize(c);
    mask_ = c - 1;
  }

  /// Producer side. False (and the record dropped) if the ring is full.
  bool push(const LogRecord& r) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) > mask_) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    slots_[head & mask_] = r;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Consumer side. False if the ring is empty.
  bool pop(LogRecord& r) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    r = slots_[tail & mask_];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  long dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  std::size_t capacity() const noexcept { return mask_ + 1; }

 private:
  std::vector<LogRecord> slots_;
  std::size_t mask_ = 0;
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
  std::atomic<long> dropped_{0};
};

}  // namespace underact::rt
