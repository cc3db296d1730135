// SPDX-License-Identifier: AGPL-3.0-or-later
// Exact Gram matrices Φ = ⟨φ_i, φ_l⟩ of clamped B-spline bases (paper §2.1, Fig. 3: the inner
// product matrices). Products of two degree-(k−1) polynomials have degree 2k − 2, so k
// Gauss–Legendre nodes per knot interval integrate them exactly.
#include "splinewave/wavelet/bspline_basis.hpp"
#include "splinewave/wavelet/operators.hpp"

#include <algorithm>

namespace splinewave::wavelet {

BandedRows gramMatrix(int order, std::size_t intervals) {
  const BSplineBasis basis(order, intervals);
  const std::size_t k = std::size_t(order), n = basis.size();
  std::vector<double> nodes, weights;
  gaussLegendre(order, nodes, weights);
  // Dense band accumulation: row i, columns i − (k−1) … i + (k−1).
  const std::size_t w = 2 * k - 1;
  std::vector<double> band(n * w, 0.0);
  std::vector<double> values(k);
  for (std::size_t s = 0; s < intervals; ++s) {
    const double a = double(s) / double(intervals), b = double(s + 1) / double(intervals);
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (std::size_t q = 0; q < k; ++q) {
      const double u = mid + half * nodes[q];
      const std::size_t first = basis.evaluate(u, values.data());
      const double wq = weights[q] * half;
      for (std::size_t x = 0; x < k; ++x)
        for (std::size_t y = 0; y < k; ++y)
          band[(first + x) * w + (k - 1) + y - x] += wq * values[x] * values[y];
    }
  }
  BandedRows gram(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= k - 1 ? i - (k - 1) : 0, hi = std::min(n - 1, i + k - 1);
    gram.setRow(i, lo, &band[i * w + (k - 1) - (i - lo)], hi - lo + 1);
  }
  return gram;
}

} // namespace splinewave::wavelet
