// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §3.3, Fig. 10: constraint polylines force dense meshes along a path; their lossless
// vertices are inserted into the triangulation.
#include "splinewave/mesh/constraint_insertion.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

namespace splinewave::mesh {
namespace {

void requireRank2(const constraint::Polyline& p, std::size_t index) {
  if (p.rank != 2)
    throw InvalidArgument("constraints: polyline " + std::to_string(index) + " has rank " + std::to_string(p.rank) +
                          "; 2-D point insertion takes rank-2 polylines");
  constraint::validatePolyline(p, index);
}

double pointBoxDistance2(double px, double py, double x0, double y0, double x1, double y1) {
  const double dx = std::max({x0 - px, 0.0, px - x1}), dy = std::max({y0 - py, 0.0, py - y1});
  return dx * dx + dy * dy;
}

double pointSegmentDistance2(double px, double py, double ax, double ay, double bx, double by) {
  const double ux = bx - ax, uy = by - ay, len2 = ux * ux + uy * uy;
  double t = len2 > 0 ? ((px - ax) * ux + (py - ay) * uy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = ax + t * ux - px, dy = ay + t * uy - py;
  return dx * dx + dy * dy;
}

// Liang–Barsky: does segment a–b meet the closed box?
bool segmentHitsBox(double ax, double ay, double bx, double by, double x0, double y0, double x1, double y1) {
  double t0 = 0, t1 = 1;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {ax - x0, x1 - ax, ay - y0, y1 - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}

} // namespace

bool boxNearPolyline(double x0, double y0, double x1, double y1, const constraint::Polyline& p) {
  const std::size_t n = p.vertexCount();
  const double w2 = p.width * p.width;
  auto X = [&](std::size_t i) { return p.coords[2 * i]; };
  auto Y = [&](std::size_t i) { return p.coords[2 * i + 1]; };
  if (n == 1) return pointBoxDistance2(X(0), Y(0), x0, y0, x1, y1) <= w2;
  const std::size_t segments = p.closed && n > 2 ? n : n - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const std::size_t a = s, b = (s + 1) % n;
    if (segmentHitsBox(X(a), Y(a), X(b), Y(b), x0, y0, x1, y1)) return true;
    double d2 = std::min(pointBoxDistance2(X(a), Y(a), x0, y0, x1, y1), pointBoxDistance2(X(b), Y(b), x0, y0, x1, y1));
    const double cx[4] = {x0, x1, x0, x1}, cy[4] = {y0, y0, y1, y1};
    for (int k = 0; k < 4; ++k) d2 = std::min(d2, pointSegmentDistance2(cx[k], cy[k], X(a), Y(a), X(b), Y(b)));
    if (d2 <= w2) return true;
  }
  return false;
}

std::size_t refineAlongPolylines(Quadtree& tree, const std::vector<constraint::Polyline>& polylines, int maxLevel) {
  for (std::size_t i = 0; i < polylines.size(); ++i) requireRank2(polylines[i], i);
  if (polylines.empty()) return 0;
  std::size_t splits = 0;
  std::vector<std::int32_t> work = tree.leaves();
  while (!work.empty()) {
    const std::int32_t c = work.back();
    work.pop_back();
    if (!tree.canSplit(c) || tree.cell(c).level >= maxLevel) continue;
    const QuadCell q = tree.cell(c);
    bool near = false;
    for (const auto& p : polylines)
      if ((near = boxNearPolyline(q.x0, q.y0, q.x1, q.y1, p))) break;
    if (!near) continue;
    const std::int32_t first = tree.split(c);
    ++splits;
    for (std::int32_t k = 0; k < tree.cell(c).childCount; ++k) work.push_back(first + k);
  }
  return splits;
}

std::vector<std::uint8_t> latticeNearPolylines(std::size_t n0, std::size_t n1,
                                               const std::vector<constraint::Polyline>& polylines) {
  for (std::size_t i = 0; i < polylines.size(); ++i) requireRank2(polylines[i], i);
  if (n0 < 2 || n1 < 2) throw InvalidArgument("latticeNearPolylines: the grid must be at least 2 × 2");
  std::vector<std::uint8_t> out(n0 * n1, 0);
  const std::int64_t c0 = std::int64_t(n0) - 2, c1 = std::int64_t(n1) - 2; // the last cell's corner
  for (const constraint::Polyline& p : polylines) {
    const std::size_t n = p.vertexCount();
    const std::size_t pieces = n == 1 ? 1 : (p.closed && n > 2 ? n : n - 1);
    for (std::size_t s = 0; s < pieces; ++s) {
      // one segment (or the lone vertex) at a time: only the cells around it are tested
      constraint::Polyline piece;
      piece.width = p.width;
      const std::size_t b = n == 1 ? 0 : (s + 1) % n;
      piece.coords = {p.coords[2 * s], p.coords[2 * s + 1]};
      piece.values = {p.values[s]};
      if (n > 1) {
        piece.coords.insert(piece.coords.end(), {p.coords[2 * b], p.coords[2 * b + 1]});
        piece.values.push_back(p.values[b]);
      }
      const double lx = std::min(piece.coords.front(), piece.coords[piece.coords.size() - 2]) - p.width;
      const double hx = std::max(piece.coords.front(), piece.coords[piece.coords.size() - 2]) + p.width;
      const double ly = std::min(piece.coords[1], piece.coords.back()) - p.width;
      const double hy = std::max(piece.coords[1], piece.coords.back()) + p.width;
      const std::int64_t x0 = std::clamp<std::int64_t>(std::int64_t(std::floor(lx)) - 1, 0, c0);
      const std::int64_t x1 = std::clamp<std::int64_t>(std::int64_t(std::ceil(hx)), 0, c0);
      const std::int64_t y0 = std::clamp<std::int64_t>(std::int64_t(std::floor(ly)) - 1, 0, c1);
      const std::int64_t y1 = std::clamp<std::int64_t>(std::int64_t(std::ceil(hy)), 0, c1);
      for (std::int64_t y = y0; y <= y1; ++y)
        for (std::int64_t x = x0; x <= x1; ++x)
          if (boxNearPolyline(double(x), double(y), double(x + 1), double(y + 1), piece))
            for (std::int64_t dy = 0; dy <= 1; ++dy)
              for (std::int64_t dx = 0; dx <= 1; ++dx) out[std::size_t(x + dx) + n0 * std::size_t(y + dy)] = 1;
    }
  }
  return out;
}

void insertPolylineVertices(const Quadtree& tree, const std::vector<constraint::Polyline>& polylines,
                            std::vector<LatticeTriangle>& triangles, std::vector<std::array<double, 3>>& extraPoints,
                            std::vector<std::pair<std::int32_t, double>>& overrides) {
  for (std::size_t i = 0; i < polylines.size(); ++i) requireRank2(polylines[i], i);
  if (polylines.empty()) return;
  const std::int32_t n0 = std::int32_t(tree.n0()), n1 = std::int32_t(tree.n1());
  const std::int32_t lattice = n0 * n1;
  std::unordered_map<std::int32_t, std::vector<std::size_t>> byLeaf;
  for (std::size_t t = 0; t < triangles.size(); ++t) byLeaf[triangles[t].cell].push_back(t);
  auto coord = [&](std::int32_t v, double& x, double& y) {
    if (v < lattice) {
      x = double(v % n0);
      y = double(v / n0);
    } else {
      x = extraPoints[std::size_t(v - lattice)][0];
      y = extraPoints[std::size_t(v - lattice)][1];
    }
  };
  auto add = [&](LatticeTriangle t) {
    byLeaf[t.cell].push_back(triangles.size());
    triangles.push_back(t);
  };
  constexpr double kTol = 1e-9;
  for (std::size_t pi = 0; pi < polylines.size(); ++pi) {
    const auto& pl = polylines[pi];
    for (std::size_t vi = 0; vi < pl.vertexCount(); ++vi) {
      const double px = pl.coords[2 * vi], py = pl.coords[2 * vi + 1], value = pl.values[vi];
      if (!(px >= 0 && py >= 0 && px <= n0 - 1 && py <= n1 - 1))
        throw InvalidArgument("constraints: polyline " + std::to_string(pi) + " vertex " + std::to_string(vi) +
                              " lies outside the grid");
      const std::int32_t fx = std::min<std::int32_t>(std::int32_t(std::floor(px)), n0 - 2);
      const std::int32_t fy = std::min<std::int32_t>(std::int32_t(std::floor(py)), n1 - 2);
      std::vector<std::int32_t> leaves;
      for (int dy = -1; dy <= 0; ++dy)
        for (int dx = -1; dx <= 0; ++dx)
          if (fx + dx >= 0 && fy + dy >= 0) {
            const std::int32_t leaf = tree.leafAt(fx + dx, fy + dy);
            if (std::find(leaves.begin(), leaves.end(), leaf) == leaves.end()) leaves.push_back(leaf);
          }
      bool done = false;
      for (std::int32_t leaf : leaves) {
        for (std::size_t ti : byLeaf[leaf]) {
          const LatticeTriangle t = triangles[ti];
          double x[3], y[3];
          for (int a = 0; a < 3; ++a) coord(t.v[a], x[a], y[a]);
          const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
          double w[3];
          for (int a = 0; a < 3; ++a) {
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            w[a] = ((x[c] - x[b]) * (py - y[b]) - (y[c] - y[b]) * (px - x[b])) / area;
          }
          if (w[0] < -kTol || w[1] < -kTol || w[2] < -kTol) continue;
          int zeros = 0, zero = -1, one = -1;
          for (int a = 0; a < 3; ++a) {
            if (std::abs(w[a]) <= kTol) {
              ++zeros;
              zero = a;
            } else {
              one = a;
            }
          }
          if (zeros >= 2) { // on a vertex
            const std::int32_t v = t.v[one];
            if (v < lattice) overrides.emplace_back(v, value);
            else extraPoints[std::size_t(v - lattice)][2] = value;
            done = true;
            break;
          }
          const std::int32_t p = lattice + std::int32_t(extraPoints.size());
          extraPoints.push_back({px, py, value});
          if (zeros == 0) {
            triangles[ti] = {{t.v[0], t.v[1], p}, t.cell};
            add({{t.v[1], t.v[2], p}, t.cell});
            add({{t.v[2], t.v[0], p}, t.cell});
            done = true;
            break;
          }
          // on the edge a–b opposite vertex `zero`
          const std::int32_t a = t.v[(zero + 1) % 3], b = t.v[(zero + 2) % 3], c = t.v[zero];
          triangles[ti] = {{a, p, c}, t.cell};
          add({{p, b, c}, t.cell});
          for (std::int32_t leaf2 : leaves) {
            bool found = false;
            for (std::size_t tj : byLeaf[leaf2]) {
              const LatticeTriangle u = triangles[tj];
              for (int e = 0; e < 3 && !found; ++e) {
                if (u.v[e] == b && u.v[(e + 1) % 3] == a) {
                  const std::int32_t d = u.v[(e + 2) % 3];
                  triangles[tj] = {{b, p, d}, u.cell};
                  add({{p, a, d}, u.cell});
                  found = true;
                }
              }
              if (found) break;
            }
            if (found) break;
          }
          done = true;
          break;
        }
        if (done) break;
      }
    }
  }
}

} // namespace splinewave::mesh
