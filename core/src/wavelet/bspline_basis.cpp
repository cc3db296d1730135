// SPDX-License-Identifier: AGPL-3.0-or-later
// Clamped uniform B-spline basis, Cox–de Boor evaluation (paper §2.1; Piegl & Tiller A2.2/A2.3).
#include "splinewave/wavelet/bspline_basis.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace splinewave::wavelet {

BSplineBasis::BSplineBasis(int order, std::size_t intervals) : m_order(order), m_intervals(intervals) {
  assert(order >= 2 && intervals >= 1);
  const std::size_t k = std::size_t(order);
  m_knots.resize(intervals + 2 * k - 1);
  for (std::size_t i = 0; i < m_knots.size(); ++i) {
    const double t = double(std::ptrdiff_t(i) - std::ptrdiff_t(k - 1)) / double(intervals);
    m_knots[i] = std::clamp(t, 0.0, 1.0);
  }
}

std::size_t BSplineBasis::span(double u) const {
  const std::size_t k = std::size_t(m_order);
  if (!(u > 0.0)) return k - 1;
  if (u >= 1.0) return m_intervals + k - 2;
  std::size_t s = std::size_t(u * double(m_intervals)) + k - 1;
  s = std::min(s, m_intervals + k - 2);
  // Guard against rounding at interval ends.
  while (s > k - 1 && u < m_knots[s]) --s;
  while (s < m_intervals + k - 2 && u >= m_knots[s + 1]) ++s;
  return s;
}

std::size_t BSplineBasis::evaluate(double u, double* out) const {
  const std::size_t s = span(u);
  const int k = m_order;
  u = std::clamp(u, 0.0, 1.0);
  double left[32], right[32];
  assert(k <= 32);
  out[0] = 1.0;
  for (int j = 1; j < k; ++j) {
    left[j] = u - m_knots[s + 1 - std::size_t(j)];
    right[j] = m_knots[s + std::size_t(j)] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = out[r] / (right[r + 1] + left[j - r]);
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
  return s + 1 - std::size_t(k);
}

void BSplineBasis::derivatives(double u, std::size_t s, int nDerivs, double* ders) const {
  const int k = m_order, p = k - 1;
  assert(nDerivs <= p);
  if (k == 4 && nDerivs <= 1 && s >= 5 && s + 3 < m_knots.size()) {
    // Interior cubic span on uniform knots (the clamped ends excepted): the closed form of the
    // uniform cubic B-spline, t ∈ [0, 1] across the span.
    const double* t = m_knots.data() + s;
    const double h = t[1] - t[0];
    const double tol = 1e-12 * h;
    if (h > 0 && std::abs(t[-2] - t[-1] - (t[-1] - t[0])) <= tol && std::abs(t[-1] - t[0] + h) <= tol &&
        std::abs(t[2] - t[1] - h) <= tol && std::abs(t[3] - t[2] - h) <= tol) {
      const double x = (u - t[0]) / h, y = 1.0 - x, x2 = x * x, x3 = x2 * x;
      ders[0] = y * y * y / 6.0;
      ders[1] = (3.0 * x3 - 6.0 * x2 + 4.0) / 6.0;
      ders[2] = (-3.0 * x3 + 3.0 * x2 + 3.0 * x + 1.0) / 6.0;
      ders[3] = x3 / 6.0;
      if (nDerivs == 1) {
        ders[4] = -0.5 * y * y / h;
        ders[5] = (1.5 * x2 - 2.0 * x) / h;
        ders[6] = (-1.5 * x2 + x + 0.5) / h;
        ders[7] = 0.5 * x2 / h;
      }
      return;
    }
  }
  double ndu[32][32], a[2][32], left[32], right[32];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - m_knots[s + 1 - std::size_t(j)];
    right[j] = m_knots[s + std::size_t(j)] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) ders[j] = ndu[j][p];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int d = 1; d <= nDerivs; ++d) {
      double value = 0.0;
      const int rk = r - d, pk = p - d;
      if (r >= d) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        value = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? d - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        value += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][d] = -a[s1][d - 1] / ndu[pk + 1][r];
        value += a[s2][d] * ndu[r][pk];
      }
      ders[d * k + r] = value;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int d = 1; d <= nDerivs; ++d) {
    for (int j = 0; j <= p; ++j) ders[d * k + j] *= factor;
    factor *= (p - d);
  }
}

} // namespace splinewave::wavelet
