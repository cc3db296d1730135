// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Exact counts of the C++ heap for splinewave_memory_tests: allocation_counter.cpp replaces the
// global operator new / delete and tracks the live bytes of every C++ allocation and their peak.
// (Allocations inside C libraries — zlib's deflate state, GDAL's caches — are not counted.)
#include <cstddef>

namespace splinewave::testing {

/// Bytes live now.
std::size_t liveBytes();
/// Starts a new peak at the bytes live now.
void resetPeak();
/// The most bytes live since resetPeak().
std::size_t peakBytes();

/// Peak bytes live above what was live at the start while \p run runs.
template <class F>
std::size_t peakAbove(F&& run) {
  const std::size_t base = liveBytes();
  resetPeak();
  run();
  return peakBytes() - base;
}

} // namespace splinewave::testing
