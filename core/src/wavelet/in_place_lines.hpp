// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// The line grouping of the in-place wavelet steps (in_place_synthesis.cpp, in_place_analysis.cpp):
// an operator that maps each line along one axis to a line of the same length is applied in
// place, a group of whole lines at a time through a scratch copy of 1/64 of the array (at most
// 4 MB), instead of through a second array of the array's size. Axis-0 groups are aligned to the
// kernels' 8-line blocks and strided axes are split into columns of at least two, so every value
// gets exactly the floating-point operations of one pass over the whole array.
#include "splinewave/wavelet/banded.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <vector>

namespace splinewave::wavelet::detail {

inline constexpr std::size_t kLineBlock = 8; // as banded_row_kernels.hpp

/// Values per scratch buffer: 1/64 of the array, at most 4 MB of doubles (two buffers stay a
/// small fraction of the array at every size).
inline std::size_t scratchValues(std::size_t arraySize) {
  return std::clamp<std::size_t>(arraySize / 64, std::size_t(1) << 12, std::size_t(1) << 19);
}

/// Applies \p pass(in, lines, out) — which reads the lines \p lines of \p in and writes the same
/// lines of \p out, never overlapping — to every line along \p axis of the contiguous array
/// \p data of \p dims, in place. \p in and \p out are the scratch buffers (reused across calls).
template <class Pass>
void applyAlongAxisInPlace(double* data, const std::vector<std::size_t>& dims, std::size_t axis, std::vector<double>& in,
                           std::vector<double>& out, Pass&& pass) {
  std::size_t inner = 1, size = 1;
  for (std::size_t a = 0; a < dims.size(); ++a) {
    if (a < axis) inner *= dims[a];
    size *= dims[a];
  }
  const std::size_t length = dims[axis], block = inner * length, outer = size / block;
  const std::size_t scratch = scratchValues(size);
  if (outer == 1 && inner > 1) {
    // The last axis: columns [i0, i1) gathered, transformed, scattered back.
    const std::size_t width = std::max<std::size_t>(2, scratch / length);
    const std::size_t chunks = std::max<std::size_t>(1, std::min(inner / 2, (inner + width - 1) / width));
    for (std::size_t c = 0; c < chunks; ++c) {
      const std::size_t i0 = inner * c / chunks, i1 = inner * (c + 1) / chunks, w = i1 - i0;
      in.resize(length * w);
      out.resize(length * w);
      for (std::size_t r = 0; r < length; ++r) std::copy_n(data + r * inner + i0, w, in.data() + r * w);
      const AxisLines lines{1, w, length};
      pass(in.data(), lines, out.data());
      for (std::size_t r = 0; r < length; ++r) std::copy_n(out.data() + r * w, w, data + r * inner + i0);
    }
    return;
  }
  // Groups of whole outer blocks; along axis 0 a multiple of the kernels' 8-line blocks so the
  // blocked / remainder split is the one of a single pass.
  std::size_t group = std::max<std::size_t>(1, scratch / block);
  if (inner == 1) group = std::max(kLineBlock, group / kLineBlock * kLineBlock);
  for (std::size_t o0 = 0; o0 < outer;) {
    std::size_t n = std::min(group, outer - o0);
    if (inner == 1 && outer - (o0 + n) < kLineBlock) n = outer - o0; // the remainder joins the last group
    double* base = data + o0 * block;
    in.assign(base, base + n * block);
    const AxisLines lines{n, inner, length};
    pass(in.data(), lines, base);
    o0 += n;
  }
}

/// Lines along \p axis of a contiguous array of \p dims.
inline AxisLines axisLines(const std::vector<std::size_t>& dims, std::size_t axis) {
  AxisLines l;
  for (std::size_t a = 0; a < axis; ++a) l.inner *= dims[a];
  for (std::size_t a = axis + 1; a < dims.size(); ++a) l.outer *= dims[a];
  l.lineLength = dims[axis];
  return l;
}

/// Grows axis \p axis of the contiguous array at \p data (dims \p dims) from dims[axis] to
/// \p length rows in place: row r of line block o moves to row rowOf(r) ≥ r of the longer block
/// (back to front, so no row is overwritten before it moved), then fill(block) writes the rows
/// no source row reached. The buffer must hold the grown array.
template <class RowOf, class Fill>
void growAxis(double* data, std::vector<std::size_t>& dims, std::size_t axis, std::size_t length, RowOf rowOf, Fill fill) {
  const AxisLines l = axisLines(dims, axis);
  const std::size_t n = l.lineLength, inner = l.inner;
  for (std::size_t o = l.outer; o-- > 0;) {
    const double* src = data + o * n * inner;
    double* dst = data + o * length * inner;
    for (std::size_t r = n; r-- > 0;) std::memmove(dst + rowOf(r) * inner, src + r * inner, inner * sizeof(double));
    fill(dst);
  }
  dims[axis] = length;
}

} // namespace splinewave::wavelet::detail
