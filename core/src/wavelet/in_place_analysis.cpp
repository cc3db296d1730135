// SPDX-License-Identifier: AGPL-3.0-or-later
// One decomposition step (paper §2.1, Fig. 3) applied in place: per axis,
// [c_j; d_j] = [Φ_j⁻¹ Pᵀ Φ_{j+1}; Ψ_j⁻¹ Qᵀ Φ_{j+1}] c_{j+1}, leaving the Mallat layout [c | d]
// per axis. The products run on groups of whole lines through a small scratch
// (in_place_lines.hpp), the banded Cholesky solves over the whole array as decompose() does, so
// the result is decompose()'s bit for bit without a second array of the level's size.
#include "splinewave/wavelet/pyramid.hpp"

#include "in_place_lines.hpp"
#include "splinewave/wavelet/operators.hpp"

#include <cassert>

namespace splinewave::wavelet {

void analyzeInPlace(grid::NdArray& mallat, const PyramidLayout& layout, int level) {
  assert(mallat.dims == layout.scalingDims(level + 1));
  std::vector<double> in, out;
  for (std::size_t a = 0; a < layout.rank(); ++a) {
    const auto op = levelOperators(layout.order, layout.intervals(a, level));
    detail::applyAlongAxisInPlace(mallat.data.data(), mallat.dims, a, in, out,
                                  [&](const double* src, const AxisLines& lines, double* dst) {
                                    applyStackedAlongAxis(op->ptPhi, op->qtPhi, src, lines, dst, lines, op->coarseSize());
                                  });
    std::size_t inner = 1;
    for (std::size_t b = 0; b < a; ++b) inner *= mallat.dims[b];
    const AxisLines lines{mallat.size() / (inner * mallat.dims[a]), inner, mallat.dims[a]};
    op->phiCoarseFactor.solveAlongAxis(mallat.data.data(), lines, 0);
    op->psiFactor.solveAlongAxis(mallat.data.data(), lines, op->coarseSize());
  }
}

} // namespace splinewave::wavelet
