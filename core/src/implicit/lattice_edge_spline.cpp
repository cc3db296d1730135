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
    for (std::size_t x = 0; x < n; ++x) {
      double* w = &axis.pointWeights[x * k];
      axis.pointFirst[x] = basis.evaluate(std::min(1.0, double(x) * h), w);
      // A point on a knot (x · h rounds a few ulps off it) has one basis value of rounding size
      // at an end: set to 0, and moved to the last place, so that the contraction can skip it.
      const double largest = *std::max_element(w, w + k);
      if (k > 1 && std::abs(w[0]) <= 1e-13 * largest && axis.pointFirst[x] + k <= basis.size()) {
        std::copy(w + 1, w + k, w);
        w[k - 1] = 0.0;
        ++axis.pointFirst[x];
      } else if (k > 1 && std::abs(w[k - 1]) <= 1e-13 * largest) {
        w[k - 1] = 0.0;
      }
      m_pointsOnKnots = m_pointsOnKnots && w[k - 1] == 0.0;
    }
    axis.cellFirst.resize(n - 1);
    axis.cellTaylor.resize((n - 1) * k * k);
    for (std::size_t x = 0; x + 1 < n; ++x) {
      const double u = double(x) * h;
      const std::size_t span = basis.span(std::min(1.0, (double(x) + 0.5) * h));
      basis.derivatives(u, span, m_order - 1, ders.data());
      axis.cellFirst[x] = span + 1 - k;
      double scale = 1.0; // h^d / d!
      for (std::size_t d = 0; d < k; ++d) {
        for (std::size_t j = 0; j < k; ++j) axis.cellTaylor[(x * k + j) * k + d] = ders[d * k + j] * scale;
        scale *= h / double(d + 1);
      }
    }
  }
}

namespace {

/// g(t) = Σ_abc c[a, b, c] X_a(t) Y_b(t) Z_c(t) for order K and direction Dir, unrolled. An axis
/// that moves has K × K weights w[j·K + d] (Taylor coefficient d of basis j), a fixed one K
/// values w[j]. \p Knot: the fixed axes sit on knots, where the last basis value is 0 — its
/// coefficients are not read (fewer cache lines: 3 planes instead of 4 for an in-plane edge).
template <int K, unsigned Dir, bool Knot>
int contract(const double* c, std::size_t strideY, std::size_t strideZ, const double* wx, const double* wy,
             const double* wz, double* out) {
  constexpr int dx = (Dir & 1u) ? K - 1 : 0, dy = (Dir & 2u) ? K - 1 : 0, dz = (Dir & 4u) ? K - 1 : 0;
  constexpr int sx = dx ? K : 1, sy = dy ? K : 1, sz = dz ? K : 1; // weight strides per basis
  constexpr int nx = dx || !Knot ? K : K - 1, ny = dy || !Knot ? K : K - 1, nz = dz || !Knot ? K : K - 1;
  double r[K][dy + dz + 1];
  for (int a = 0; a < nx; ++a) {
    for (int d = 0; d <= dy + dz; ++d) r[a][d] = 0.0;
    for (int b = 0; b < ny; ++b) {
      const double* line = c + a + strideY * std::size_t(b);
      double s[dz + 1] = {};
      for (int cz = 0; cz < nz; ++cz) {
        const double coef = line[strideZ * std::size_t(cz)];
        for (int d = 0; d <= dz; ++d) s[d] += coef * wz[cz * sz + d];
      }
      for (int d1 = 0; d1 <= dy; ++d1)
        for (int d = 0; d <= dz; ++d) r[a][d1 + d] += wy[b * sy + d1] * s[d];
    }
  }
  for (int d = 0; d <= dx + dy + dz; ++d) out[d] = 0.0;
  for (int a = 0; a < nx; ++a)
    for (int d0 = 0; d0 <= dx; ++d0)
      for (int d = 0; d <= dy + dz; ++d) out[d0 + d] += wx[a * sx + d0] * r[a][d];
  return dx + dy + dz;
}

template <int K, bool Knot>
int contractDir(unsigned dir, const double* c, std::size_t sy, std::size_t sz, const double* wx, const double* wy,
                const double* wz, double* out) {
  switch (dir) {
  case 1: return contract<K, 1, Knot>(c, sy, sz, wx, wy, wz, out);
  case 2: return contract<K, 2, Knot>(c, sy, sz, wx, wy, wz, out);
  case 3: return contract<K, 3, Knot>(c, sy, sz, wx, wy, wz, out);
  case 4: return contract<K, 4, Knot>(c, sy, sz, wx, wy, wz, out);
  case 5: return contract<K, 5, Knot>(c, sy, sz, wx, wy, wz, out);
  case 6: return contract<K, 6, Knot>(c, sy, sz, wx, wy, wz, out);
  default: return contract<K, 7, Knot>(c, sy, sz, wx, wy, wz, out);
  }
}

template <int K>
int contractOrder(bool knots, unsigned dir, const double* c, std::size_t sy, std::size_t sz, const double* wx,
                  const double* wy, const double* wz, double* out) {
  return knots ? contractDir<K, true>(dir, c, sy, sz, wx, wy, wz, out)
               : contractDir<K, false>(dir, c, sy, sz, wx, wy, wz, out);
}

} // namespace

int LatticeEdgeSpline::edgePolynomial(const std::array<std::size_t, 3>& p, unsigned dir, double* coeffs) const {
  const std::size_t k = std::size_t(m_order);
  const double* w[3];
  std::size_t first[3];
  for (std::size_t a = 0; a < 3; ++a) {
    const Axis& axis = m_axes[a];
    if ((dir >> a) & 1u) {
      first[a] = axis.cellFirst[p[a]];
      w[a] = &axis.cellTaylor[p[a] * k * k];
    } else {
      first[a] = axis.pointFirst[p[a]];
      w[a] = &axis.pointWeights[p[a] * k];
    }
  }
  const double* c = m_field->coefficients().data.data() + first[0] + m_strideY * first[1] + m_strideZ * first[2];
  const bool knots = m_pointsOnKnots;
  switch (m_order) {
  case 2: return contractOrder<2>(knots, dir, c, m_strideY, m_strideZ, w[0], w[1], w[2], coeffs);
  case 3: return contractOrder<3>(knots, dir, c, m_strideY, m_strideZ, w[0], w[1], w[2], coeffs);
  case 4: return contractOrder<4>(knots, dir, c, m_strideY, m_strideZ, w[0], w[1], w[2], coeffs);
  case 5: return contractOrder<5>(knots, dir, c, m_strideY, m_strideZ, w[0], w[1], w[2], coeffs);
  case 6: return contractOrder<6>(knots, dir, c, m_strideY, m_strideZ, w[0], w[1], w[2], coeffs);
  case 7: return contractOrder<7>(knots, dir, c, m_strideY, m_strideZ, w[0], w[1], w[2], coeffs);
  default: return contractOrder<8>(knots, dir, c, m_strideY, m_strideZ, w[0], w[1], w[2], coeffs);
  }
}

namespace {

/// polynomialCrossing() for a degree known at compile time (Degree > 0: the Horner loops
/// unrolled) or given (Degree = 0); the same arithmetic either way.
template <int Degree>
double crossingOfDegree(const double* coeffs, int degree, bool interior0, double tau) {
  if constexpr (Degree > 0) degree = Degree;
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

} // namespace

double polynomialCrossing(const double* coeffs, int degree, bool interior0, double tau) {
  switch (degree) { // the degrees of the cubic's edges: axis 3, face diagonal 6, body diagonal 9
  case 3: return crossingOfDegree<3>(coeffs, degree, interior0, tau);
  case 6: return crossingOfDegree<6>(coeffs, degree, interior0, tau);
  case 9: return crossingOfDegree<9>(coeffs, degree, interior0, tau);
  default: return crossingOfDegree<0>(coeffs, degree, interior0, tau);
  }
}

double LatticeEdgeSpline::crossing(const std::array<std::size_t, 3>& p, unsigned dir, bool interior0, double tau) const {
  double coeffs[kMaxDegree + 1];
  const int degree = edgePolynomial(p, dir, coeffs);
  return polynomialCrossing(coeffs, degree, interior0, tau);
}

} // namespace splinewave::implicit
