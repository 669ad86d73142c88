// Real-time privileges, where the system grants them: locked memory (mlockall) and the
// SCHED_FIFO policy. Where they are refused (no CAP_SYS_NICE / CAP_IPC_LOCK, RLIMIT_RTPRIO 0)
// each prints one warning to stderr, once per process, and the controller runs best effort at
// normal priority: correct, with more jitter.
#pragma once

namespace underact::rt {

/// mlockall(MCL_CURRENT | MCL_FUTURE); false (after one warning) if refused.
bool lock_memory() noexcept;
/// Gives the calling thread SCHED_FIFO at `priority` (1..99); priority 0 leaves it SCHED_OTHER
/// and returns false. False (after one warning) if refused.
bool set_fifo_priority(int priority) noexcept;
/// Touches `bytes` of stack so the cycle never page-faults on it.
void prefault_stack(unsigned bytes = 64 * 1024) noexcept;

}  // namespace underact::rt
