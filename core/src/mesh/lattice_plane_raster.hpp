// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Internal: the worst lattice sample of a triangle with lattice corners — the vertical distance
// between the samples inside or on the triangle and the plane through its three corner samples,
// found row by row with exact integer spans (no sample is missed or counted outside).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace splinewave::mesh::detail {

/// The largest grid side planeError is exact for.
constexpr std::int64_t kMaxLatticeSide = std::int64_t(1) << 20;

/// ⌊v⌋ for |v| < 2^62 without a library call.
inline std::int64_t floorOf(double v) {
  const auto i = std::int64_t(v);
  return double(i) > v ? i - 1 : i;
}

struct PlaneError {
  double error = 0.0;         ///< max |h − plane| over the closed triangle (0 if only corners are worst)
  std::int32_t sample = -1;   ///< linear index of the first worst sample, −1 when error is 0
  std::size_t visited = 0;    ///< samples looked at
  bool stopped = false;       ///< stopped early: a sample exceeded the limit
};

/// Scans the counter-clockwise triangle with corners (x[k], y[k]) (lattice coordinates of an n0-wide
/// grid whose values are \p h, x fastest; both sides ≤ kMaxLatticeSide); stops at the first row whose error exceeds \p limit
/// (pass +inf to scan everything).
inline PlaneError planeError(const double* h, std::int64_t n0, const std::int64_t x[3], const std::int64_t y[3],
                             double limit) {
  PlaneError out;
  const double za = h[x[0] + n0 * y[0]], zb = h[x[1] + n0 * y[1]], zc = h[x[2] + n0 * y[2]];
  const double det = double((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
  if (!(det > 0)) return out;
  const double gx = ((zb - za) * double(y[2] - y[0]) - (zc - za) * double(y[1] - y[0])) / det;
  const double gy = (double(x[1] - x[0]) * (zc - za) - double(x[2] - x[0]) * (zb - za)) / det;
  const std::int64_t ymin = std::min({y[0], y[1], y[2]}), ymax = std::max({y[0], y[1], y[2]});
  // Each edge u→w bounds the row's span where it crosses it: inside means dy · (c − ux) ≤ (wx − ux)(r − uy)
  // (dy = wy − uy), an upper bound for dy > 0, a lower one for dy < 0. With sides ≤ 2^20 samples
  // (kMaxLatticeSide) the crossing in doubles is within 2^-30 of the exact rational, and a lattice
  // column off an edge is at least 1 / |dy| ≥ 2^-20 from it, so rounding with a 1e-7 margin gives
  // exactly the closed span. A counter-clockwise triangle has one such edge on one side spanning
  // all its rows and one or two on the other, meeting at the middle vertex (where both give its
  // column); an edge bounds nothing on the rows it does not span (the triangle is convex) and a
  // horizontal one nothing at all. So a row needs two crossings: the bounds of the edges that
  // span it, the lower ones below the middle vertex's row (`split`), the upper ones from it on.
  struct Bound {
    double x = 0.0, inv = 0.0; // crossing at row r: x + inv · (r − y)
    std::int64_t y = 0, top = 0; // top: the edge's lowest row
  };
  Bound hiLow, hiHigh, loLow, loHigh;
  int his = 0, los = 0;
  for (int k = 0; k < 3; ++k) {
    const int l = k == 2 ? 0 : k + 1;
    const std::int64_t dy = y[l] - y[k];
    if (dy == 0) continue;
    const Bound b{double(x[k]), double(x[l] - x[k]) / double(dy), y[k], std::min(y[k], y[l])};
    Bound &low = dy > 0 ? hiLow : loLow, &high = dy > 0 ? hiHigh : loHigh;
    int& count = dy > 0 ? his : los;
    if (count++ == 0) low = high = b;
    else if (b.top < low.top) low = b;
    else high = b;
  }
  if (his == 0 || los == 0) return out; // not a proper triangle
  const std::int64_t split = std::max(hiHigh.top, loHigh.top);
  constexpr double kMargin = 1e-7;
  double best = -1.0, bestBase = 0.0;
  std::int64_t bestRow = -1, bestLo = 0, bestHi = -1;
  for (std::int64_t r = ymin; r <= ymax; ++r) {
    const Bound& hb = r < split ? hiLow : hiHigh;
    const Bound& lb = r < split ? loLow : loHigh;
    const std::int64_t hi = floorOf(hb.x + hb.inv * double(r - hb.y) + kMargin);
    const std::int64_t lo = -floorOf(-(lb.x + lb.inv * double(r - lb.y)) + kMargin); // ⌈cross − margin⌉
    if (lo > hi) continue;
    const double* row = h + r * n0;
    const double base = za + gy * double(r - y[0]) - gx * double(x[0]);
    out.visited += std::size_t(hi - lo + 1);
    if (hi - lo < 4) { // a short row (most rows of small triangles): where its worst is, as it goes
      double dc = double(lo);
      for (std::int64_t c = lo; c <= hi; ++c, dc += 1.0) {
        const double e = std::fabs(row[c] - (base + gx * dc));
        if (e > best) {
          best = e;
          bestRow = r;
          bestLo = bestHi = c;
          bestBase = base;
        }
      }
    } else {
      // four independent maxima and the column as a running double (exact: integers below 2^53)
      // keep the loop free of conversions and long dependency chains
      double m0 = 0.0, m1 = 0.0, m2 = 0.0, m3 = 0.0, dc = double(lo);
      std::int64_t c = lo;
      for (; c + 3 <= hi; c += 4, dc += 4.0) {
        const double e0 = std::fabs(row[c] - (base + gx * dc)), e1 = std::fabs(row[c + 1] - (base + gx * (dc + 1.0)));
        const double e2 = std::fabs(row[c + 2] - (base + gx * (dc + 2.0))), e3 = std::fabs(row[c + 3] - (base + gx * (dc + 3.0)));
        m0 = e0 > m0 ? e0 : m0;
        m1 = e1 > m1 ? e1 : m1;
        m2 = e2 > m2 ? e2 : m2;
        m3 = e3 > m3 ? e3 : m3;
      }
      for (; c <= hi; ++c, dc += 1.0) {
        const double e = std::fabs(row[c] - (base + gx * dc));
        m0 = e > m0 ? e : m0;
      }
      const double rowMax = std::max(std::max(m0, m1), std::max(m2, m3));
      if (rowMax > best) { // where it is is looked up once, at the end
        best = rowMax;
        bestRow = r;
        bestLo = lo;
        bestHi = hi;
        bestBase = base;
      }
    }
    if (best > limit) {
      out.stopped = true;
      break;
    }
  }
  if (bestRow >= 0) { // the worst row's first largest sample (its maximum, recomputed alike)
    const double* row = h + bestRow * n0;
    best = -1.0;
    for (std::int64_t k = bestLo; k <= bestHi; ++k) {
      const double e = std::fabs(row[k] - (bestBase + gx * double(k)));
      if (e > best) {
        best = e;
        out.sample = std::int32_t(k + n0 * bestRow);
      }
    }
  }
  out.error = std::max(best, 0.0);
  // A corner is never the worst sample (its error is round-off of the plane through it).
  for (int k = 0; k < 3; ++k)
    if (out.sample == std::int32_t(x[k] + n0 * y[k])) {
      out.error = 0.0;
      out.sample = -1;
    }
  return out;
}

} // namespace splinewave::mesh::detail
