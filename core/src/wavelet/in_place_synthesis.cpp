// SPDX-License-Identifier: AGPL-3.0-or-later
// One reconstruction step c_{j+1} = P c_j + Q d_j (paper §2.1, Fig. 3) applied in place on the
// Mallat array, with scratch buffers of 1/64 of it (at most 4 MB) instead of a second array of the level's
// size. Each axis pass runs applySumAlongAxis on groups of whole lines (in_place_lines.hpp), so
// every coefficient gets exactly the floating-point operations of a pass over the whole array.
#include "splinewave/wavelet/pyramid.hpp"

#include "in_place_lines.hpp"
#include "splinewave/wavelet/operators.hpp"

#include <cassert>

namespace splinewave::wavelet {

void synthesizeInPlace(grid::NdArray& mallat, const PyramidLayout& layout, int level) {
  assert(mallat.dims == layout.scalingDims(level + 1));
  std::vector<double> in, out;
  for (std::size_t a = 0; a < layout.rank(); ++a) {
    // Only P and Q are needed: a decoder does not build the analysis operators.
    const auto op = synthesisOperators(layout.order, layout.intervals(a, level));
    detail::applyAlongAxisInPlace(mallat.data.data(), mallat.dims, a, in, out,
                                  [&](const double* src, const AxisLines& lines, double* dst) {
                                    applySumAlongAxis(op->p, 0, op->q, op->coarseSize(), src, lines, dst, lines);
                                  });
  }
}

} // namespace splinewave::wavelet
