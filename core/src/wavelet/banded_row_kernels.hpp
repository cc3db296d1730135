// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Internal: the per-row inner kernels of applying a banded matrix along an axis, shared by
/// BandedRows::applyAlongAxis and the two-operator variants (banded_pair_apply.cpp) so that
/// every path performs the same floating-point operations in the same order.
#include "splinewave/wavelet/banded.hpp"

#include <algorithm>
#include <cstddef>

namespace splinewave::wavelet::detail {

/// Lines along axis 0 (inner == 1) are processed this many at a time, transposed into a scratch
/// buffer so the inner loops vectorise across lines exactly like strided axes do.
inline constexpr std::size_t kLineBlock = 8;

/// Strided rows (inner > 1): y[0 … inner) = Σ_j v_j · x_{first + j} (first term assigned, 0.0
/// for an empty row), or += every term if \p accumulate.
inline void stridedRow(const BandedRows& m, std::size_t r, const double* inLine, double* __restrict y,
                       std::size_t inner, bool accumulate) {
  const double* v = m.rowValues(r);
  const std::size_t n = m.rowLength(r);
  std::size_t j = 0;
  if (!accumulate) {
    if (n == 0) {
      std::fill(y, y + inner, 0.0);
      return;
    }
    const double a = v[0];
    const double* __restrict x = inLine + m.firstCol(r) * inner;
    for (std::size_t i = 0; i < inner; ++i) y[i] = a * x[i];
    j = 1;
  }
  for (; j < n; ++j) {
    const double a = v[j];
    const double* __restrict x = inLine + (m.firstCol(r) + j) * inner;
    for (std::size_t i = 0; i < inner; ++i) y[i] += a * x[i];
  }
}

/// Contiguous rows (inner == 1, unblocked lines): Σ_j v_j · x_{first + j}, summed from 0.0.
inline double contiguousRow(const BandedRows& m, std::size_t r, const double* inLine) {
  const double* v = m.rowValues(r);
  const double* xs = inLine + m.firstCol(r);
  double s = 0.0;
  for (std::size_t j = 0, n = m.rowLength(r); j < n; ++j) s += v[j] * xs[j];
  return s;
}

} // namespace splinewave::wavelet::detail
