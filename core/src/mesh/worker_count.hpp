// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Internal: how many threads a meshing step uses for "threads = 0".
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <thread>

namespace splinewave::mesh::detail {

/// \p threads if nonzero, else the cores not already busy: the core count minus the 1-minute load
/// average, plus one for the caller's own thread (as `make -l` does, so that a loaded machine is
/// not oversubscribed — measured: two threads on a busy 2-core machine were slower than one).
/// At least 1, at most \p jobs. Results never depend on it.
inline unsigned workerCount(unsigned threads, std::size_t jobs) {
  unsigned n = threads;
  if (n == 0) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    double load[1] = {0.0};
    const double busy = getloadavg(load, 1) == 1 ? load[0] : 0.0;
    n = unsigned(std::clamp(std::lround(double(cores) - busy + 1.0), 1L, long(cores)));
  }
  return unsigned(std::clamp<std::size_t>(n, 1, std::max<std::size_t>(jobs, 1)));
}

} // namespace splinewave::mesh::detail
