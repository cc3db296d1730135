// SPDX-License-Identifier: AGPL-3.0-or-later
// The squared L2 norm of a B-spline by Gauss–Legendre quadrature, independent of the Gram
// matrices of eq. (5): f² is a polynomial of degree 2k − 2 per axis on each knot cell, which k
// Gauss–Legendre points per axis integrate exactly.
#include "splinewave/wavelet/quadrature_norm.hpp"

#include "splinewave/wavelet/operators.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::wavelet {

double squaredNormByQuadrature(const BSplineField& field, std::size_t maxLatticePoints) {
  const std::size_t rank = field.rank();
  const int k = field.order();
  std::vector<double> nodes, weights;
  gaussLegendre(k, nodes, weights); // on [−1, 1]
  for (std::size_t q = 0; q < nodes.size(); ++q) {
    nodes[q] = 0.5 * (nodes[q] + 1.0);
    weights[q] *= 0.5;
  }
  // Per axis: every node of every finest interval, in sample-index coordinates x ∈ [0, n_M],
  // with its weight in unit coordinates (du = dx / n_M).
  std::vector<std::vector<double>> coords(rank), w(rank);
  for (std::size_t a = 0; a < rank; ++a) {
    const double toUnit = field.unitPerSample(a);
    const auto n = std::size_t(std::llround(1.0 / toUnit));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t q = 0; q < nodes.size(); ++q) {
        coords[a].push_back(double(i) + nodes[q]);
        w[a].push_back(weights[q] * toUnit);
      }
  }
  // Slabs along the last axis.
  std::size_t inner = 1;
  for (std::size_t a = 0; a + 1 < rank; ++a) inner *= coords[a].size();
  const std::vector<double> last = coords[rank - 1];
  const std::size_t slab = std::max<std::size_t>(1, maxLatticePoints / std::max<std::size_t>(1, inner));
  double total = 0;
  for (std::size_t begin = 0; begin < last.size(); begin += slab) {
    const std::size_t end = std::min(last.size(), begin + slab);
    coords[rank - 1].assign(last.begin() + std::ptrdiff_t(begin), last.begin() + std::ptrdiff_t(end));
    const grid::NdArray values = field.evaluateLattice(coords);
    // Σ over the lattice of Π_a w_a · f², axis 0 fastest.
    std::vector<std::size_t> index(rank, 0);
    for (std::size_t p = 0; p < values.data.size(); ++p) {
      double weight = w[rank - 1][begin + index[rank - 1]];
      for (std::size_t a = 0; a + 1 < rank; ++a) weight *= w[a][index[a]];
      total += weight * values.data[p] * values.data[p];
      for (std::size_t a = 0; a < rank; ++a) {
        if (++index[a] < coords[a].size()) break;
        index[a] = 0;
      }
    }
  }
  return total;
}

} // namespace splinewave::wavelet
