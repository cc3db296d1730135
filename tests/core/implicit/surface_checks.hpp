// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Checks shared by the isosurface tests: closedness (every edge in exactly two triangles, used
// once in each direction) and orientation against a reference gradient.
#include "splinewave/implicit/indexed_surface.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <map>

namespace splinewave::test {

/// Number of directed edges that are not matched by exactly one opposite edge (0 for a closed,
/// consistently oriented surface).
inline std::size_t unmatchedEdges(const implicit::IndexedSurface& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : s.triangles)
    for (int i = 0; i < 3; ++i) ++directed[{t[std::size_t(i)], t[std::size_t((i + 1) % 3)]}];
  std::size_t bad = 0;
  for (const auto& [e, n] : directed) {
    const auto it = directed.find({e.second, e.first});
    bad += (n != 1 || it == directed.end() || it->second != 1);
  }
  return bad;
}

/// Unnormalised normal of triangle \p t (right-hand rule).
inline std::array<double, 3> triangleNormal(const implicit::IndexedSurface& s, const std::array<std::uint32_t, 3>& t) {
  const auto& a = s.points[t[0]];
  const auto& b = s.points[t[1]];
  const auto& c = s.points[t[2]];
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

/// Fraction of non-degenerate triangles whose normal points along \p direction(centroid).
inline double fractionAlong(const implicit::IndexedSurface& s,
                            const std::function<std::array<double, 3>(const std::array<double, 3>&)>& direction) {
  std::size_t good = 0, counted = 0;
  for (const auto& t : s.triangles) {
    const auto n = triangleNormal(s, t);
    if (std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) < 1e-12) continue;
    std::array<double, 3> c{};
    for (int k = 0; k < 3; ++k) c[std::size_t(k)] = (s.points[t[0]][std::size_t(k)] + s.points[t[1]][std::size_t(k)] + s.points[t[2]][std::size_t(k)]) / 3.0;
    const auto d = direction(c);
    good += n[0] * d[0] + n[1] * d[1] + n[2] * d[2] > 0.0;
    ++counted;
  }
  return counted ? double(good) / double(counted) : 0.0;
}

} // namespace splinewave::test
