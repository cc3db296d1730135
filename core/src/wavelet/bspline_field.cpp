// SPDX-License-Identifier: AGPL-3.0-or-later
// Continuous evaluation of tensor-product B-splines (paper eqs. 10–12), pointwise in O(k^D)
// and on lattices by separable contraction.
#include "splinewave/wavelet/bspline_field.hpp"

#include "splinewave/wavelet/banded.hpp"

#include <algorithm>
#include <cassert>

namespace splinewave::wavelet {

BSplineField::BSplineField(int order, std::vector<std::size_t> intervals, grid::NdArray coefficients,
                           std::vector<std::size_t> sampleIntervals)
    : m_order(order), m_coefficients(std::move(coefficients)) {
  assert(intervals.size() == m_coefficients.rank() && sampleIntervals.size() == intervals.size());
  for (std::size_t a = 0; a < intervals.size(); ++a) {
    m_bases.emplace_back(order, intervals[a]);
    assert(m_coefficients.dims[a] == m_bases.back().size());
    m_toUnit.push_back(1.0 / double(sampleIntervals[a]));
  }
}

void BSplineField::scaleSampleAxes(std::span<const double> samplesPerStep) {
  assert(samplesPerStep.size() == rank());
  for (std::size_t a = 0; a < rank(); ++a) {
    assert(samplesPerStep[a] > 0);
    m_toUnit[a] *= samplesPerStep[a];
  }
}

double BSplineField::value(std::span<const double> x) const {
  return valueAndGradient(x, {});
}

double BSplineField::valueAndGradient(std::span<const double> x, std::span<double> gradient) const {
  const std::size_t rank = m_bases.size(), k = std::size_t(m_order);
  const bool wantGrad = !gradient.empty();
  constexpr std::size_t kMaxRank = 8, kMaxOrder = 16;
  assert(rank <= kMaxRank && k <= kMaxOrder);
  double w[kMaxRank][kMaxOrder], dw[kMaxRank][kMaxOrder];
  std::size_t first[kMaxRank];
  for (std::size_t a = 0; a < rank; ++a) {
    const double u = std::clamp(x[a] * m_toUnit[a], 0.0, 1.0);
    const std::size_t s = m_bases[a].span(u);
    double ders[2 * kMaxOrder];
    m_bases[a].derivatives(u, s, wantGrad ? 1 : 0, ders);
    first[a] = s + 1 - k;
    for (std::size_t t = 0; t < k; ++t) {
      w[a][t] = ders[t];
      dw[a][t] = wantGrad ? ders[k + t] * m_toUnit[a] : 0.0;
    }
  }
  if (rank == 3) {
    // Separable sums, innermost axis first: the k³ products once, not once per derivative.
    const std::size_t n0 = m_coefficients.dims[0], n01 = n0 * m_coefficients.dims[1];
    double f = 0.0, g0 = 0.0, g1 = 0.0, g2 = 0.0;
    for (std::size_t c = 0; c < k; ++c) {
      double s = 0.0, s0 = 0.0, s1 = 0.0; // Σ_b w1 Σ_a w0 c, Σ_b w1 Σ_a dw0 c, Σ_b dw1 Σ_a w0 c
      for (std::size_t b = 0; b < k; ++b) {
        const double* row = m_coefficients.data.data() + first[0] + n0 * (first[1] + b) + n01 * (first[2] + c);
        double r = 0.0, r0 = 0.0;
        for (std::size_t a = 0; a < k; ++a) {
          r += w[0][a] * row[a];
          r0 += dw[0][a] * row[a];
        }
        s += w[1][b] * r;
        s0 += w[1][b] * r0;
        s1 += dw[1][b] * r;
      }
      f += w[2][c] * s;
      g0 += w[2][c] * s0;
      g1 += w[2][c] * s1;
      g2 += dw[2][c] * s;
    }
    if (wantGrad) gradient[0] = g0, gradient[1] = g1, gradient[2] = g2;
    return f;
  }
  // Odometer over the k^D neighbouring coefficients.
  double f = 0.0, grad[kMaxRank] = {};
  std::size_t idx[kMaxRank] = {};
  std::size_t strides[kMaxRank];
  for (std::size_t a = 0, s = 1; a < rank; ++a) strides[a] = s, s *= m_coefficients.dims[a];
  while (true) {
    std::size_t off = 0;
    double prod = 1.0;
    for (std::size_t a = 0; a < rank; ++a) {
      off += (first[a] + idx[a]) * strides[a];
      prod *= w[a][idx[a]];
    }
    const double c = m_coefficients.data[off];
    f += prod * c;
    if (wantGrad)
      for (std::size_t g = 0; g < rank; ++g) {
        double p = c;
        for (std::size_t a = 0; a < rank; ++a) p *= (a == g ? dw[a][idx[a]] : w[a][idx[a]]);
        grad[g] += p;
      }
    std::size_t a = 0;
    for (; a < rank; ++a) {
      if (++idx[a] < k) break;
      idx[a] = 0;
    }
    if (a == rank) break;
  }
  if (wantGrad)
    for (std::size_t g = 0; g < rank; ++g) gradient[g] = grad[g];
  return f;
}

grid::NdArray BSplineField::evaluateLattice(const std::vector<std::vector<double>>& coords) const {
  assert(coords.size() == rank());
  const std::size_t k = std::size_t(m_order);
  // The first pass reads the coefficients in place (no copy of the largest array).
  const grid::NdArray* src = &m_coefficients;
  grid::NdArray cur;
  std::vector<double> w(k);
  for (std::size_t a = 0; a < rank(); ++a) {
    BandedRows eval(coords[a].size(), m_bases[a].size());
    for (std::size_t i = 0; i < coords[a].size(); ++i) {
      const double u = std::clamp(coords[a][i] * m_toUnit[a], 0.0, 1.0);
      const std::size_t f = m_bases[a].evaluate(u, w.data());
      eval.setRow(i, f, w.data(), k);
    }
    grid::NdArray next;
    next.dims = src->dims;
    next.dims[a] = coords[a].size();
    next.data.resize(grid::NdArray::count(next.dims)); // every output row is written
    AxisLines in{1, src->stride(a), src->dims[a]}, out{1, src->stride(a), next.dims[a]};
    in.outer = out.outer = src->size() / (src->stride(a) * src->dims[a]);
    eval.applyAlongAxis(src->data.data(), in, 0, next.data.data(), out, 0, false);
    cur = std::move(next);
    src = &cur;
  }
  if (rank() == 0) cur = m_coefficients;
  return cur;
}

} // namespace splinewave::wavelet
