// Counts heap calls (malloc, calloc, realloc, aligned allocations, and so operator new) made by
// the calling thread, to prove that kernels and control cycles allocate nothing:
//
//   underact::testing::HeapCounter heap;
//   kernel(...);
//   CHECK(heap.calls() == 0);
//
// Link tests/support/heap_counter.cc into the test binary: it interposes glibc's allocator, or
// under ASan and TSan installs the sanitizer's allocation hook.
#pragma once

#include <cstddef>

namespace underact::testing {

/// Heap calls made by this thread since the program started.
std::size_t heap_calls_this_thread() noexcept;

class HeapCounter {
 public:
  HeapCounter() noexcept : start_(heap_calls_this_thread()) {}
  std::size_t calls() const noexcept { return heap_calls_this_thread() - start_; }

 private:
  std::size_t start_;
};

}  // namespace underact::testing
