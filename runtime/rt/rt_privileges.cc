#include "runtime/rt/rt_privileges.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace underact::rt {

namespace {

void warn_once(std::atomic<bool>& warned, const char* what, int err) noexcept {
  if (!warned.exchange(true))
    std::fprintf(stderr, "underact: warning: %s refused (%s): running best effort\n", what,
                 std::strerror(err));
}

std::atomic<bool> g_mlock_warned{false}, g_fifo_warned{false};

}  // namespace

bool lock_memory() noexcept {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return true;
  warn_once(g_mlock_warned, "mlockall (locked memory)", errno);
  return false;
}

bool set_fifo_priority(int priority) noexcept {
  if (priority <= 0) return false;
  sched_param sp{};
  sp.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
  if (err == 0) return true;
  warn_once(g_fifo_warned, "SCHED_FIFO (real-time priority)", err);
  return false;
}

void prefault_stack(unsigned bytes) noexcept {
  volatile unsigned char* p = static_cast<unsigned char*>(__builtin_alloca(bytes));
  for (unsigned i = 0; i < bytes; i += 4096) p[i] = 0;
}

}  // namespace underact::rt
