// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §4.1, Figs. 12 and 14: recursive tree-structured point insertion for curves
// (y-distance for non-parametric data, distance to the chord for parametric curves).
#include "splinewave/mesh/curve_insertion.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace splinewave::mesh {
namespace {

// distance(k, first, last): distance of sample k to the segment first–last.
using Distance = std::function<double(std::size_t, std::size_t, std::size_t)>;

CurveInsertion refine(std::size_t n, double epsilon, const Distance& distance) {
  if (n < 2) throw InvalidArgument("curve insertion: a curve needs at least 2 samples, got " + std::to_string(n));
  if (!(epsilon >= 0)) throw InvalidArgument("curve insertion: epsilon must be ≥ 0");
  CurveInsertion out;
  out.tree.push_back({0, n - 1, 0, -1, -1});
  std::vector<std::uint8_t> kept(n, 0);
  kept[0] = kept[n - 1] = 1;
  std::vector<std::size_t> work{0};
  while (!work.empty()) {
    const std::size_t node = work.back();
    work.pop_back();
    const std::size_t a = out.tree[node].first, b = out.tree[node].last;
    double worst = -1.0;
    std::size_t at = a;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double d = distance(k, a, b);
      if (d > worst) {
        worst = d;
        at = k;
      }
    }
    if (!(worst > epsilon)) {
      out.maxError = std::max(out.maxError, std::max(worst, 0.0));
      continue;
    }
    kept[at] = 1;
    out.tree[node].split = at;
    out.tree[node].left = std::ptrdiff_t(out.tree.size());
    out.tree.push_back({a, at, 0, -1, -1});
    out.tree[node].right = std::ptrdiff_t(out.tree.size());
    out.tree.push_back({at, b, 0, -1, -1});
    work.push_back(std::size_t(out.tree[node].right));
    work.push_back(std::size_t(out.tree[node].left));
  }
  for (std::size_t i = 0; i < n; ++i)
    if (kept[i]) out.kept.push_back(i);
  return out;
}

} // namespace

CurveInsertion insertCurvePoints(std::span<const double> f, double epsilon) {
  CurveInsertion out = refine(f.size(), epsilon, [&](std::size_t k, std::size_t a, std::size_t b) {
    const double t = double(k - a) / double(b - a);
    return std::abs(f[k] - ((1 - t) * f[a] + t * f[b]));
  });
  for (std::size_t i : out.kept) out.polyline.points.push_back({double(i), f[i], 0.0});
  return out;
}

CurveInsertion insertParametricCurvePoints(std::span<const double> coords, std::size_t n, std::size_t dim, double epsilon) {
  if (dim != 2 && dim != 3) throw InvalidArgument("curve insertion: dim must be 2 or 3, got " + std::to_string(dim));
  if (coords.size() != n * dim) throw InvalidArgument("curve insertion: coords must hold n · dim values");
  auto P = [&](std::size_t i, std::size_t c) { return coords[i + n * c]; };
  CurveInsertion out = refine(n, epsilon, [&](std::size_t k, std::size_t a, std::size_t b) {
    double ab2 = 0, t = 0;
    for (std::size_t c = 0; c < dim; ++c) {
      const double u = P(b, c) - P(a, c);
      ab2 += u * u;
      t += (P(k, c) - P(a, c)) * u;
    }
    t = ab2 > 0 ? std::clamp(t / ab2, 0.0, 1.0) : 0.0;
    double d2 = 0;
    for (std::size_t c = 0; c < dim; ++c) {
      const double d = P(k, c) - (P(a, c) + t * (P(b, c) - P(a, c)));
      d2 += d * d;
    }
    return std::sqrt(d2);
  });
  for (std::size_t i : out.kept) out.polyline.points.push_back({P(i, 0), P(i, 1), dim == 3 ? P(i, 2) : 0.0});
  return out;
}

CurveInsertion insertCurvePoints(const grid::Grid& grid, double epsilon) {
  if (grid.values.size() != grid.size()) throw InvalidArgument("curve insertion: grid values do not match its dims");
  if (grid.rank() == 1) return insertCurvePoints(std::span<const double>(grid.values), epsilon);
  if (grid.rank() == 2 && (grid.dims[1] == 2 || grid.dims[1] == 3))
    return insertParametricCurvePoints(grid.values, grid.dims[0], grid.dims[1], epsilon);
  throw InvalidArgument("curve insertion: the grid must have dims {n} or {n, 2|3}");
}

} // namespace splinewave::mesh
