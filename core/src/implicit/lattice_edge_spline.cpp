// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.2 (eq. 12): the B-spline volume along lattice edges, for the binary search of the
// isosurface crossing at full resolution. f(p + t d) = Σ c_abc X_a(t) Y_b(t) Z_c(t) with X_a the
// basis functions of axis x along the edge — a cubic in t on a moving axis, a constant on a fixed
// one — so the contraction is done once per edge on polynomials.
#include "splinewave/implicit/lattice_edge_spline.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/bracketed_root.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace splinewave::implicit {

LatticeEdgeSpline::LatticeEdgeSpline(const wavelet::BSplineField& field, std::array<std::size_t, 3> latticeDims)
    : m_order(field.order()), m_field(&field), m_lattice(latticeDims) {
  if (field.rank() != 3) throw InvalidArgument("field: a 3-D B-spline is required");
  if (m_order < 2 || m_order > kMaxOrder)
    throw InvalidArgument("field: order " + std::to_string(m_order) + " is above the supported " +
                          std::to_string(kMaxOrder));
  const std::size_t k = std::size_t(m_order);
  const auto& cdims = field.coefficients().dims;
  m_strideY = cdims[0];
  m_strideZ = cdims[0] * cdims[1];
  std::vector<double> ders(k * k);
  for (std::size_t a = 0; a < 3; ++a) {
    const std::size_t n = latticeDims[a];
    const double h = field.unitPerSample(a);
    if (n < 2 || double(n - 1) * h > 1.0 + 1e-12)
      throw InvalidArgument("latticeDims: axis " + std::to_string(a) + " has " + std::to_string(n) +
                            " points, outside the field's domain");
    const wavelet::BSplineBasis basis(m_order, field.intervals(a));
    Axis& axis = m_axes[a];
    axis.pointFirst.resize(n);
    axis.pointWeights.resize(n * k);
    for (std::size_t x = 0; x < n; ++x)
      axis.pointFirst[x] = basis.evaluate(std::min(1.0, double(x) * h), &axis.pointWeights[x * k]);
    axis.cellFirst.resize(n - 1);
    axis.cellTaylor.resize((n - 1) * k * k);
    for (std::size_t x = 0; x + 1 < n; ++x) {
      const double u = double(x) * h;
      const std::size_t span = basis.span(std::min(1.0, (double(x) + 0.5) * h));
      basis.derivatives(u, span, m_order - 1, ders.data());
      axis.cellFirst[x] = span + 1 - k;
      double scale = 1.0; // h^d / d!
      for (std::size_t d = 0; d < k; ++d) {
        for (std::size_t j = 0; j < k; ++j) axis.cellTaylor[(x * k + d) * k + j] = ders[d * k + j] * scale;
        scale *= h / double(d + 1);
      }
    }
  }
}

int LatticeEdgeSpline::edgePolynomial(const std::array<std::size_t, 3>& p, unsigned dir, double* coeffs) const {
  const std::size_t k = std::size_t(m_order);
  // Per axis: first coefficient index, degree, and W[j][d] (basis j, power d) along the edge.
  double w[3][kMaxOrder][kMaxOrder];
  std::size_t first[3];
  int degree[3];
  for (std::size_t a = 0; a < 3; ++a) {
    const Axis& axis = m_axes[a];
    if ((dir >> a) & 1u) {
      const std::size_t c = p[a];
      first[a] = axis.cellFirst[c];
      degree[a] = m_order - 1;
      for (std::size_t j = 0; j < k; ++j)
        for (std::size_t d = 0; d < k; ++d) w[a][j][d] = axis.cellTaylor[(c * k + d) * k + j];
    } else {
      first[a] = axis.pointFirst[p[a]];
      degree[a] = 0;
      for (std::size_t j = 0; j < k; ++j) w[a][j][0] = axis.pointWeights[p[a] * k + j];
    }
  }
  const double* c = m_field->coefficients().data.data();
  // Contract z, then y, then x, multiplying polynomials.
  double r[kMaxOrder][2 * kMaxOrder]; // R_a(t), degree ≤ dy + dz
  const int dz = degree[2], dyz = degree[1] + degree[2];
  for (std::size_t a = 0; a < k; ++a) {
    for (int d = 0; d <= dyz; ++d) r[a][d] = 0.0;
    for (std::size_t b = 0; b < k; ++b) {
      double s[kMaxOrder] = {}; // S_ab(t), degree dz
      const double* base = c + (first[0] + a) + m_strideY * (first[1] + b) + m_strideZ * first[2];
      for (std::size_t cz = 0; cz < k; ++cz) {
        const double coef = base[m_strideZ * cz];
        for (int d = 0; d <= dz; ++d) s[d] += coef * w[2][cz][d];
      }
      for (int d1 = 0; d1 <= degree[1]; ++d1) {
        const double y = w[1][b][d1];
        if (y == 0.0) continue;
        for (int d = 0; d <= dz; ++d) r[a][d1 + d] += y * s[d];
      }
    }
  }
  const int total = degree[0] + dyz;
  for (int d = 0; d <= total; ++d) coeffs[d] = 0.0;
  for (std::size_t a = 0; a < k; ++a)
    for (int d0 = 0; d0 <= degree[0]; ++d0) {
      const double x = w[0][a][d0];
      if (x == 0.0) continue;
      for (int d = 0; d <= dyz; ++d) coeffs[d0 + d] += x * r[a][d];
    }
  return total;
}

double polynomialCrossing(const double* coeffs, int degree, bool interior0, double tau) {
  const double sign = interior0 ? 1.0 : -1.0;
  auto eval = [&](double t, double& dh) {
    double v = coeffs[degree], dv = 0.0;
    for (int d = degree - 1; d >= 0; --d) {
      dv = dv * t + v;
      v = v * t + coeffs[d];
    }
    dh = sign * dv;
    return sign * (v - tau);
  };
  return bracketedRoot(eval);
}

double LatticeEdgeSpline::crossing(const std::array<std::size_t, 3>& p, unsigned dir, bool interior0, double tau) const {
  double coeffs[kMaxDegree + 1];
  const int degree = edgePolynomial(p, dir, coeffs);
  return polynomialCrossing(coeffs, degree, interior0, tau);
}

} // namespace splinewave::implicit
