// SPDX-License-Identifier: AGPL-3.0-or-later
// Two-scale relation P_j: V_j → V_{j+1} by knot insertion (paper §2.1, eq. 3; Boehm's algorithm).
// Each coarse B-spline is refined on its own local knot vector, so building P is O(n k²).
#include "splinewave/wavelet/bspline_basis.hpp"
#include "splinewave/wavelet/operators.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace splinewave::wavelet {

namespace {

/// Inserts knot t (strictly inside the knot range) into the spline (knots, coef) of order k,
/// where coefficients outside the vector are zero (Boehm's algorithm). A single B-spline on its
/// own k + 1 knots is such a spline with coef = {1}.
void insertKnot(std::vector<double>& knots, std::vector<double>& coef, int k, double t) {
  std::size_t mu = 0; // knots[mu] <= t < knots[mu + 1]
  while (mu + 1 < knots.size() && knots[mu + 1] <= t) ++mu;
  const std::ptrdiff_t p = k - 1, m = std::ptrdiff_t(mu), len = std::ptrdiff_t(coef.size());
  auto c = [&](std::ptrdiff_t i) { return (i >= 0 && i < len) ? coef[std::size_t(i)] : 0.0; };
  std::vector<double> out(coef.size() + 1);
  for (std::ptrdiff_t i = 0; i <= len; ++i) {
    if (i < m - p + 1) {
      out[std::size_t(i)] = c(i);
    } else if (i > m) {
      out[std::size_t(i)] = c(i - 1);
    } else {
      const double alpha = (t - knots[std::size_t(i)]) / (knots[std::size_t(i + p)] - knots[std::size_t(i)]);
      out[std::size_t(i)] = alpha * c(i) + (1.0 - alpha) * c(i - 1);
    }
  }
  knots.insert(knots.begin() + std::ptrdiff_t(mu) + 1, t);
  coef.swap(out);
}

} // namespace

BandedRows refinementMatrix(int order, std::size_t intervals) {
  const BSplineBasis coarse(order, intervals), fine(order, 2 * intervals);
  const std::size_t k = std::size_t(order);
  std::vector<std::size_t> firstRow(coarse.size());
  std::vector<std::vector<double>> columns(coarse.size());
  for (std::size_t r = 0; r < coarse.size(); ++r) {
    std::vector<double> knots(coarse.knots().begin() + std::ptrdiff_t(r),
                              coarse.knots().begin() + std::ptrdiff_t(r + k + 1));
    const double lo = knots.front(), hi = knots.back();
    std::vector<double> coef{1.0};
    // B_r's knots are (r − k + 1) / n … (r + 1) / n (clamped), so only the midpoints of coarse
    // intervals m ∈ [r − k + 1, r] can lie inside; scan that range with a margin of two (the
    // test below decides, in the same increasing order as a full scan — O(n k²), not O(n²)).
    const std::size_t mBegin = r >= k + 1 ? r - k - 1 : 0, mEnd = std::min(intervals, r + 3);
    for (std::size_t m = mBegin; m < mEnd; ++m) {
      const double t = double(2 * m + 1) / double(2 * intervals);
      if (t > lo && t < hi) insertKnot(knots, coef, order, t);
    }
    // The refined local knots are a contiguous run of the fine knot vector starting at the
    // fine index of B_r's first knot: r for the clamped functions at 0, else 2r − (k − 1).
    firstRow[r] = r < k - 1 ? r : 2 * r - (k - 1);
    columns[r] = std::move(coef);
  }
  return BandedRows::fromColumns(fine.size(), firstRow, columns);
}

} // namespace splinewave::wavelet
