// SPDX-License-Identifier: AGPL-3.0-or-later
// Tetrahedra straight from the octree cells (paper §4.2, last paragraph: the N-tree cell
// structure allows fast meshing by look-up tables instead of qhull): a 2:1-balanced octree,
// parity-reflected Kuhn cubes and centre-coned transition cubes, conforming by construction.
#include "splinewave/mesh/octree_tet_split.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <chrono>
#include <limits>

namespace splinewave::mesh {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

using Point = std::array<std::uint32_t, 3>;

/// The boundary vertices of one leaf beyond its corners.
struct LeafBoundary {
  bool any = false;
  bool faceExtra[6] = {};  ///< face 2a + side has a kept edge midpoint or face centre
};

/// A lattice point clipped to the domain (a border cell's box ends at N − 1).
Point clipped(const Octree& t, std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  return {t.clip(0, x), t.clip(1, y), t.clip(2, z)};
}

/// Corner of face (axis a, side) of cell (lo, h) in loop position q (0…3, counter-clockwise in
/// (b, c)), or the midpoint between q and q + 1 (mid = true); clipped to the domain.
Point facePoint(const Octree& t, const Point& lo, std::uint32_t h, std::size_t a, int side, int q, bool mid) {
  static const int loopB[4] = {0, 2, 2, 0}, loopC[4] = {0, 0, 2, 2}; // in units of h/2
  const std::size_t b = (a + 1) % 3, c = (a + 2) % 3;
  int ub = loopB[q], uc = loopC[q];
  if (mid) ub = (ub + loopB[(q + 1) % 4]) / 2, uc = (uc + loopC[(q + 1) % 4]) / 2;
  std::uint64_t p[3] = {lo[0], lo[1], lo[2]};
  p[a] += side ? h : 0;
  p[b] += std::uint64_t(ub) * (h / 2);
  p[c] += std::uint64_t(uc) * (h / 2);
  return clipped(t, p[0], p[1], p[2]);
}

/// Centre of face (axis a, side) of cell (lo, h), clipped.
Point faceCentre(const Octree& t, const Point& lo, std::uint32_t h, std::size_t a, int side) {
  std::uint64_t p[3] = {lo[0], lo[1], lo[2]};
  p[a] += side ? h : 0;
  p[(a + 1) % 3] += h / 2;
  p[(a + 2) % 3] += h / 2;
  return clipped(t, p[0], p[1], p[2]);
}

LeafBoundary inspect(const Octree& t, const OctreeNode& n) {
  LeafBoundary lb;
  const std::uint32_t h = t.cellSize(n);
  if (h < 2) return lb;
  for (std::size_t a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      bool extra = false;
      for (int q = 0; q < 4 && !extra; ++q) {
        const Point m = facePoint(t, n.lo, h, a, side, q, true);
        extra = t.isKept(m[0], m[1], m[2]);
      }
      if (!extra) {
        const Point fc = faceCentre(t, n.lo, h, a, side);
        extra = t.isKept(fc[0], fc[1], fc[2]);
      }
      lb.faceExtra[2 * a + side] = extra;
      lb.any = lb.any || extra;
    }
  return lb;
}

/// Calls emit(p0, p1, p2, p3) for every tetrahedron of leaf \p n (any orientation).
template <class Emit>
void leafTets(const Octree& t, const OctreeNode& n, const LeafBoundary& lb, Emit&& emit) {
  const std::uint32_t h = t.cellSize(n);
  if (!lb.any) {
    // Kuhn split in coordinates reflected along axis a when the cell index lo_a / h is odd.
    std::uint32_t flip[3];
    for (std::size_t a = 0; a < 3; ++a) flip[a] = (n.lo[a] / h) & 1u;
    auto corner = [&](const std::uint32_t u[3]) {
      std::uint64_t p[3];
      for (std::size_t a = 0; a < 3; ++a) p[a] = n.lo[a] + ((u[a] ^ flip[a]) ? std::uint64_t(h) : 0);
      return clipped(t, p[0], p[1], p[2]);
    };
    static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& perm : perms) {
      std::uint32_t u[3] = {0, 0, 0};
      Point v[4];
      v[0] = corner(u);
      for (int s = 0; s < 3; ++s) {
        u[perm[s]] = 1;
        v[s + 1] = corner(u);
      }
      emit(v[0], v[1], v[2], v[3]);
    }
    return;
  }
  // Apex: one of the two corners whose cell indices have equal parity — the faces through such
  // a corner, when they carry no extra vertex, take exactly the diagonal through it — so the
  // cube is coned from that corner over its three far faces; otherwise the cube centre.
  Point apex = clipped(t, n.lo[0] + h / 2, n.lo[1] + h / 2, n.lo[2] + h / 2);
  int apexSides = -1; // bit a: the apex is on the upper side along axis a
  for (unsigned parity = 0; parity < 2 && apexSides < 0; ++parity) {
    int sides = 0;
    bool clean = true;
    for (std::size_t a = 0; a < 3; ++a) {
      const int side = int(((n.lo[a] / h) & 1u) != parity);
      sides |= side << a;
      clean = clean && !lb.faceExtra[2 * a + std::size_t(side)];
    }
    if (clean) apexSides = sides;
  }
  if (apexSides >= 0)
    for (std::size_t a = 0; a < 3; ++a) apex[a] = t.clip(a, n.lo[a] + (((apexSides >> a) & 1) ? std::uint64_t(h) : 0));
  for (std::size_t a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      if (apexSides >= 0 && side == ((apexSides >> a) & 1)) continue; // a face through the apex
      const Point& cc = apex;
      if (lb.faceExtra[2 * a + side]) {
        Point loop[8];
        int len = 0, firstMid = -1;
        for (int q = 0; q < 4; ++q) {
          loop[len++] = facePoint(t, n.lo, h, a, side, q, false);
          const Point m = facePoint(t, n.lo, h, a, side, q, true);
          if (!t.isKept(m[0], m[1], m[2])) continue;
          if (firstMid < 0) firstMid = len;
          loop[len++] = m;
        }
        const Point fc = faceCentre(t, n.lo, h, a, side);
        if (t.isKept(fc[0], fc[1], fc[2])) {
          // A finer neighbour: fan from the face centre (its four sub-faces' diagonals).
          for (int q = 0; q < len; ++q) emit(cc, fc, loop[q], loop[(q + 1) % len]);
        } else {
          // Edge midpoints only (same-size neighbour, which sees the same points): fan from
          // the first midpoint in loop order, a rule both sides apply identically.
          const int m = firstMid;
          for (int q = 1; q + 1 < len; ++q) emit(cc, loop[m], loop[(m + q) % len], loop[(m + q + 1) % len]);
        }
      } else {
        const Point c0 = facePoint(t, n.lo, h, a, side, 0, false), c1 = facePoint(t, n.lo, h, a, side, 1, false);
        const Point c2 = facePoint(t, n.lo, h, a, side, 2, false), c3 = facePoint(t, n.lo, h, a, side, 3, false);
        const std::size_t b = (a + 1) % 3, c = (a + 2) % 3;
        if (((n.lo[b] / h + n.lo[c] / h) & 1u) == 0) { // diagonal c0–c2 joins the even-sum corners
          emit(cc, c0, c1, c2);
          emit(cc, c0, c2, c3);
        } else {
          emit(cc, c1, c2, c3);
          emit(cc, c1, c3, c0);
        }
      }
    }
}

std::size_t leafTetCount(const Octree& t, const OctreeNode& n, const LeafBoundary& lb) {
  std::size_t count = 0;
  leafTets(t, n, lb, [&](const Point&, const Point&, const Point&, const Point&) { ++count; });
  return count;
}

} // namespace

std::size_t balanceOctree(Octree& tree) {
  std::size_t splits = 0;
  std::vector<std::size_t> work = tree.leaves();
  const auto& d = tree.dims();
  while (!work.empty()) {
    const std::size_t i = work.back();
    work.pop_back();
    if (!tree.node(i).isLeaf()) continue;
    const OctreeNode n = tree.node(i);
    if (n.level < 2) continue; // no leaf can be two levels coarser
    const std::int64_t h = tree.cellSize(n);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy && !dz) continue;
          const std::int64_t q[3] = {n.lo[0] + dx * h, n.lo[1] + dy * h, n.lo[2] + dz * h};
          bool inside = true;
          for (std::size_t a = 0; a < 3; ++a) inside = inside && q[a] >= 0 && q[a] < std::int64_t(d[a] - 1);
          if (!inside) continue;
          const Point p{std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])};
          while (true) {
            const std::size_t j = tree.leafContaining(p);
            if (tree.node(j).level + 1 >= n.level) break;
            tree.split(j, work);
            ++splits;
          }
        }
  }
  return splits;
}

std::vector<std::size_t> octreeTetSplitErrorLeaves(const Octree& t, const SampleValue& value, double epsilon,
                                                   double* maxError, double isovalue) {
  const bool sides = std::isfinite(isovalue);
  std::vector<std::size_t> bad;
  double worstAll = 0;
  for (std::size_t i : t.leaves()) {
    const OctreeNode& n = t.node(i);
    if (t.cellSize(n) < 2) continue; // every sample of a unit cell is a vertex
    double worst = 0;
    bool wrongSide = false;
    leafTets(t, n, inspect(t, n), [&](const Point& a, const Point& b, const Point& c, const Point& d) {
      const std::int64_t e[3][3] = {{std::int64_t(b[0]) - a[0], std::int64_t(b[1]) - a[1], std::int64_t(b[2]) - a[2]},
                                    {std::int64_t(c[0]) - a[0], std::int64_t(c[1]) - a[1], std::int64_t(c[2]) - a[2]},
                                    {std::int64_t(d[0]) - a[0], std::int64_t(d[1]) - a[1], std::int64_t(d[2]) - a[2]}};
      auto det = [](const std::int64_t* u, const std::int64_t* v, const std::int64_t* w) {
        return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
      };
      const std::int64_t vol = det(e[0], e[1], e[2]);
      const double fa = value(a[0], a[1], a[2]), fb = value(b[0], b[1], b[2]), fc = value(c[0], c[1], c[2]),
                   fd = value(d[0], d[1], d[2]);
      Point lo, hi;
      for (std::size_t k = 0; k < 3; ++k) {
        lo[k] = std::min({a[k], b[k], c[k], d[k]});
        hi[k] = std::max({a[k], b[k], c[k], d[k]});
      }
      for (std::uint32_t z = lo[2]; z <= hi[2]; ++z)
        for (std::uint32_t y = lo[1]; y <= hi[1]; ++y)
          for (std::uint32_t x = lo[0]; x <= hi[0]; ++x) {
            const std::int64_t q[3] = {std::int64_t(x) - a[0], std::int64_t(y) - a[1], std::int64_t(z) - a[2]};
            // Barycentric numerators (exact integers), same sign as vol inside.
            std::int64_t l1 = det(q, e[1], e[2]), l2 = det(e[0], q, e[2]), l3 = det(e[0], e[1], q);
            std::int64_t l0 = vol - l1 - l2 - l3;
            if (vol < 0) l0 = -l0, l1 = -l1, l2 = -l2, l3 = -l3;
            if (l0 < 0 || l1 < 0 || l2 < 0 || l3 < 0) continue;
            const double inv = 1.0 / double(vol < 0 ? -vol : vol);
            const double lin = (double(l0) * fa + double(l1) * fb + double(l2) * fc + double(l3) * fd) * inv;
            const double f = value(x, y, z);
            worst = std::max(worst, std::abs(f - lin));
            if (sides && ((f > isovalue && lin < isovalue) || (f < isovalue && lin > isovalue))) wrongSide = true;
          }
    });
    if (worst > epsilon || wrongSide) bad.push_back(i);
    worstAll = std::max(worstAll, worst);
  }
  if (maxError) *maxError = worstAll;
  return bad;
}

std::size_t octreeTetSplitCount(const Octree& tree) {
  Octree t = tree;
  balanceOctree(t);
  std::size_t count = 0;
  for (std::size_t i : t.leaves()) count += leafTetCount(t, t.node(i), inspect(t, t.node(i)));
  return count;
}

TetMesh octreeTetSplit(const OctreeRefiner& refiner, OctreeTetSplitReport* report) {
  if (refiner.step() < 0) throw InvalidArgument("octreeTetSplit: the refiner has no field yet (add a level first)");
  OctreeTetSplitReport rep;
  auto t0 = Clock::now();
  Octree t = refiner.tree();
  rep.balanceSplits = balanceOctree(t);
  rep.balanceMs = msSince(t0);
  t0 = Clock::now();
  const auto& d = t.dims();
  std::vector<std::uint32_t> id(d[0] * d[1] * d[2], std::numeric_limits<std::uint32_t>::max());
  TetMesh mesh;
  mesh.points.reserve(t.keptCount() + t.leafCount() / 8);
  mesh.values.reserve(mesh.points.capacity());
  auto vertex = [&](const Point& p) {
    std::uint32_t& v = id[t.sampleIndex(p[0], p[1], p[2])];
    if (v == std::numeric_limits<std::uint32_t>::max()) {
      v = std::uint32_t(mesh.points.size());
      mesh.points.push_back({double(p[0]), double(p[1]), double(p[2])});
      mesh.values.push_back(refiner.value(p[0], p[1], p[2]));
      if (!t.isKept(p[0], p[1], p[2])) ++rep.steinerPoints;
    }
    return v;
  };
  const auto leaves = t.leaves();
  mesh.tets.reserve(6 * leaves.size());
  for (std::size_t i : leaves) {
    const OctreeNode& n = t.node(i);
    const LeafBoundary lb = inspect(t, n);
    ++(lb.any ? rep.transitionLeaves : rep.kuhnLeaves);
    leafTets(t, n, lb, [&](const Point& a, const Point& b, const Point& c, const Point& e) {
      // Orientation from the exact integer determinant.
      std::int64_t m[3][3];
      for (int k = 0; k < 3; ++k) {
        m[0][k] = std::int64_t(b[k]) - a[k];
        m[1][k] = std::int64_t(c[k]) - a[k];
        m[2][k] = std::int64_t(e[k]) - a[k];
      }
      const std::int64_t det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      const std::uint32_t va = vertex(a), vb = vertex(b), vc = vertex(c), ve = vertex(e);
      if (det > 0)
        mesh.tets.push_back({va, vb, vc, ve});
      else
        mesh.tets.push_back({va, vb, ve, vc});
    });
  }
  rep.leaves = leaves.size();
  rep.splitMs = msSince(t0);
  if (report) *report = rep;
  return mesh;
}

} // namespace splinewave::mesh
