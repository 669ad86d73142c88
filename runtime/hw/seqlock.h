// A sequence lock over a fixed payload of doubles: one writer, any number of lock-free readers,
// every read a consistent snapshot (never half of one write and half of another).
//
// The latch form of the seqlock (two copies of the payload, as Linux's seqcount_latch), with the
// payload in relaxed atomics and the fences of Boehm ("Can seqlocks get along with programming
// language memory models?", 2012), so there is no data race in the C++ memory model:
//
//   write: seq = s + 1 (release; odd: readers use copy 1); release fence; copy 0 (relaxed);
//          seq = s + 2 (release; even: readers use copy 0); release fence; copy 1 (relaxed)
//   read:  s1 = seq (acquire); copy s1 & 1 (relaxed); acquire fence; s2 = seq (relaxed);
//          retry while s1 != s2
//
// A reader never waits for a write in progress: it reads the copy the writer is not touching,
// and retries only if the writer moved on while it read, which needs the writer to be running.
// So a high-priority reader that preempts the writer on the same core (SCHED_FIFO) cannot spin
// on it: with the plain seqlock it would, until the writer ran elsewhere. std::atomic<double> is
// lock-free on every target we build for (checked below): no read or write blocks or allocates.
#pragma once

#include <atomic>
#include <cstdint>

namespace underact::hw {

template <int N>
class Seqlock {
  static_assert(N > 0);
  static_assert(std::atomic<double>::is_always_lock_free, "the payload must be lock-free");
  static_assert(std::atomic<std::uint64_t>::is_always_lock_free);

 public:
  Seqlock() noexcept {
    for (auto& w : words_) w.store(0.0, std::memory_order_relaxed);
  }

  /// Publishes x[0..count) (count <= N). One writer only.
  void store(const double* x, int count) noexcept {
    const std::uint64_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    for (int i = 0; i < count; ++i) words_[i].store(x[i], std::memory_order_relaxed);
    seq_.store(s + 2, std::memory_order_release);
  }

  /// Copies a consistent snapshot of the first `count` words into x; returns its version (the
  /// number of writes so far). Lock-free: spins only while a write is in progress.
  std::uint64_t load(double* x, int count) const noexcept {
    for (;;) {
      const std::uint64_t s1 = seq_.load(std::memory_order_acquire);
      if (s1 & 1U) continue;
      for (int i = 0; i < count; ++i) x[i] = words_[i].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      const std::uint64_t s2 = seq_.load(std::memory_order_relaxed);
      if (s1 == s2) return s1 / 2;
    }
  }

 private:
  std::atomic<std::uint64_t> seq_{0};
  std::atomic<double> words_[N];
};

}  // namespace underact::hw
