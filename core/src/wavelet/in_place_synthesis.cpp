// SPDX-License-Identifier: AGPL-3.0-or-later
// One reconstruction step c_{j+1} = P c_j + Q d_j (paper §2.1, Fig. 3) applied in place on the
// Mallat array, with scratch buffers of 1/64 of it (at most 4 MB) instead of a second array of the level's
// size. Each axis pass runs applySumAlongAxis on groups of whole lines (axis-0 groups aligned to
// its 8-line blocks, strided axes split by columns of at least two), so every coefficient gets
// exactly the floating-point operations of a pass over the whole array.
#include "splinewave/wavelet/pyramid.hpp"

#include "splinewave/wavelet/operators.hpp"

#include <algorithm>
#include <cassert>

namespace splinewave::wavelet {

namespace {

constexpr std::size_t kLineBlock = 8; // as banded_row_kernels.hpp

/// Values per scratch buffer: 1/64 of the array, at most 4 MB of doubles (two buffers stay a
/// small fraction of the array at every size).
std::size_t scratchValues(std::size_t arraySize) {
  return std::clamp<std::size_t>(arraySize / 64, std::size_t(1) << 12, std::size_t(1) << 19);
}

/// Axis \p a of an array with inner > 1 and a single outer block (the last axis): columns
/// [i0, i1) gathered, combined, scattered back.
void lastAxisInPlace(const SynthesisOperators& op, double* data, std::size_t inner, std::size_t length,
                     std::size_t scratch, std::vector<double>& in, std::vector<double>& out) {
  const std::size_t width = std::max<std::size_t>(2, scratch / length);
  const std::size_t chunks = std::max<std::size_t>(1, std::min(inner / 2, (inner + width - 1) / width));
  for (std::size_t c = 0; c < chunks; ++c) {
    const std::size_t i0 = inner * c / chunks, i1 = inner * (c + 1) / chunks, w = i1 - i0;
    in.resize(length * w);
    out.resize(length * w);
    for (std::size_t r = 0; r < length; ++r) std::copy_n(data + r * inner + i0, w, in.data() + r * w);
    const AxisLines lines{1, w, length};
    applySumAlongAxis(op.p, 0, op.q, op.coarseSize(), in.data(), lines, out.data(), lines);
    for (std::size_t r = 0; r < length; ++r) std::copy_n(out.data() + r * w, w, data + r * inner + i0);
  }
}

} // namespace

void synthesizeInPlace(grid::NdArray& mallat, const PyramidLayout& layout, int level) {
  const std::size_t rank = layout.rank();
  assert(mallat.dims == layout.scalingDims(level + 1));
  std::vector<double> in, out;
  const std::size_t scratch = scratchValues(mallat.size());
  for (std::size_t a = 0; a < rank; ++a) {
    // Only P and Q are needed: a decoder does not build the analysis operators.
    const auto op = synthesisOperators(layout.order, layout.intervals(a, level));
    const std::size_t inner = mallat.stride(a), length = mallat.dims[a];
    const std::size_t outer = mallat.size() / (inner * length), block = inner * length;
    if (outer == 1 && inner > 1) {
      lastAxisInPlace(*op, mallat.data.data(), inner, length, scratch, in, out);
      continue;
    }
    // Groups of whole outer blocks; along axis 0 a multiple of the kernels' 8-line blocks so the
    // blocked / remainder split is the one of a single pass.
    std::size_t group = std::max<std::size_t>(1, scratch / block);
    if (inner == 1) group = std::max(kLineBlock, group / kLineBlock * kLineBlock);
    for (std::size_t o0 = 0; o0 < outer;) {
      std::size_t n = std::min(group, outer - o0);
      if (inner == 1 && outer - (o0 + n) < kLineBlock) n = outer - o0; // the remainder joins the last group
      double* base = mallat.data.data() + o0 * block;
      in.assign(base, base + n * block);
      const AxisLines lines{n, inner, length};
      applySumAlongAxis(op->p, 0, op->q, op->coarseSize(), in.data(), lines, base, lines);
      o0 += n;
    }
  }
}

} // namespace splinewave::wavelet
