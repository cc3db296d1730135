// SPDX-License-Identifier: AGPL-3.0-or-later
// Samples → Mallat pyramid in one array (paper §2.1 and §5.1): the smooth padding of
// padSamples(), the interpolation of interpolateSamples() and the decomposition, each axis step
// growing the array in place inside the buffer of the finest coefficients. Every value gets the
// operations of sample_transform.cpp's path in the same order, on the same contiguous layout.
#include "in_place_lines.hpp"
#include "splinewave/wavelet/interpolation.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <cassert>

namespace splinewave::wavelet {

using detail::axisLines;
using detail::growAxis;

MallatPyramid forwardTransformInPlace(const TransformPlan& plan, const std::function<void(std::span<double>)>& fill) {
  const PyramidLayout& layout = plan.layout;
  const std::size_t rank = layout.rank(), k = std::size_t(layout.order);
  grid::NdArray buf(layout.scalingDims(layout.levels));
  std::vector<std::size_t> dims = plan.sampleDims;
  fill(std::span<double>(buf.data.data(), grid::NdArray::count(dims)));
  double* data = buf.data.data();
  // padSamples: repeated odd reflection about the current last sample, axis by axis.
  const std::vector<std::size_t> padded = plan.paddedDims();
  for (std::size_t a = 0; a < rank; ++a) {
    const std::size_t n = dims[a], m = padded[a], inner = axisLines(dims, a).inner;
    if (n == m) continue;
    growAxis(data, dims, a, m, [](std::size_t r) { return r; }, [&](double* dst) {
      std::size_t len = n;
      while (len < m) {
        const std::size_t anchor = len - 1, add = std::min(m - len, len - 1);
        for (std::size_t t = 1; t <= add; ++t)
          for (std::size_t i = 0; i < inner; ++i)
            dst[(anchor + t) * inner + i] = 2.0 * dst[anchor * inner + i] - dst[(anchor - t) * inner + i];
        len += add;
      }
    });
  }
  // interpolateSamples: samples scattered into the system's row order, zeros on the condition
  // rows, then the banded solve along the axis.
  for (std::size_t a = 0; a < rank; ++a) {
    const std::size_t n = dims[a] - 1, inner = axisLines(dims, a).inner;
    const auto op = interpolationOperator(layout.order, n);
    const std::size_t left = op->leftConditions;
    growAxis(data, dims, a, n + k - 1, [&](std::size_t r) { return r == 0 ? 0 : r == n ? n + k - 2 : r + left; },
             [&](double* dst) {
               std::fill(dst + inner, dst + (1 + left) * inner, 0.0);
               std::fill(dst + (n + left) * inner, dst + (n + k - 2) * inner, 0.0);
             });
    op->factor.solveAlongAxis(data, axisLines(dims, a));
  }
  assert(dims == buf.dims);
  return decomposeMallat(std::move(buf), layout);
}

} // namespace splinewave::wavelet
