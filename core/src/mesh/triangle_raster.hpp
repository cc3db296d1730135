// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Internal: the integer samples inside or on a triangle with real-valued (x, y) vertices.
#include <algorithm>
#include <cmath>
#include <cstddef>

namespace splinewave::mesh::detail {

/// Calls f(i, j, w0, w1, w2) for every sample (i, j) of an n0 × n1 grid inside or on the triangle
/// (x[a], y[a]) (1e-9 tolerance), with its barycentric weights; f returns false to stop early.
/// Returns false for a degenerate triangle or an early stop.
template <class F> bool forEachSampleIn(const double x[3], const double y[3], std::size_t n0, std::size_t n1, F&& f) {
  const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (area == 0) return false;
  constexpr double eps = 1e-9;
  const long xa = std::max(0L, long(std::ceil(std::min({x[0], x[1], x[2]}) - eps)));
  const long xb = std::min(long(n0) - 1, long(std::floor(std::max({x[0], x[1], x[2]}) + eps)));
  const long ya = std::max(0L, long(std::ceil(std::min({y[0], y[1], y[2]}) - eps)));
  const long yb = std::min(long(n1) - 1, long(std::floor(std::max({y[0], y[1], y[2]}) + eps)));
  // w_a = (A_a i + B_a j + C_a) / area, the edge function of the edge opposite vertex a
  double A[3], B[3], C[3];
  const double inv = 1.0 / area;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    A[a] = -(y[c] - y[b]) * inv;
    B[a] = (x[c] - x[b]) * inv;
    C[a] = ((y[c] - y[b]) * x[b] - (x[c] - x[b]) * y[b]) * inv;
  }
  for (long j = ya; j <= yb; ++j) {
    const double dj = double(j);
    const double r0 = B[0] * dj + C[0], r1 = B[1] * dj + C[1], r2 = B[2] * dj + C[2];
    for (long i = xa; i <= xb; ++i) {
      const double di = double(i);
      const double w0 = A[0] * di + r0, w1 = A[1] * di + r1, w2 = A[2] * di + r2;
      if (w0 < -eps || w1 < -eps || w2 < -eps) continue;
      if (!f(std::size_t(i), std::size_t(j), w0, w1, w2)) return false;
    }
  }
  return true;
}

} // namespace splinewave::mesh::detail
