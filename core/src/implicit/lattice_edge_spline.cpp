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
#include <cstring>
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

namespace {

/// Two doubles in one SSE2 register (GCC / Clang vector extension; plain x86-64 has it).
typedef double V2 __attribute__((vector_size(16)));

inline V2 load2(const double* p) {
  V2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline V2 splat(double x) { return V2{x, x}; }

/// out[d] = Σ_j e[j] · taylor[j · 4 + d], d = 0…3: a moving axis' 4 × 4 Taylor weights applied.
inline void applyTaylor(const double (&e)[4], const double* taylor, double* out) {
  V2 low = splat(e[0]) * load2(taylor) + splat(e[1]) * load2(taylor + 4);
  V2 high = splat(e[0]) * load2(taylor + 2) + splat(e[1]) * load2(taylor + 6);
  low += splat(e[2]) * load2(taylor + 8) + splat(e[3]) * load2(taylor + 12);
  high += splat(e[2]) * load2(taylor + 10) + splat(e[3]) * load2(taylor + 14);
  std::memcpy(out, &low, sizeof low);
  std::memcpy(out + 2, &high, sizeof high);
}

/// contract<4, Dir, true>() for the axis directions, vectorised over the 4 contiguous x
/// coefficients (the fixed axes' 3 nonzero values on the knots; a fixed x axis' fourth value is
/// 0, so reading its coefficient costs nothing).
int cubicAxisEdge(unsigned dir, const double* c, std::size_t sy, std::size_t sz, const double* wx, const double* wy,
                  const double* wz, double* out) {
  if (dir == 1) { // x moves: the yz-weighted sums of the 4 x coefficients, then x's Taylor weights
    V2 low = splat(0.0), high = splat(0.0);
    for (int b = 0; b < 3; ++b)
      for (int cz = 0; cz < 3; ++cz) {
        const double* row = c + sy * std::size_t(b) + sz * std::size_t(cz);
        const V2 w = splat(wy[b] * wz[cz]);
        low += w * load2(row);
        high += w * load2(row + 2);
      }
    const double e[4] = {low[0], low[1], high[0], high[1]};
    applyTaylor(e, wx, out);
    return 3;
  }
  // y or z moves: per moving basis j, the x-weighted sum of the fixed axis' 3 rows.
  const V2 x01 = V2{wx[0], wx[1]}, x23 = V2{wx[2], wx[3]};
  const bool alongY = dir == 2;
  const std::size_t moving = alongY ? sy : sz, fixed = alongY ? sz : sy;
  const double* w = alongY ? wz : wy;
  double e[4];
  for (int j = 0; j < 4; ++j) {
    V2 low = splat(0.0), high = splat(0.0);
    for (int f = 0; f < 3; ++f) {
      const double* row = c + moving * std::size_t(j) + fixed * std::size_t(f);
      low += splat(w[f]) * load2(row);
      high += splat(w[f]) * load2(row + 2);
    }
    const V2 sum = low * x01 + high * x23;
    e[j] = sum[0] + sum[1];
  }
  applyTaylor(e, alongY ? wy : wz, out);
  return 3;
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
  if (m_order == 4 && knots && (dir == 1 || dir == 2 || dir == 4))
    return cubicAxisEdge(dir, c, m_strideY, m_strideZ, w[0], w[1], w[2], coeffs);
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

namespace {

/// The roots of up to kLanes cubics side by side: h_l(t) = sign_l · (Σ_d c_l[d] t^d − τ),
/// kFixedSteps safeguarded Newton steps in the bisection brackets of bracketedRoot() on every
/// lane at once, without branches on the data (two lanes per SSE2 register), so that the
/// lanes' latencies (a division per step) overlap; then each lane that has not stopped (its last
/// move ≥ kCrossingTolerance and its bracket wider) goes on alone by the same step. From the
/// secant of the ends Newton stops after about five steps on the MRI's edges.
constexpr std::size_t kLanes = 8;
constexpr int kFixedSteps = 5;

void cubicCrossings(const double (*coeffs)[LatticeEdgeSpline::kMaxDegree + 1], const bool* interior0, std::size_t n,
                    double tau, double* t) {
  constexpr std::size_t kPairs = kLanes / 2;
  V2 c0[kPairs], c1[kPairs], c2[kPairs], c3[kPairs], lo[kPairs], hi[kPairs], x[kPairs], move[kPairs];
  const V2 zero = splat(0.0), one = splat(1.0), half = splat(0.5);
  for (std::size_t q = 0; q < kPairs; ++q) {
    for (std::size_t r = 0; r < 2; ++r) {
      const std::size_t l = 2 * q + r, m = l < n ? l : 0; // spare lanes repeat lane 0
      const double sign = interior0[m] ? 1.0 : -1.0;
      c0[q][r] = sign * (coeffs[m][0] - tau);
      c1[q][r] = sign * coeffs[m][1];
      c2[q][r] = sign * coeffs[m][2];
      c3[q][r] = sign * coeffs[m][3];
    }
    const V2 h0 = c0[q], h1 = ((c3[q] + c2[q]) + c1[q]) + c0[q];
    const V2 secant = h0 / (h0 - h1); // used only where it is defined
    x[q] = (h0 > zero && h1 <= zero && h0 != h1) ? secant : half;
    lo[q] = zero;
    hi[q] = one;
    move[q] = one;
  }
  for (int s = 0; s < kFixedSteps; ++s)
    for (std::size_t q = 0; q < kPairs; ++q) {
      const V2 u = x[q];
      const V2 v = ((c3[q] * u + c2[q]) * u + c1[q]) * u + c0[q];
      const V2 dv = (3.0 * c3[q] * u + 2.0 * c2[q]) * u + c1[q];
      const auto positive = v > zero;
      lo[q] = positive ? u : lo[q];
      hi[q] = positive ? hi[q] : u;
      const V2 newton = u - v / dv; // NaN or ±inf where dv = 0: outside the bracket, bisected
      const V2 inside = (newton > lo[q] && newton < hi[q]) ? newton : half * (lo[q] + hi[q]);
      const V2 next = v == zero ? u : inside;
      const V2 d = next - u;
      move[q] = d < zero ? -d : d;
      x[q] = next;
    }
  // The stragglers alone, in scalars: running the vector steps on until the last lane stops (the
  // others held by masks) made the whole isosurface ~1.6× slower.
  for (std::size_t l = 0; l < n; ++l) {
    const std::size_t q = l / 2, r = l % 2;
    const double a0 = c0[q][r], a1 = c1[q][r], a2 = c2[q][r], a3 = c3[q][r];
    double u = x[q][r], low = lo[q][r], high = hi[q][r], m = move[q][r];
    for (int it = kFixedSteps; it < 200 && m >= kCrossingTolerance && high - low > kCrossingTolerance; ++it) {
      const double v = ((a3 * u + a2) * u + a1) * u + a0;
      const double dv = (3.0 * a3 * u + 2.0 * a2) * u + a1;
      if (v > 0.0)
        low = u;
      else
        high = u;
      const double newton = u - v / dv;
      const double next = v == 0.0 ? u : (newton > low && newton < high) ? newton : 0.5 * (low + high);
      m = std::abs(next - u);
      u = next;
    }
    t[l] = m < kCrossingTolerance ? u : 0.5 * (low + high);
  }
}

/// Whether crossings() searches this edge's cubic with cubicCrossings().
bool laneEdge(int order, unsigned dir) { return order == 4 && (dir == 1 || dir == 2 || dir == 4); }

} // namespace

void LatticeEdgeSpline::crossings(std::span<const Edge> edges, double tau, double* t) const {
  double coeffs[kLanes][kMaxDegree + 1];
  bool interior0[kLanes];
  for (std::size_t first = 0; first < edges.size();) {
    // The next run of up to kLanes axis edges of a cubic goes side by side; other edges alone.
    std::size_t n = 0;
    for (; n < kLanes && first + n < edges.size() && laneEdge(m_order, edges[first + n].dir); ++n) {
      const Edge& e = edges[first + n];
      edgePolynomial(e.p, e.dir, coeffs[n]);
      interior0[n] = e.interior0;
    }
    if (n == 0) {
      const int degree = edgePolynomial(edges[first].p, edges[first].dir, coeffs[0]);
      t[first] = polynomialCrossing(coeffs[0], degree, edges[first].interior0, tau);
      ++first;
      continue;
    }
    cubicCrossings(coeffs, interior0, n, tau, t + first);
    first += n;
  }
}

double LatticeEdgeSpline::crossing(const std::array<std::size_t, 3>& p, unsigned dir, bool interior0, double tau) const {
  const Edge edge{p, dir, interior0};
  double t;
  crossings({&edge, 1}, tau, &t);
  return t;
}

} // namespace splinewave::implicit
