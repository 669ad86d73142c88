#include "tests/support/heap_counter.h"

#include <cstdlib>
#include <cstring>

// glibc's own allocator entry points, which the interposed functions forward to.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
thread_local std::size_t t_calls = 0;
}

namespace underact::testing {
std::size_t heap_calls_this_thread() noexcept { return t_calls; }
}  // namespace underact::testing

extern "C" {
void* malloc(std::size_t size) {
  ++t_calls;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++t_calls;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++t_calls;
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  ++t_calls;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++t_calls;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++t_calls;
  void* p = __libc_memalign(alignment, size);
  if (!p) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}
