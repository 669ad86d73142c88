// The periodic executive: every module (module.h) is a task with its own period and priority.
//
//  - Real clock: one thread per task. Release k of a task is at origin + k T on CLOCK_MONOTONIC;
//    the thread sleeps with clock_nanosleep(TIMER_ABSTIME) until it, so periods do not drift.
//    Threads run SCHED_FIFO at their priority where permitted (rt_privileges.h), with SIGINT and
//    SIGTERM blocked (the main thread takes them). A cycle that ends after its deadline (the
//    next release) is an overrun; releases that passed meanwhile are skipped, not run late in a
//    burst, and counted as missed.
//  - Simulated clock (tests, fast what-ifs): the same tasks in one thread, released in time
//    order on a virtual clock (ties in the order the tasks were added), so a run is
//    deterministic and independent of the machine's load. Jitter is zero by construction.
//
// Each task publishes a heartbeat (the release time of its last completed cycle) that the
// watchdog reads. A stall can be injected into one task (a fault drill): from `at` for `for`
// seconds it does not run (the real-clock thread really sleeps inside its cycle slot, waking
// every millisecond to see whether the run is stopping, so a long stall cannot outlive it).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runtime/rt/module.h"
#include "runtime/rt/timing_stats.h"

namespace underact::rt {

enum class ClockMode { real, simulated };

/// What a task shares with the watchdog while it runs.
struct TaskMonitor {
  std::atomic<double> heartbeat{0.0};  ///< release time of the last completed cycle, s
  std::atomic<long> cycles{0}, overruns{0}, missed{0};
};

/// A task's timing after a run.
struct TaskTiming {
  std::string name;
  double period_s = 0.0;
  int priority = 0;
  bool fifo = false;  ///< ran SCHED_FIFO
  long cycles = 0, overruns = 0, missed = 0;
  double jitter_p50_us = 0.0, jitter_p99_us = 0.0, jitter_max_us = 0.0;
};

class Executive {
 public:
  Executive();
  ~Executive();

  /// Adds a task; returns its index. `priority` 1..99 asks for SCHED_FIFO, 0 for SCHED_OTHER.
  int add(Module& module, double period_s, int priority);
  int size() const { return static_cast<int>(tasks_.size()); }
  const TaskMonitor& monitor(int task) const;
  double period(int task) const;
  /// Task `task` does not run in [at, at + duration) (fault injection).
  void inject_stall(int task, double at, double duration);

  /// Runs every task until `keep_running(t)` is false (polled every 1 ms of the real clock by
  /// the calling thread, before every release on the simulated clock), then stops and joins.
  void run(ClockMode mode, const std::function<bool(double)>& keep_running);

  /// The time of the run's clock now (s since its start); the simulated time in that mode.
  double now() const noexcept;
  std::vector<TaskTiming> timing() const;

 private:
  struct Task;
  void run_real(const std::function<bool(double)>& keep_running);
  void run_simulated(const std::function<bool(double)>& keep_running);
  void thread_main(Task& task) noexcept;

  std::vector<std::unique_ptr<Task>> tasks_;
  std::atomic<bool> stop_{false};
  std::int64_t origin_ns_ = 0;
  std::atomic<std::int64_t> sim_now_ns_{0};
  ClockMode mode_ = ClockMode::real;
};

}  // namespace underact::rt
