// SPDX-License-Identifier: AGPL-3.0-or-later
// Local oracle (paper §2.3): Gaussian weighting around ellipsoidal regions of interest, made
// support-aware — a basis function counts as inside as soon as its support box reaches into the
// region, so no wavelet ranging into the region is rejected early ("electronic magnifying glass").
#include "splinewave/oracle/local_oracle.hpp"

#include "splinewave/error.hpp"
#include "splinewave/wavelet/operators.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

namespace splinewave::oracle {

// ---------------------------------------------------------------------------------------------
// Support boxes

SupportBoxes::SupportBoxes(const wavelet::PyramidLayout& layout, const std::vector<std::size_t>& finestIntervals)
    : m_layout(layout) {
  const std::size_t rank = layout.rank();
  assert(finestIntervals.size() == rank);
  const int k = layout.order;
  m_coarseCount = grid::NdArray::count(layout.scalingDims(0));
  m_scaling.assign(rank, {});
  m_wavelet.assign(rank, {});
  for (std::size_t a = 0; a < rank; ++a) {
    const double nM = double(finestIntervals[a]);
    // Level j knot t_i = clamp((i − k + 1)/n_j, 0, 1), in sample units.
    auto knot = [&](long i, std::size_t nj) {
      return nM * std::clamp(double(i - k + 1) / double(nj), 0.0, 1.0);
    };
    const int levels = std::max(layout.levels, 1);
    for (int j = 0; j < levels; ++j) {
      const std::size_t nj = layout.intervals(a, j);
      std::vector<Interval> sc(nj + std::size_t(k) - 1);
      for (std::size_t i = 0; i < sc.size(); ++i) sc[i] = {knot(long(i), nj), knot(long(i) + k, nj)};
      m_scaling[a].push_back(std::move(sc));
      if (j >= layout.levels) continue;
      const auto ops = wavelet::levelOperators(k, nj);
      const wavelet::BandedRows qt = ops->q.transposed(); // row m = column m of Q
      std::vector<Interval> wv(nj);
      for (std::size_t m = 0; m < nj; ++m) {
        const double* v = qt.rowValues(m);
        std::size_t f = 0, l = qt.rowLength(m);
        while (f < l && v[f] == 0.0) ++f;
        while (l > f && v[l - 1] == 0.0) --l;
        const std::size_t r0 = qt.firstCol(m) + f, r1 = qt.firstCol(m) + l - 1;
        wv[m] = {knot(long(r0), 2 * nj), knot(long(r1) + k, 2 * nj)};
      }
      m_wavelet[a].push_back(std::move(wv));
    }
  }
  std::size_t pos = m_coarseCount;
  for (int j = 0; j < layout.levels; ++j)
    for (std::size_t b = 1; b <= layout.bandCount(); ++b) {
      m_bandBegins.push_back(pos);
      pos += grid::NdArray::count(layout.bandDims(j, b));
    }
}

const std::vector<SupportBoxes::Interval>& SupportBoxes::axisIntervals(std::size_t axis, int level, bool wavelet) const {
  return wavelet ? m_wavelet[axis][std::size_t(level)] : m_scaling[axis][std::size_t(level)];
}

void SupportBoxes::box(std::size_t flat, double* lo, double* hi) const {
  const std::size_t rank = m_layout.rank();
  int level = 0;
  std::size_t band = 0, offset = flat;
  if (flat >= m_coarseCount) {
    const auto it = std::upper_bound(m_bandBegins.begin(), m_bandBegins.end(), flat);
    const std::size_t bi = std::size_t(it - m_bandBegins.begin()) - 1;
    level = int(bi / m_layout.bandCount());
    band = bi % m_layout.bandCount() + 1;
    offset = flat - m_bandBegins[bi];
  }
  const std::vector<std::size_t> dims = band ? m_layout.bandDims(level, band) : m_layout.scalingDims(0);
  for (std::size_t a = 0; a < rank; ++a) {
    const std::size_t i = offset % dims[a];
    offset /= dims[a];
    const Interval& iv = axisIntervals(a, level, (band >> a) & 1)[i];
    lo[a] = iv.lo;
    hi[a] = iv.hi;
  }
}

// ---------------------------------------------------------------------------------------------
// Distance between a box and a solid ellipsoid

namespace {

constexpr std::size_t kMaxRank = 8;

/// A validated region with its rotation matrix R (row-major, column i = semi-axis i) and the
/// normalised metric M = R S⁻² Rᵀ (so the region is (p − c)ᵀ M (p − c) ≤ 1).
struct Prepared {
  std::size_t rank = 0;
  std::array<double, kMaxRank> c{}, s{};
  std::array<double, kMaxRank * kMaxRank> r{}, m{};
  double sMin = 0, sMax = 0, falloff = 0, strength = 1;
  double reach = 0; ///< beyond this distance the weight is 1 to within 1e-9
};

Prepared prepare(const Region& region, std::size_t rank) {
  if (rank == 0 || rank > kMaxRank) throw InvalidArgument("region: unsupported rank " + std::to_string(rank));
  if (region.center.size() != rank || region.semiAxes.size() != rank)
    throw InvalidArgument("region: center and semiAxes need " + std::to_string(rank) + " entries");
  Prepared p;
  p.rank = rank;
  for (std::size_t a = 0; a < rank; ++a) {
    if (!(region.semiAxes[a] > 0.0) || !std::isfinite(region.semiAxes[a]) || !std::isfinite(region.center[a]))
      throw InvalidArgument("region: semiAxes must be positive and finite, center finite");
    p.c[a] = region.center[a];
    p.s[a] = region.semiAxes[a];
  }
  for (std::size_t a = 0; a < rank; ++a) p.r[a * rank + a] = 1.0;
  const auto& rot = region.rotation;
  if (!rot.empty()) {
    if (rank == 2 && rot.size() == 1) {
      const double co = std::cos(rot[0]), si = std::sin(rot[0]);
      p.r[0] = co, p.r[1] = -si, p.r[2] = si, p.r[3] = co;
    } else if (rank == 3 && rot.size() == 3) {
      const double ca = std::cos(rot[0]), sa = std::sin(rot[0]); // z
      const double cb = std::cos(rot[1]), sb = std::sin(rot[1]); // y
      const double cg = std::cos(rot[2]), sg = std::sin(rot[2]); // x
      const double rz[9] = {ca, -sa, 0, sa, ca, 0, 0, 0, 1};
      const double ry[9] = {cb, 0, sb, 0, 1, 0, -sb, 0, cb};
      const double rx[9] = {1, 0, 0, 0, cg, -sg, 0, sg, cg};
      double t[9] = {};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int l = 0; l < 3; ++l) t[i * 3 + j] += rz[i * 3 + l] * ry[l * 3 + j];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          double v = 0;
          for (int l = 0; l < 3; ++l) v += t[i * 3 + l] * rx[l * 3 + j];
          p.r[std::size_t(i * 3 + j)] = v;
        }
    } else {
      throw InvalidArgument("region: rotation needs 1 angle in 2-D, 3 Euler angles in 3-D, or none");
    }
  }
  if (!(region.falloff >= 0.0) || !std::isfinite(region.falloff)) throw InvalidArgument("region: falloff must be ≥ 0");
  if (!(region.strength >= 1.0) || !std::isfinite(region.strength)) throw InvalidArgument("region: strength must be ≥ 1");
  for (std::size_t i = 0; i < rank; ++i)
    for (std::size_t j = 0; j < rank; ++j) {
      double v = 0;
      for (std::size_t l = 0; l < rank; ++l) v += p.r[i * rank + l] * p.r[j * rank + l] / (p.s[l] * p.s[l]);
      p.m[i * rank + j] = v;
    }
  p.sMin = *std::min_element(p.s.begin(), p.s.begin() + std::ptrdiff_t(rank));
  p.sMax = *std::max_element(p.s.begin(), p.s.begin() + std::ptrdiff_t(rank));
  p.falloff = region.falloff;
  p.strength = region.strength;
  const double excess = region.strength - 1.0;
  p.reach = excess > 1e-9 && region.falloff > 0 ? region.falloff * std::sqrt(2.0 * std::log(excess / 1e-9)) : 0.0;
  return p;
}

/// (p − c)ᵀ M (p − c).
double normalisedSq(const Prepared& g, const double* p) {
  const std::size_t n = g.rank;
  double q = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double row = 0;
    for (std::size_t j = 0; j < n; ++j) row += g.m[i * n + j] * (p[j] - g.c[j]);
    q += (p[i] - g.c[i]) * row;
  }
  return q;
}

/// Minimises (p − c)ᵀ M (p − c) over the box exactly by enumerating active sets (each variable
/// at lo, at hi, or free; 3^D candidates). Writes the minimiser to \p best, returns the minimum.
double boxedMinimum(const Prepared& g, const double* lo, const double* hi, double* best) {
  const std::size_t n = g.rank;
  std::size_t combos = 1;
  for (std::size_t a = 0; a < n; ++a) combos *= 3;
  double bestQ = std::numeric_limits<double>::infinity();
  std::array<double, kMaxRank> p{};
  std::array<std::size_t, kMaxRank> freeIdx{};
  std::array<double, kMaxRank * (kMaxRank + 1)> sys{};
  for (std::size_t code = 0; code < combos; ++code) {
    std::size_t cc = code, nf = 0;
    for (std::size_t a = 0; a < n; ++a) {
      const std::size_t st = cc % 3;
      cc /= 3;
      if (st == 0) p[a] = lo[a];
      else if (st == 1) p[a] = hi[a];
      else freeIdx[nf++] = a;
    }
    if (nf > 0) {
      // M_FF (p_F − c_F) = −M_FX (p_X − c_X); Gaussian elimination with partial pivoting.
      const std::size_t w = nf + 1;
      for (std::size_t r = 0; r < nf; ++r) {
        const std::size_t i = freeIdx[r];
        double rhs = 0;
        for (std::size_t j = 0; j < n; ++j) {
          bool isFree = false;
          for (std::size_t t = 0; t < nf; ++t) isFree |= freeIdx[t] == j;
          if (!isFree) rhs -= g.m[i * n + j] * (p[j] - g.c[j]);
        }
        for (std::size_t t = 0; t < nf; ++t) sys[r * w + t] = g.m[i * n + freeIdx[t]];
        sys[r * w + nf] = rhs;
      }
      bool singular = false;
      for (std::size_t col = 0; col < nf && !singular; ++col) {
        std::size_t piv = col;
        for (std::size_t r = col + 1; r < nf; ++r)
          if (std::abs(sys[r * w + col]) > std::abs(sys[piv * w + col])) piv = r;
        if (std::abs(sys[piv * w + col]) < 1e-300) {
          singular = true;
          break;
        }
        if (piv != col)
          for (std::size_t t = 0; t < w; ++t) std::swap(sys[col * w + t], sys[piv * w + t]);
        for (std::size_t r = col + 1; r < nf; ++r) {
          const double f = sys[r * w + col] / sys[col * w + col];
          for (std::size_t t = col; t < w; ++t) sys[r * w + t] -= f * sys[col * w + t];
        }
      }
      if (singular) continue;
      bool feasible = true;
      for (std::size_t r = nf; r-- > 0;) {
        double v = sys[r * w + nf];
        for (std::size_t t = r + 1; t < nf; ++t) v -= sys[r * w + t] * (p[freeIdx[t]] - g.c[freeIdx[t]]);
        const std::size_t a = freeIdx[r];
        p[a] = g.c[a] + v / sys[r * w + r];
        const double tol = 1e-12 * (1.0 + std::abs(lo[a]) + std::abs(hi[a]));
        if (p[a] < lo[a] - tol || p[a] > hi[a] + tol) feasible = false;
        p[a] = std::clamp(p[a], lo[a], hi[a]);
      }
      if (!feasible) continue;
    }
    const double q = normalisedSq(g, p.data());
    if (q < bestQ) {
      bestQ = q;
      std::copy(p.begin(), p.begin() + std::ptrdiff_t(n), best);
    }
  }
  return bestQ;
}

/// Nearest point of the solid ellipsoid to \p p (written to \p out); returns the distance.
double projectToEllipsoid(const Prepared& g, const double* p, double* out) {
  const std::size_t n = g.rank;
  std::array<double, kMaxRank> z{};
  double inside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double v = 0;
    for (std::size_t j = 0; j < n; ++j) v += g.r[j * n + i] * (p[j] - g.c[j]); // Rᵀ (p − c)
    z[i] = v;
    inside += (v / g.s[i]) * (v / g.s[i]);
  }
  if (inside <= 1.0) {
    std::copy(p, p + n, out);
    return 0.0;
  }
  // y_i = s_i² z_i / (s_i² + t) with F(t) = Σ (s_i z_i / (s_i² + t))² − 1 = 0, t > 0. F is convex
  // and decreasing, so Newton from a point left of the root converges monotonically.
  double sz2 = 0;
  for (std::size_t i = 0; i < n; ++i) sz2 += g.s[i] * g.s[i] * z[i] * z[i];
  double t = std::max(0.0, std::sqrt(sz2) - g.sMax * g.sMax);
  for (int it = 0; it < 200; ++it) {
    double f = -1.0, df = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double q = g.s[i] * z[i] / (g.s[i] * g.s[i] + t);
      f += q * q;
      df -= 2.0 * q * q / (g.s[i] * g.s[i] + t);
    }
    if (f <= 0.0 || df == 0.0) break;
    const double step = -f / df;
    t += step;
    if (step <= 1e-15 * t) break;
  }
  std::array<double, kMaxRank> y{};
  for (std::size_t i = 0; i < n; ++i) y[i] = g.s[i] * g.s[i] * z[i] / (g.s[i] * g.s[i] + t);
  double dist2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double v = g.c[i];
    for (std::size_t j = 0; j < n; ++j) v += g.r[i * n + j] * y[j];
    out[i] = v;
    dist2 += (p[i] - v) * (p[i] - v);
  }
  return std::sqrt(dist2);
}

/// Distance between the box and the region; returns early with some value ≥ \p cutoff as soon as
/// the distance is proven to be at least \p cutoff.
double preparedDistance(const Prepared& g, const double* lo, const double* hi,
                        double cutoff = std::numeric_limits<double>::infinity()) {
  const std::size_t n = g.rank;
  std::array<double, kMaxRank> p{}, q{};
  // Fast paths: the box point nearest to the centre.
  double dc2 = 0;
  for (std::size_t a = 0; a < n; ++a) {
    p[a] = std::clamp(g.c[a], lo[a], hi[a]);
    dc2 += (p[a] - g.c[a]) * (p[a] - g.c[a]);
  }
  if (dc2 <= g.sMin * g.sMin || normalisedSq(g, p.data()) <= 1.0) return 0.0;
  // Exact intersection test in the region's metric.
  const double rho2 = boxedMinimum(g, lo, hi, p.data());
  if (rho2 <= 1.0 + 1e-12) return 0.0;
  // A point at normalised radius ρ > 1 is at least (ρ − 1)·sMin from the region.
  const double lower = (std::sqrt(rho2) - 1.0) * g.sMin;
  if (lower >= cutoff) return lower;
  // Disjoint convex sets: alternating projections converge to a closest pair (monotonically).
  double dist = projectToEllipsoid(g, p.data(), q.data());
  for (int it = 0; it < 1000; ++it) {
    double move2 = 0;
    for (std::size_t a = 0; a < n; ++a) {
      const double v = std::clamp(q[a], lo[a], hi[a]);
      move2 += (v - p[a]) * (v - p[a]);
      p[a] = v;
    }
    dist = projectToEllipsoid(g, p.data(), q.data());
    if (move2 <= 1e-18 * (1.0 + dist * dist)) break;
  }
  return dist;
}

double preparedWeight(const Prepared& g, const double* lo, const double* hi) {
  const std::size_t n = g.rank;
  double dc2 = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const double v = std::clamp(g.c[a], lo[a], hi[a]) - g.c[a];
    dc2 += v * v;
  }
  // The region lies in the ball of radius sMax: beyond sMax + reach the weight is 1.
  const double far = g.sMax + g.reach;
  if (dc2 > far * far) return 1.0;
  const double dist = preparedDistance(g, lo, hi, g.reach);
  if (dist == 0.0) return g.strength;
  if (g.falloff == 0.0 || dist >= g.reach) return 1.0;
  return 1.0 + (g.strength - 1.0) * std::exp(-dist * dist / (2.0 * g.falloff * g.falloff));
}

} // namespace

double distanceToRegion(const Region& region, const double* lo, const double* hi) {
  return preparedDistance(prepare(region, region.center.size()), lo, hi);
}

// ---------------------------------------------------------------------------------------------
// Weights

Weights::Weights(const wavelet::PyramidLayout& layout, const std::vector<std::size_t>& finestIntervals,
                 const std::vector<Region>& regions) {
  const std::size_t rank = layout.rank();
  if (finestIntervals.size() != rank) throw InvalidArgument("local oracle: finestIntervals must have one entry per axis");
  std::vector<Prepared> prepared;
  for (const Region& r : regions) prepared.push_back(prepare(r, rank));
  m_values.assign(layout.coefficientCount(), 1.0);
  if (prepared.empty()) return;
  const SupportBoxes boxes(layout, finestIntervals);
  std::size_t pos = grid::NdArray::count(layout.scalingDims(0));
  std::vector<double> lo(rank), hi(rank);
  std::vector<std::size_t> idx(rank);
  for (int j = 0; j < layout.levels; ++j)
    for (std::size_t b = 1; b <= layout.bandCount(); ++b) {
      const std::vector<std::size_t> dims = layout.bandDims(j, b);
      std::vector<const std::vector<SupportBoxes::Interval>*> iv(rank);
      for (std::size_t a = 0; a < rank; ++a) iv[a] = &boxes.axisIntervals(a, j, (b >> a) & 1);
      const std::size_t count = grid::NdArray::count(dims);
      std::fill(idx.begin(), idx.end(), 0);
      for (std::size_t t = 0; t < count; ++t) {
        for (std::size_t a = 0; a < rank; ++a) {
          lo[a] = (*iv[a])[idx[a]].lo;
          hi[a] = (*iv[a])[idx[a]].hi;
        }
        double w = 1.0;
        for (const Prepared& g : prepared) w = std::max(w, preparedWeight(g, lo.data(), hi.data()));
        m_values[pos + t] = w;
        for (std::size_t a = 0; a < rank; ++a) {
          if (++idx[a] < dims[a]) break;
          idx[a] = 0;
        }
      }
      pos += count;
    }
}

} // namespace splinewave::oracle
