// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Wall and CPU time of work done on one thread: the studio's per-channel costs report both,
/// because on a machine shared with other jobs the wall time says more about the load than
/// about the work (the command line's `mesh --json` steps report refine_cpu_ms the same way).
#include <chrono>
#include <ctime>

namespace splinewave::ui {

/// A span of work: wall time and the calling thread's CPU time, ms.
struct WorkTime {
  double wallMs = 0, cpuMs = 0;
  WorkTime operator+(const WorkTime& o) const { return {wallMs + o.wallMs, cpuMs + o.cpuMs}; }
};

/// Measures WorkTime on the thread that calls it, lap by lap.
class WorkClock {
public:
  WorkClock() { restart(); }
  void restart() {
    m_wall = std::chrono::steady_clock::now();
    m_cpu = threadCpuMs();
  }
  /// The time since construction or the last lap / restart; starts the next lap.
  WorkTime lap() {
    const auto wall = std::chrono::steady_clock::now();
    const double cpu = threadCpuMs();
    const WorkTime t{std::chrono::duration<double, std::milli>(wall - m_wall).count(), cpu - m_cpu};
    m_wall = wall;
    m_cpu = cpu;
    return t;
  }

private:
  static double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
  }
  std::chrono::steady_clock::time_point m_wall;
  double m_cpu = 0;
};

} // namespace splinewave::ui
