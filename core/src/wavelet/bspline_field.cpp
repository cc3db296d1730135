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

void BSplineField::mapValues(double offset, double scale) {
  for (double& c : m_coefficients.data) c = offset + scale * c;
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

namespace {

/// The evaluation matrix of \p basis at the points coords[first … last) (coordinates in sample
/// units, \p toUnit = 1 / n_M), one row of k B-spline values per point.
BandedRows evaluationRows(const BSplineBasis& basis, double toUnit, std::size_t order, const std::vector<double>& coords,
                          std::size_t first, std::size_t last) {
  BandedRows eval(last - first, basis.size());
  std::vector<double> w(order);
  for (std::size_t i = first; i < last; ++i) {
    const double u = std::clamp(coords[i] * toUnit, 0.0, 1.0);
    const std::size_t f = basis.evaluate(u, w.data());
    eval.setRow(i - first, f, w.data(), order);
  }
  return eval;
}

/// Contracts axes 0 … evals.size() − 1 of the array at \p src (dims \p dims) with \p evals in
/// turn; the first pass reads \p src in place, the passes alternate between \p out and \p spare
/// (reused: no fresh pages per slab) so that the last one lands in \p out. Updates \p dims.
void contractAxes(const double* src, std::vector<std::size_t>& dims, const std::vector<BandedRows>& evals,
                  std::vector<double>& out, std::vector<double>& spare) {
  for (std::size_t a = 0; a < evals.size(); ++a) {
    std::size_t inner = 1, outer = 1;
    for (std::size_t b = 0; b < a; ++b) inner *= dims[b];
    for (std::size_t b = a + 1; b < dims.size(); ++b) outer *= dims[b];
    std::vector<double>& next = (evals.size() - 1 - a) % 2 == 0 ? out : spare;
    const double* in = a == 0 ? src : ((evals.size() - a) % 2 == 0 ? out : spare).data();
    // Every output row is written, so a buffer too small is dropped and allocated at the exact
    // size: resize() would copy it and grow its capacity to twice its old size.
    const std::size_t size = inner * outer * evals[a].rows();
    if (next.capacity() < size) std::vector<double>().swap(next);
    next.resize(size);
    const AxisLines inLines{outer, inner, dims[a]}, outLines{outer, inner, evals[a].rows()};
    evals[a].applyAlongAxis(in, inLines, 0, next.data(), outLines, 0, false);
    dims[a] = evals[a].rows();
  }
}

} // namespace

grid::NdArray BSplineField::evaluateLattice(const std::vector<std::vector<double>>& coords) const {
  assert(coords.size() == rank());
  if (rank() == 0) return m_coefficients;
  std::vector<BandedRows> evals;
  for (std::size_t a = 0; a < rank(); ++a)
    evals.push_back(evaluationRows(m_bases[a], m_toUnit[a], std::size_t(m_order), coords[a], 0, coords[a].size()));
  grid::NdArray out;
  out.dims = m_coefficients.dims;
  std::vector<double> spare;
  contractAxes(m_coefficients.data.data(), out.dims, evals, out.data, spare);
  return out;
}

void BSplineField::evaluateLatticeSlab(const std::vector<std::vector<double>>& coords, std::size_t first,
                                       std::size_t last, std::vector<double>& out, std::vector<double>& spare) const {
  assert(coords.size() == rank() && rank() > 0 && first < last && last <= coords.back().size());
  const std::size_t la = rank() - 1, k = std::size_t(m_order);
  std::vector<BandedRows> evals;
  for (std::size_t a = 0; a < la; ++a)
    evals.push_back(evaluationRows(m_bases[a], m_toUnit[a], k, coords[a], 0, coords[a].size()));
  // The last axis: only the coefficient planes [lo, hi) the slab's rows touch, columns shifted.
  const BandedRows full = evaluationRows(m_bases[la], m_toUnit[la], k, coords[la], first, last);
  std::size_t lo = full.cols(), hi = 0;
  for (std::size_t r = 0; r < full.rows(); ++r) {
    lo = std::min(lo, full.firstCol(r));
    hi = std::max(hi, full.firstCol(r) + full.rowLength(r));
  }
  BandedRows slab(full.rows(), hi - lo);
  for (std::size_t r = 0; r < full.rows(); ++r) slab.setRow(r, full.firstCol(r) - lo, full.rowValues(r), full.rowLength(r));
  evals.push_back(std::move(slab));
  std::vector<std::size_t> dims = m_coefficients.dims;
  dims[la] = hi - lo;
  contractAxes(m_coefficients.data.data() + lo * m_coefficients.stride(la), dims, evals, out, spare);
}

} // namespace splinewave::wavelet
