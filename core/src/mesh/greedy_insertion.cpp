// SPDX-License-Identifier: AGPL-3.0-or-later
// Greedy insertion with incremental Delaunay triangulation (Garland & Heckbert 1995; not a paper
// section — the paper's terrain method is the quadtree of §4.2, quadtree_insertion.cpp). Errors
// are vertical, on the lattice values the mesh is built on, the same measure as the guarantee.
#include "splinewave/mesh/greedy_insertion.hpp"

#include "lattice_plane_raster.hpp"
#include "lattice_predicates.hpp"
#include "lattice_triangle_order.hpp"
#include "worker_count.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/constraint_insertion.hpp"
#include "splinewave/mesh/lattice_vertex_removal.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>
#include <atomic>
#include <array>

namespace splinewave::mesh {
namespace {

constexpr std::int32_t kSeedSpacing = 16; // samples between the seed vertices of a window (GreedyMesher::seedGrid)

/// Half-edge triangulation in flat arrays: triangle t owns half-edges 3t, 3t + 1, 3t + 2; half-edge
/// e runs from m_origin[e] to m_origin[next(e)]; m_twin[e] is the opposite half-edge or −1 on the
/// border. Every triangle is counter-clockwise in (x, y).
class GreedyMesher {
public:
  /// Meshes the window [x0, x1] × [y0, y1] of the lattice; \p scale the queue's scale (ε, or the
  /// value range for ε = 0 and budgets); \p borderPoints (x, y) on the window's border are inserted
  /// before anything else (the seam that a neighbouring window shares); \p seeds: then a seed
  /// grid (seedGrid(), thresholds only).
  GreedyMesher(const LatticeValues& h, double epsilon, std::size_t maxTriangles, double scale, std::int32_t x0,
               std::int32_t x1, std::int32_t y0, std::int32_t y1, std::vector<std::array<std::int32_t, 2>> borderPoints,
               bool seeds, const std::uint8_t* forced = nullptr, std::vector<std::array<std::int32_t, 2>> innerPoints = {})
      : m_h(h.values.data()), m_n0(std::int32_t(h.n0)), m_n1(std::int32_t(h.n1)), m_eps(epsilon),
        m_budget(maxTriangles), m_smallGrid(std::max(h.n0, h.n1) <= (std::size_t(1) << 15)), m_x0(x0), m_x1(x1),
        m_y0(y0), m_y1(y1), m_border(std::move(borderPoints)), m_seeds(seeds && maxTriangles == 0),
        m_forced(forced), m_inner(std::move(innerPoints)) {
    m_scaleKey = keyBits(scale);
  }

  GreedyTriangulation run() {
    // Room for a dense result up front: address space only until touched, and no copies or
    // fresh-page faults while the arrays would otherwise double.
    const std::size_t lattice = std::size_t(m_x1 - m_x0 + 1) * std::size_t(m_y1 - m_y0 + 1), tris = lattice;
    m_xy.reserve(lattice);
    m_origin.reserve(3 * tris);
    m_twin.reserve(3 * tris);
    m_stamp.reserve(tris);
    m_cand.reserve(tris);
    m_err.reserve(tris);
    m_pendingMark.reserve(tris);
    const std::int32_t a = addVertex(m_x0, m_y0), b = addVertex(m_x1, m_y0), c = addVertex(m_x1, m_y1),
                       d = addVertex(m_x0, m_y1);
    const std::int32_t t0 = newTriangle(), t1 = newTriangle();
    setTriangle(t0, a, b, c);
    setTriangle(t1, a, c, d);
    link(3 * t0 + 2, 3 * t1 + 0); // c→a against a→c
    m_twin[3 * t0 + 0] = m_twin[3 * t0 + 1] = m_twin[3 * t1 + 1] = m_twin[3 * t1 + 2] = -1;
    touch(t0);
    touch(t1);
    for (const auto& [px, py] : m_border) insertOnBorder(px, py);
    std::int32_t near = 0;
    for (const auto& [px, py] : m_inner) { // forced vertices (constraints), in sample order: short walks
      near = locate(px, py, near);
      insert(near, px + m_n0 * py);
      ++m_report.insertions;
    }
    seedGrid();
    flush();
    while (true) {
      while (m_top >= 0 && m_head[std::size_t(m_top)] < 0) --m_top;
      if (m_top < 0) break;
      const std::int32_t item = m_head[std::size_t(m_top)];
      const QueueItem top = m_items[std::size_t(item)];
      m_head[std::size_t(m_top)] = top.next;
      m_items[std::size_t(item)].next = m_free; // recycled: the queue's memory stays its live size
      m_free = item;
      if (top.stamp != m_stamp[std::size_t(top.tri)]) continue; // superseded
      if (m_budget > 0 && triangleCount() + 2 > m_budget) break;
      insert(top.tri, m_cand[std::size_t(top.tri)]);
      ++m_report.insertions;
      flush();
    }
    GreedyTriangulation out;
    out.triangles.reserve(triangleCount());
    double worst = 0.0;
    for (std::size_t t = 0; t < triangleCount(); ++t) {
      const std::int32_t* v = &m_origin[3 * t];
      out.triangles.push_back({{sampleOf(v[0]), sampleOf(v[1]), sampleOf(v[2])}, -1});
      worst = std::max(worst, m_err[t]);
    }
    m_report.maxError = worst;
    out.twins = std::move(m_twin);
    out.report = m_report;
    return out;
  }

private:
  /// The queue: buckets of 1/8 octave of the error (exponent and 3 leading mantissa bits of the
  /// double), each a list threaded through one item array, last in first out within a bucket — the worst triangle first to within 9 %, O(1)
  /// per operation, and the newest (nearby) triangles first among equals, which keeps the
  /// memory traffic local.
  struct QueueItem {
    std::int32_t tri;
    std::uint32_t stamp;
    std::int32_t next; ///< next item of the bucket (or of the free list), −1 at the end
  };
  static constexpr std::int64_t kBuckets = 8 * 100;
  static std::int64_t keyBits(double v) {
    std::int64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return bits >> 49;
  }
  std::int64_t bucketOf(double e) const {
    // 2^-40 · scale … 2^60 · scale over the buckets (clamped outside)
    return std::clamp(keyBits(e) - m_scaleKey + 8 * 40, std::int64_t(0), kBuckets - 1);
  }
  void enqueue(std::int32_t t) {
    const std::int64_t b = bucketOf(m_err[std::size_t(t)]);
    const QueueItem item{t, m_stamp[std::size_t(t)], m_head[std::size_t(b)]};
    std::int32_t i = m_free;
    if (i >= 0) {
      m_free = m_items[std::size_t(i)].next;
      m_items[std::size_t(i)] = item;
    } else {
      i = std::int32_t(m_items.size());
      m_items.push_back(item);
    }
    m_head[std::size_t(b)] = i;
    m_top = std::max(m_top, b);
  }

  std::size_t triangleCount() const { return m_stamp.size(); }
  std::int32_t sampleOf(std::int32_t v) const { return m_xy[2 * std::size_t(v)] + m_n0 * m_xy[2 * std::size_t(v) + 1]; }
  static std::int32_t next(std::int32_t e) { return e % 3 == 2 ? e - 2 : e + 1; }
  static std::int32_t prev(std::int32_t e) { return e % 3 == 0 ? e + 2 : e - 1; }

  std::int32_t addVertex(std::int32_t x, std::int32_t y) {
    m_xy.push_back(x);
    m_xy.push_back(y);
    return std::int32_t(m_xy.size() / 2) - 1;
  }
  std::int32_t newTriangle() {
    m_origin.resize(m_origin.size() + 3);
    m_twin.resize(m_twin.size() + 3, -1);
    m_stamp.push_back(0);
    m_cand.push_back(-1);
    m_err.push_back(0.0);
    m_pendingMark.push_back(0);
    return std::int32_t(m_stamp.size()) - 1;
  }
  void setTriangle(std::int32_t t, std::int32_t a, std::int32_t b, std::int32_t c) {
    m_origin[3 * std::size_t(t)] = a;
    m_origin[3 * std::size_t(t) + 1] = b;
    m_origin[3 * std::size_t(t) + 2] = c;
  }
  void link(std::int32_t e, std::int32_t f) {
    m_twin[std::size_t(e)] = f;
    if (f >= 0) m_twin[std::size_t(f)] = e;
  }
  /// Marks t as changed: its heap entry is stale and its worst sample is found again at flush().
  void touch(std::int32_t t) {
    ++m_stamp[std::size_t(t)];
    if (m_pendingMark[std::size_t(t)] != m_step + 1) {
      m_pendingMark[std::size_t(t)] = m_step + 1;
      m_pending.push_back(t);
    }
  }

  std::int64_t orient(std::int32_t a, std::int32_t b, std::int32_t px, std::int32_t py) const {
    return detail::orient2(m_xy[2 * std::size_t(a)], m_xy[2 * std::size_t(a) + 1], m_xy[2 * std::size_t(b)],
                           m_xy[2 * std::size_t(b) + 1], px, py);
  }

  /// True when vertex d lies strictly inside the circumcircle of the CCW triangle a, b, c (exact).
  bool inCircle(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) const {
    const std::int32_t* p = m_xy.data();
    return detail::inCircle(p[2 * a], p[2 * a + 1], p[2 * b], p[2 * b + 1], p[2 * c], p[2 * c + 1], p[2 * d],
                            p[2 * d + 1], m_smallGrid);
  }

  /// Finds the worst sample of triangle t (closed: its edges and corners included).
  void rasterise(std::int32_t t) {
    const std::int32_t* v = &m_origin[3 * std::size_t(t)];
    const std::int64_t x[3] = {m_xy[2 * std::size_t(v[0])], m_xy[2 * std::size_t(v[1])], m_xy[2 * std::size_t(v[2])]};
    const std::int64_t y[3] = {m_xy[2 * std::size_t(v[0]) + 1], m_xy[2 * std::size_t(v[1]) + 1], m_xy[2 * std::size_t(v[2]) + 1]};
    const detail::PlaneError e = detail::planeError(m_h, m_n0, x, y, std::numeric_limits<double>::infinity());
    m_report.rasterisedSamples += e.visited;
    m_cand[std::size_t(t)] = e.sample;
    m_err[std::size_t(t)] = e.error;
  }

  /// Finds the worst samples of the changed triangles and queues those above ε (all with error
  /// above 0 under a budget).
  void flush() {
    for (std::int32_t t : m_pending) {
      rasterise(t);
      const double e = m_err[std::size_t(t)];
      if (m_budget > 0 ? e > 0.0 : e > m_eps) enqueue(t);
    }
    m_pending.clear();
    ++m_step;
  }

  /// Restores the Delaunay condition across half-edge e (its triangle's apex is the new point),
  /// flipping and continuing on the two edges that the flip exposes.
  void legalize(std::int32_t e0) {
    m_stack.clear();
    m_stack.push_back(e0);
    while (!m_stack.empty()) {
      const std::int32_t e = m_stack.back();
      m_stack.pop_back();
      const std::int32_t f = m_twin[std::size_t(e)];
      if (f < 0) continue;
      const std::int32_t en = next(e), ep = prev(e), fn = next(f), fp = prev(f);
      const std::int32_t p0 = m_origin[std::size_t(e)], p1 = m_origin[std::size_t(en)];
      const std::int32_t apex = m_origin[std::size_t(ep)], q = m_origin[std::size_t(fp)];
      if (!inCircle(p0, p1, apex, q)) continue;
      const std::int32_t tA = e / 3, tB = f / 3;
      const std::int32_t a1 = m_twin[std::size_t(en)], a2 = m_twin[std::size_t(ep)];
      const std::int32_t b1 = m_twin[std::size_t(fn)], b2 = m_twin[std::size_t(fp)];
      // tA = (apex, p0, q), tB = (q, p1, apex)
      setTriangle(tA, apex, p0, q);
      setTriangle(tB, q, p1, apex);
      link(3 * tA + 0, a2);
      link(3 * tA + 1, b1);
      link(3 * tA + 2, 3 * tB + 2);
      link(3 * tB + 0, b2);
      link(3 * tB + 1, a1);
      touch(tA);
      touch(tB);
      ++m_report.flips;
      m_stack.push_back(3 * tA + 1);
      m_stack.push_back(3 * tB + 0);
    }
  }

  /// With vertex removal to follow (a threshold), seeds the window with a regular grid of
  /// vertices every kSeedSpacing samples before the greedy order takes over: the first levels'
  /// large triangles are then never rasterised (about 6 % of the work on the DEM at 10–20 m). The
  /// seeds that the result does not need are what vertex removal takes out; on the DEM the counts
  /// after removal stay within ±0.5 %. Forced samples are skipped (already vertices).
  void seedGrid() {
    constexpr std::int32_t S = kSeedSpacing;
    if (!m_seeds) return;
    std::int32_t near = 0;
    for (std::int32_t py = m_y0 + S; py < m_y1 - S / 2; py += S)
      for (std::int32_t px = m_x0 + S; px < m_x1 - S / 2; px += S) {
        if (m_forced && m_forced[std::size_t(px) + std::size_t(m_n0) * std::size_t(py)]) continue; // already in
        near = locate(px, py, near);
        insert(near, px + m_n0 * py);
        ++m_report.insertions;
      }
  }

  /// The triangle containing lattice point (px, py) of the window, walking from triangle \p t
  /// across the edges the point lies beyond (terminates in a Delaunay triangulation; a scan of
  /// every triangle backs it up).
  std::int32_t locate(std::int32_t px, std::int32_t py, std::int32_t t) const {
    const auto inside = [&](std::int32_t u) {
      const std::int32_t* v = &m_origin[3 * std::size_t(u)];
      return orient(v[0], v[1], px, py) >= 0 && orient(v[1], v[2], px, py) >= 0 && orient(v[2], v[0], px, py) >= 0;
    };
    for (std::size_t step = 0; step < 2 * triangleCount() + 8; ++step) {
      std::int32_t across = -2; // −2: on the inner side of every edge so far
      for (std::int32_t e = 3 * t; e < 3 * t + 3; ++e)
        if (orient(m_origin[std::size_t(e)], m_origin[std::size_t(next(e))], px, py) < 0) {
          across = m_twin[std::size_t(e)];
          break;
        }
      if (across == -2) return t;
      if (across < 0) break; // beyond the window's border: not expected, scan
      t = across / 3;
    }
    for (std::int32_t u = 0; u < std::int32_t(triangleCount()); ++u)
      if (inside(u)) return u;
    throw InvalidArgument("greedyInsertion: a forced vertex lies outside its window");
  }

  /// Inserts (px, py), a lattice point inside a border edge of the window (none of its vertices).
  void insertOnBorder(std::int32_t px, std::int32_t py) {
    for (std::int32_t e = 0; e < std::int32_t(m_twin.size()); ++e) {
      if (m_twin[std::size_t(e)] >= 0) continue;
      const std::int32_t u = m_origin[std::size_t(e)], w = m_origin[std::size_t(next(e))];
      const std::int32_t ux = m_xy[2 * std::size_t(u)], uy = m_xy[2 * std::size_t(u) + 1];
      const std::int32_t wx = m_xy[2 * std::size_t(w)], wy = m_xy[2 * std::size_t(w) + 1];
      if (orient(u, w, px, py) != 0 || px < std::min(ux, wx) || px > std::max(ux, wx) || py < std::min(uy, wy) ||
          py > std::max(uy, wy) || (px == ux && py == uy) || (px == wx && py == wy))
        continue;
      insert(e / 3, px + m_n0 * py);
      return;
    }
  }

  /// Inserts lattice sample s, which lies in the closed triangle t and is none of its corners.
  void insert(std::int32_t t, std::int32_t s) {
    const std::int32_t px = s % m_n0, py = s / m_n0;
    const std::int32_t p = addVertex(px, py);
    const std::int32_t base = 3 * t;
    int onEdge = -1;
    for (int k = 0; k < 3; ++k)
      if (orient(m_origin[std::size_t(base + k)], m_origin[std::size_t(next(base + k))], px, py) == 0) onEdge = k;
    if (onEdge < 0) {
      const std::int32_t a = m_origin[std::size_t(base)], b = m_origin[std::size_t(base + 1)],
                         c = m_origin[std::size_t(base + 2)];
      const std::int32_t hab = m_twin[std::size_t(base)], hbc = m_twin[std::size_t(base + 1)],
                         hca = m_twin[std::size_t(base + 2)];
      const std::int32_t t1 = newTriangle(), t2 = newTriangle();
      setTriangle(t, a, b, p);
      setTriangle(t1, b, c, p);
      setTriangle(t2, c, a, p);
      link(3 * t, hab);
      link(3 * t1, hbc);
      link(3 * t2, hca);
      link(3 * t + 1, 3 * t1 + 2);
      link(3 * t1 + 1, 3 * t2 + 2);
      link(3 * t2 + 1, 3 * t + 2);
      touch(t);
      touch(t1);
      touch(t2);
      legalize(3 * t);
      legalize(3 * t1);
      legalize(3 * t2);
      return;
    }
    // p on the edge u→w of t (apex a); its twin w→u belongs to the neighbour (apex b), if any.
    const std::int32_t e = base + onEdge;
    const std::int32_t u = m_origin[std::size_t(e)], w = m_origin[std::size_t(next(e))], a = m_origin[std::size_t(prev(e))];
    const std::int32_t hwa = m_twin[std::size_t(next(e))], hau = m_twin[std::size_t(prev(e))];
    const std::int32_t f = m_twin[std::size_t(e)];
    const std::int32_t t1 = newTriangle();
    setTriangle(t, u, p, a);
    setTriangle(t1, p, w, a);
    link(3 * t + 1, 3 * t1 + 2);
    link(3 * t + 2, hau);
    link(3 * t1 + 1, hwa);
    touch(t);
    touch(t1);
    if (f < 0) {
      m_twin[std::size_t(3 * t)] = -1;
      m_twin[std::size_t(3 * t1)] = -1;
      legalize(3 * t + 2);
      legalize(3 * t1 + 1);
      return;
    }
    const std::int32_t s0 = f / 3;
    const std::int32_t b = m_origin[std::size_t(prev(f))];
    const std::int32_t hub = m_twin[std::size_t(next(f))], hbw = m_twin[std::size_t(prev(f))];
    const std::int32_t s1 = newTriangle();
    setTriangle(s0, w, p, b);
    setTriangle(s1, p, u, b);
    link(3 * s0 + 1, 3 * s1 + 2);
    link(3 * s0 + 2, hbw);
    link(3 * s1 + 1, hub);
    link(3 * t, 3 * s1);   // u→p against p→u
    link(3 * t1, 3 * s0);  // p→w against w→p
    touch(s0);
    touch(s1);
    legalize(3 * t + 2);
    legalize(3 * t1 + 1);
    legalize(3 * s0 + 2);
    legalize(3 * s1 + 1);
  }

  const double* m_h;
  std::int32_t m_n0, m_n1;
  double m_eps;
  std::size_t m_budget;
  bool m_smallGrid;
  std::int32_t m_x0, m_x1, m_y0, m_y1;
  std::vector<std::array<std::int32_t, 2>> m_border;
  bool m_seeds; // seedGrid() first (only when vertex removal follows)
  const std::uint8_t* m_forced; // per sample: 1 = a vertex from the start (constraints), or null
  std::vector<std::array<std::int32_t, 2>> m_inner; // the forced samples strictly inside the window
  std::vector<std::int32_t> m_xy;                // per vertex: x, y
  std::vector<std::int32_t> m_origin, m_twin;    // per half-edge
  std::vector<std::uint32_t> m_stamp;            // per triangle
  std::vector<std::int32_t> m_cand;
  std::vector<double> m_err;
  std::vector<std::uint32_t> m_pendingMark;
  std::vector<std::int32_t> m_pending, m_stack;
  std::vector<std::int32_t> m_head = std::vector<std::int32_t>(std::size_t(kBuckets), -1); // per bucket: last item
  std::vector<QueueItem> m_items;
  std::int32_t m_free = -1;
  std::int64_t m_top = -1, m_scaleKey = 0;
  std::uint32_t m_step = 0;
  GreedyInsertionReport m_report;
};

constexpr std::int32_t kTileSide = 96; // samples: a tile's heights and triangles stay in cache

/// A straight run of lattice samples from (x0, y0) in steps (dx, dy), positions t0 < t1: appends
/// the interior points of a piecewise-linear approximation within ε of its samples (worst sample
/// first, recursively).
void seamVertices(const LatticeValues& h, std::int32_t x0, std::int32_t y0, std::int32_t dx, std::int32_t dy,
                  std::int32_t t0, std::int32_t t1, double eps, std::vector<std::array<std::int32_t, 2>>& out) {
  const auto at = [&](std::int32_t t) {
    return h.values[std::size_t(x0 + t * dx) + h.n0 * std::size_t(y0 + t * dy)];
  };
  double worst = 0.0;
  std::int32_t where = -1;
  for (std::int32_t t = t0 + 1; t < t1; ++t) {
    const double u = double(t - t0) / double(t1 - t0);
    const double e = std::fabs(at(t) - (at(t0) + u * (at(t1) - at(t0))));
    if (e > worst) {
      worst = e;
      where = t;
    }
  }
  if (where < 0 || !(worst > eps)) return;
  out.push_back({x0 + where * dx, y0 + where * dy});
  seamVertices(h, x0, y0, dx, dy, t0, where, eps, out);
  seamVertices(h, x0, y0, dx, dy, where, t1, eps, out);
}

/// seamVertices over a whole side, through its forced samples (each one a vertex, the pieces
/// between them approximated on their own).
void sideVertices(const LatticeValues& h, std::int32_t x0, std::int32_t y0, std::int32_t dx, std::int32_t dy,
                  std::int32_t t0, std::int32_t t1, double eps, const std::uint8_t* forced,
                  std::vector<std::array<std::int32_t, 2>>& out) {
  std::int32_t from = t0;
  if (forced)
    for (std::int32_t t = t0 + 1; t < t1; ++t)
      if (forced[std::size_t(x0 + t * dx) + h.n0 * std::size_t(y0 + t * dy)]) {
        seamVertices(h, x0, y0, dx, dy, from, t, eps, out);
        out.push_back({x0 + t * dx, y0 + t * dy});
        from = t;
      }
  seamVertices(h, x0, y0, dx, dy, from, t1, eps, out);
}

/// The forced samples of window [x0, x1] × [y0, y1] (sample order): those on its sides that lie on
/// the grid's border (corners excluded) to \p border, those strictly inside to \p inner; the ones on
/// sides shared with a neighbour come with the seams.
void forcedInWindow(const std::uint8_t* forced, std::size_t n0, std::size_t n1, std::int32_t x0, std::int32_t x1,
                    std::int32_t y0, std::int32_t y1, std::vector<std::array<std::int32_t, 2>>& border,
                    std::vector<std::array<std::int32_t, 2>>& inner) {
  if (!forced) return;
  const std::int32_t lastX = std::int32_t(n0) - 1, lastY = std::int32_t(n1) - 1;
  for (std::int32_t y = y0; y <= y1; ++y)
    for (std::int32_t x = x0; x <= x1; ++x) {
      if (!forced[std::size_t(x) + n0 * std::size_t(y)]) continue;
      const bool sideX = x == x0 || x == x1, sideY = y == y0 || y == y1;
      if (!sideX && !sideY) inner.push_back({x, y});
      else if (sideX && sideY) continue; // a window corner: a vertex anyway
      else if ((sideX && (x == 0 || x == lastX)) || (sideY && (y == 0 || y == lastY))) border.push_back({x, y});
    }
}

/// The tiles' triangulations as one: in tile order, the half-edges along shared tile sides twinned.
GreedyTriangulation joinTiles(std::vector<GreedyTriangulation>& tiles) {
  GreedyTriangulation out;
  std::size_t total = 0;
  for (const GreedyTriangulation& t : tiles) total += t.triangles.size();
  out.triangles.reserve(total);
  out.twins.reserve(3 * total);
  struct Open {
    std::int64_t key;  // the edge's two samples, lower first
    std::int32_t edge; // global half-edge
  };
  std::vector<Open> open;
  for (GreedyTriangulation& t : tiles) {
    const std::int32_t shift = std::int32_t(3 * out.triangles.size());
    for (std::size_t e = 0; e < t.twins.size(); ++e) {
      const std::int32_t f = t.twins[e];
      if (f >= 0) {
        out.twins.push_back(f + shift);
        continue;
      }
      out.twins.push_back(-1);
      const LatticeTriangle& tri = t.triangles[e / 3];
      const std::int64_t u = tri.v[e % 3], w = tri.v[(e + 1) % 3];
      open.push_back({std::min(u, w) * (std::int64_t(1) << 32) + std::max(u, w), std::int32_t(e) + shift});
    }
    out.triangles.insert(out.triangles.end(), t.triangles.begin(), t.triangles.end());
    out.report.insertions += t.report.insertions;
    out.report.flips += t.report.flips;
    out.report.rasterisedSamples += t.report.rasterisedSamples;
    out.report.removedVertices += t.report.removedVertices;
    out.report.maxError = std::max(out.report.maxError, t.report.maxError);
    t = {};
  }
  std::sort(open.begin(), open.end(), [](const Open& a, const Open& b) { return a.key < b.key || (a.key == b.key && a.edge < b.edge); });
  for (std::size_t i = 0; i + 1 < open.size(); ++i)
    if (open[i].key == open[i + 1].key) {
      out.twins[std::size_t(open[i].edge)] = open[i + 1].edge;
      out.twins[std::size_t(open[i + 1].edge)] = open[i].edge;
      ++i;
    }
  return out;
}

} // namespace

namespace {

/// Vertex removal on one window's fresh triangulation (in row order first: the removal walks
/// stars, with local memory accesses).
void removeInWindow(GreedyTriangulation& g, const LatticeValues& heights, double epsilon, const LatticeWindow& window,
                    const std::vector<std::uint8_t>* keep) {
  detail::sortTrianglesByRow(g.triangles, heights.n0, heights.n1, &g.twins);
  g.report.removedVertices += removeLatticeVerticesInWindow(g.triangles, g.twins, heights, epsilon, window, keep);
}

} // namespace

GreedyTriangulation greedyInsertion(const LatticeValues& heights, double epsilon, std::size_t maxTriangles,
                                    unsigned threads, bool removeVertices, const std::vector<std::uint8_t>* forced) {
  if (heights.components != 1) throw InvalidArgument("greedyInsertion: heights must have one component");
  if (heights.n0 < 2 || heights.n1 < 2) throw InvalidArgument("greedyInsertion: the grid must be at least 2 × 2");
  if (heights.values.size() != heights.n0 * heights.n1)
    throw InvalidArgument("greedyInsertion: heights.values has the wrong size");
  if (heights.n0 * heights.n1 > std::size_t(std::numeric_limits<std::int32_t>::max()) ||
      std::int64_t(std::max(heights.n0, heights.n1)) > detail::kMaxLatticeSide)
    throw InvalidArgument("greedyInsertion: more than 2^31 samples or a side above 2^20");
  if (!(epsilon >= 0)) throw InvalidArgument("greedyInsertion: epsilon must be ≥ 0");
  if (maxTriangles == 1) throw InvalidArgument("greedyInsertion: maxTriangles must be 0 (none) or at least 2");
  if (forced && forced->size() != heights.values.size())
    throw InvalidArgument("greedyInsertion: forced must have N0 · N1 entries");
  if (forced && std::find(forced->begin(), forced->end(), std::uint8_t(1)) == forced->end()) forced = nullptr;
  const std::uint8_t* force = forced ? forced->data() : nullptr;
  double lo = heights.values[0], hi = lo;
  for (double v : heights.values) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  removeVertices = removeVertices && maxTriangles == 0; // a budget's result keeps its vertices
  const double scale = epsilon > 0 && maxTriangles == 0 ? epsilon : hi > lo ? hi - lo : 1.0;
  const std::int32_t x1 = std::int32_t(heights.n0) - 1, y1 = std::int32_t(heights.n1) - 1;
  const std::int32_t tx = maxTriangles > 0 ? 1 : std::max(1, (x1 + kTileSide / 2) / kTileSide);
  const std::int32_t ty = maxTriangles > 0 ? 1 : std::max(1, (y1 + kTileSide / 2) / kTileSide);
  if (tx * ty == 1) {
    std::vector<std::array<std::int32_t, 2>> border, inner;
    forcedInWindow(force, heights.n0, heights.n1, 0, x1, 0, y1, border, inner);
    GreedyTriangulation g = GreedyMesher(heights, epsilon, maxTriangles, scale, 0, x1, 0, y1, std::move(border),
                                         removeVertices, force, std::move(inner))
                                .run();
    if (removeVertices) removeInWindow(g, heights, epsilon, {0, x1, 0, y1}, forced);
    return g;
  }
  // Tiles of about kTileSide² samples, meshed independently (on several threads), sharing their
  // sides' vertices: a 1-D greedy approximation of each shared side's profile within ε, so that
  // no tile ever needs a vertex on its border and they meet without cracks. Each tile's working
  // set stays in cache, so the time grows linearly with the samples.
  std::vector<std::int32_t> xs(std::size_t(tx) + 1), ys(std::size_t(ty) + 1);
  for (std::int32_t k = 0; k <= tx; ++k) xs[std::size_t(k)] = std::int32_t(std::int64_t(k) * x1 / tx);
  for (std::int32_t l = 0; l <= ty; ++l) ys[std::size_t(l)] = std::int32_t(std::int64_t(l) * y1 / ty);
  // vertical sides x = xs[k] (k = 1 … tx − 1) per tile row, horizontal y = ys[l] per tile column
  using Points = std::vector<std::array<std::int32_t, 2>>;
  std::vector<Points> vertical(std::size_t(tx + 1) * std::size_t(ty)), horizontal(std::size_t(tx) * std::size_t(ty + 1));
  std::size_t seamCount = 0;
  for (std::int32_t l = 0; l < ty; ++l)
    for (std::int32_t k = 1; k < tx; ++k) {
      Points& p = vertical[std::size_t(k) * std::size_t(ty) + std::size_t(l)];
      sideVertices(heights, xs[std::size_t(k)], 0, 0, 1, ys[std::size_t(l)], ys[std::size_t(l) + 1], epsilon, force, p);
      seamCount += p.size();
    }
  for (std::int32_t l = 1; l < ty; ++l)
    for (std::int32_t k = 0; k < tx; ++k) {
      Points& p = horizontal[std::size_t(l) * std::size_t(tx) + std::size_t(k)];
      sideVertices(heights, 0, ys[std::size_t(l)], 1, 0, xs[std::size_t(k)], xs[std::size_t(k) + 1], epsilon, force, p);
      seamCount += p.size();
    }
  const std::size_t tiles = std::size_t(tx) * std::size_t(ty);
  std::vector<GreedyTriangulation> results(tiles);
  auto meshTile = [&](std::size_t i) {
    const std::int32_t k = std::int32_t(i % std::size_t(tx)), l = std::int32_t(i / std::size_t(tx));
    Points border;
    if (k > 0) border = vertical[std::size_t(k) * std::size_t(ty) + std::size_t(l)];
    if (k + 1 < tx) {
      const Points& p = vertical[std::size_t(k + 1) * std::size_t(ty) + std::size_t(l)];
      border.insert(border.end(), p.begin(), p.end());
    }
    if (l > 0) {
      const Points& p = horizontal[std::size_t(l) * std::size_t(tx) + std::size_t(k)];
      border.insert(border.end(), p.begin(), p.end());
    }
    if (l + 1 < ty) {
      const Points& p = horizontal[std::size_t(l + 1) * std::size_t(tx) + std::size_t(k)];
      border.insert(border.end(), p.begin(), p.end());
    }
    Points inner;
    forcedInWindow(force, heights.n0, heights.n1, xs[std::size_t(k)], xs[std::size_t(k) + 1], ys[std::size_t(l)],
                   ys[std::size_t(l) + 1], border, inner);
    results[i] = GreedyMesher(heights, epsilon, 0, scale, xs[std::size_t(k)], xs[std::size_t(k) + 1],
                              ys[std::size_t(l)], ys[std::size_t(l) + 1], std::move(border), removeVertices, force,
                              std::move(inner))
                     .run();
    // each tile's own vertices while its values are in cache, on the same worker (the shared
    // sides' vertices stay: the neighbour has them)
    if (removeVertices)
      removeInWindow(results[i], heights, epsilon,
                     {xs[std::size_t(k)], xs[std::size_t(k) + 1], ys[std::size_t(l)], ys[std::size_t(l) + 1]}, forced);
  };
  const unsigned workers = detail::workerCount(threads, tiles);
  if (workers <= 1) {
    for (std::size_t i = 0; i < tiles; ++i) meshTile(i);
  } else {
    std::atomic<std::size_t> nextTile{0};
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w)
      pool.emplace_back([&] {
        for (std::size_t i; (i = nextTile.fetch_add(1)) < tiles;) meshTile(i);
      });
    for (std::thread& t : pool) t.join();
  }
  GreedyTriangulation out = joinTiles(results);
  out.report.insertions += seamCount + std::size_t((tx + 1) * (ty + 1) - 4); // shared sides' vertices, tile corners
  out.seamColumn = tx > 1 ? xs[std::size_t(tx / 2)] : -1;
  if (removeVertices) { // then the shared sides' vertices, in sample order
    out.report.removedVertices += removeLatticeVerticesOnLines(
        out.triangles, out.twins, heights, epsilon, std::vector<std::int32_t>(xs.begin() + 1, xs.end() - 1),
        std::vector<std::int32_t>(ys.begin() + 1, ys.end() - 1), forced);
    out.seamColumn = -1;
  }
  return out;
}

TerrainMesh meshTerrainGreedy(const LatticeValues& heights, const InsertionSettings& settings,
                              const std::vector<std::uint8_t>& noDataMask) {
  const std::size_t lattice = heights.n0 * heights.n1;
  if (!noDataMask.empty() && noDataMask.size() != lattice)
    throw InvalidArgument("noDataMask must be empty or have N0 · N1 entries");
  double eps = 0.0;
  std::size_t budget = 0;
  if (settings.target == ErrorTarget::TriangleBudget) {
    if (settings.maxTriangles < 2) throw InvalidArgument("meshTerrainGreedy: maxTriangles must be at least 2");
    budget = settings.maxTriangles;
  } else {
    eps = thresholdInDataUnits(heights, settings, noDataMask);
  }
  const bool remove = settings.simplify && settings.target != ErrorTarget::TriangleBudget;
  // Constraint polylines: the lattice around them is kept as the quadtree keeps it (the corners of
  // every cell within their width, vertices from the start, never removed), then their own
  // vertices go into the cells holding them (buildTerrainMesh: lossless values, extra vertices).
  const std::vector<std::uint8_t> forced =
      settings.constraints.empty() ? std::vector<std::uint8_t>{} : latticeNearPolylines(heights.n0, heights.n1, settings.constraints);
  GreedyTriangulation g = greedyInsertion(heights, eps, budget, 0, remove, forced.empty() ? nullptr : &forced);
  const std::size_t removed = g.report.removedVertices;
  if (!settings.constraints.empty()) {
    for (LatticeTriangle& t : g.triangles) t.cell = 0; // the one root cell of a tree with no splits
    TerrainMesh out = buildTerrainMesh(Quadtree(heights.n0, heights.n1, oneRootLevels(heights.n0, heights.n1)), heights,
                                       1, settings.constraints, noDataMask, LatticeEmbedding::HeightField, &g.triangles);
    out.epsilon = eps;
    out.report.splits = g.report.insertions;
    out.report.removedVertices = removed;
    return out;
  }
  TerrainMesh out; // the mesh built in place: assigning an OpenMesh mesh copies it (no move)
  latticeMesh(out.mesh, g.triangles, heights, LatticeEmbedding::HeightField, &out.vertexSample, {}, &g.twins);
  out.vertexNoData.assign(out.vertexSample.size(), 0);
  if (!noDataMask.empty())
    for (std::size_t v = 0; v < out.vertexSample.size(); ++v)
      out.vertexNoData[v] = noDataMask[std::size_t(out.vertexSample[v])];
  out.epsilon = eps;
  out.report.splits = g.report.insertions;
  out.report.removedVertices = removed;
  return out;
}

} // namespace splinewave::mesh
