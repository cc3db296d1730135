// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Clamped (endpoint-interpolating) uniform B-spline bases on [0, 1] and their pointwise
/// evaluation by the Cox–de Boor recursion (paper §2.1; de Boor, "A Practical Guide to Splines").
#include <cstddef>
#include <vector>

namespace splinewave::wavelet {

/// The space V of clamped B-splines of order k (degree k − 1) with n uniform intervals on [0, 1]:
/// knots t_0 = … = t_{k−1} = 0, t_{k−1+i} = i/n, t_n+k−1 = … = t_{n+2k−2} = 1; dimension n + k − 1.
/// Basis function i is supported on [t_i, t_{i+k}].
class BSplineBasis {
public:
  /// \param order k ≥ 2; \param intervals n ≥ 1.
  BSplineBasis(int order, std::size_t intervals);

  int order() const { return m_order; }
  std::size_t intervals() const { return m_intervals; }
  /// Number of basis functions, n + k − 1.
  std::size_t size() const { return m_intervals + std::size_t(m_order) - 1; }
  /// Knot t_i, 0 ≤ i < n + 2k − 1.
  double knot(std::size_t i) const { return m_knots[i]; }
  const std::vector<double>& knots() const { return m_knots; }

  /// Index s of the knot interval [t_s, t_{s+1}) containing u (u is clamped to [0, 1]; u = 1
  /// belongs to the last interval). The k basis functions nonzero there are s − k + 1 … s.
  std::size_t span(double u) const;

  /// Values of the k basis functions nonzero at u: out[0..k) for functions
  /// span(u) − k + 1 … span(u). Returns that first function index.
  std::size_t evaluate(double u, double* out) const;

  /// Values and derivatives up to order \p nDerivs (≤ k − 1) of the k nonzero functions at u,
  /// evaluated within knot interval \p spanIndex (so one-sided derivatives at knots are
  /// available). ders[d * k + j] is the d-th derivative of function spanIndex − k + 1 + j.
  void derivatives(double u, std::size_t spanIndex, int nDerivs, double* ders) const;

private:
  int m_order;
  std::size_t m_intervals;
  std::vector<double> m_knots;
};

} // namespace splinewave::wavelet
