// SPDX-License-Identifier: AGPL-3.0-or-later
// Guaranteed vertex removal on lattice triangulations (not a paper section: it refines greedy
// insertion's result, greedy_insertion.cpp). The hole of a removed vertex is its star; the new
// triangles are checked against every sample they cover with the same plane rasteriser.
#include "splinewave/mesh/lattice_vertex_removal.hpp"

#include "lattice_plane_raster.hpp"
#include "lattice_predicates.hpp"
#include "worker_count.hpp"
#include "splinewave/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <thread>

namespace splinewave::mesh {
namespace {

constexpr std::size_t kMaxRing = 64; // larger stars are left alone

/// One thread's working space for a star and its candidate triangulations.
struct Scratch {
  std::vector<std::int32_t> ring, outer, star;      // ring vertices, the twins outside the ring edges, star slots
  std::vector<std::array<std::int32_t, 3>> cand;    // a candidate triangulation, by ring position
};

class VertexRemover {
public:
  /// \p window: the part of the lattice the triangles' corners lie in.
  VertexRemover(std::vector<LatticeTriangle>& tris, const LatticeValues& h, double eps,
                std::vector<std::int32_t>* twins, const LatticeWindow& window)
      : m_out(tris), m_h(h.values.data()), m_n0(std::int64_t(h.n0)), m_n1(std::int64_t(h.n1)), m_eps(eps),
        m_smallGrid(std::max(h.n0, h.n1) <= (std::size_t(1) << 15)) {
    build(twins, window);
  }

  /// One sweep over the vertices in sample order, trying those for which \p tried(x, y) holds.
  template <class Tried> std::size_t sweep(Tried tried) {
    Scratch sc;
    std::size_t removed = 0;
    bool deferred = false;
    for (std::int32_t v = 0; v < std::int32_t(m_sample.size()); ++v)
      if (m_vertexEdge[std::size_t(v)] >= 0 && tried(xOf(v), yOf(v)) && tryRemove(sc, v, -1, deferred)) ++removed;
    return removed;
  }

  /// Writes the surviving triangles back (in slot order) and, with \p twins, their twins.
  void finish(std::vector<std::int32_t>* twins) {
    std::vector<std::int32_t> slot(twins ? m_alive.size() : 0, -1);
    m_out.clear();
    for (std::size_t t = 0; t < m_alive.size(); ++t)
      if (m_alive[t]) {
        if (twins) slot[t] = std::int32_t(m_out.size());
        m_out.push_back({{m_sample[std::size_t(m_origin[3 * t])], m_sample[std::size_t(m_origin[3 * t + 1])],
                          m_sample[std::size_t(m_origin[3 * t + 2])]},
                         -1});
      }
    if (!twins) return;
    twins->assign(3 * m_out.size(), -1);
    for (std::size_t t = 0; t < m_alive.size(); ++t)
      if (m_alive[t])
        for (std::size_t k = 0; k < 3; ++k) {
          const std::int32_t f = m_twin[3 * t + k];
          (*twins)[3 * std::size_t(slot[t]) + k] = f < 0 ? -1 : 3 * slot[std::size_t(f / 3)] + f % 3;
        }
  }

  /// Sweeps \p passes times over the vertices in sample order. With \p seam ≥ 0 (the column two
  /// independently meshed halves share) each sweep runs the two sides on their own (two threads
  /// unless \p threads is 1), then, in order, the vertices on or next to the seam: the same
  /// result for any thread count. Later sweeps run in one piece.
  std::size_t run(int passes, std::int64_t seam, unsigned threads) {
    std::size_t removed = 0;
    const std::int32_t nv = std::int32_t(m_sample.size());
    for (int p = 0; p < passes; ++p) {
      std::size_t now = 0;
      if (p > 0) seam = -1; // removing seam vertices made triangles that cross it
      if (seam < 0) {
        Scratch sc;
        bool deferred = false;
        for (std::int32_t v = 0; v < nv; ++v)
          if (m_vertexEdge[std::size_t(v)] >= 0 && tryRemove(sc, v, -1, deferred)) ++now;
      } else {
        struct Side {
          Scratch sc;
          std::vector<std::int32_t> deferred;
          std::size_t removed = 0;
        } sides[2];
        auto sweep = [&](int side) {
          Side& sd = sides[side];
          for (std::int32_t v = 0; v < nv; ++v) {
            const std::int64_t x = xOf(v);
            if (x == seam || (x < seam) != (side == 0) || m_vertexEdge[std::size_t(v)] < 0) continue;
            bool deferred = false;
            if (tryRemove(sd.sc, v, seam, deferred)) ++sd.removed;
            else if (deferred) sd.deferred.push_back(v);
          }
        };
        if (detail::workerCount(threads, 2) > 1) {
          std::thread right([&] { sweep(1); });
          sweep(0);
          right.join();
        } else {
          sweep(0);
          sweep(1);
        }
        std::vector<std::int32_t> rest = sides[0].deferred;
        rest.insert(rest.end(), sides[1].deferred.begin(), sides[1].deferred.end());
        for (std::int32_t v = 0; v < nv; ++v)
          if (xOf(v) == seam) rest.push_back(v);
        std::sort(rest.begin(), rest.end());
        bool deferred = false;
        for (std::int32_t v : rest)
          if (m_vertexEdge[std::size_t(v)] >= 0 && tryRemove(sides[0].sc, v, -1, deferred)) ++now;
        now += sides[0].removed + sides[1].removed;
      }
      removed += now;
      if (now == 0) break;
    }
    finish(nullptr);
    return removed;
  }

private:
  static std::int32_t next(std::int32_t e) { return e % 3 == 2 ? e - 2 : e + 1; }
  static std::int32_t prev(std::int32_t e) { return e % 3 == 0 ? e + 2 : e - 1; }
  std::int64_t xOf(std::int32_t v) const { return m_xy[2 * std::size_t(v)]; }
  std::int64_t yOf(std::int32_t v) const { return m_xy[2 * std::size_t(v) + 1]; }
  double heightOf(std::int32_t v) const { return m_h[std::size_t(m_sample[std::size_t(v)])]; }
  std::int64_t orient(std::int32_t a, std::int32_t b, std::int32_t c) const {
    return detail::orient2(xOf(a), yOf(a), xOf(b), yOf(b), xOf(c), yOf(c));
  }
  bool inCircle(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) const {
    return detail::inCircle(xOf(a), yOf(a), xOf(b), yOf(b), xOf(c), yOf(c), xOf(d), yOf(d), m_smallGrid);
  }

  void build(std::vector<std::int32_t>* twins, const LatticeWindow& w) {
    // vertices numbered in sample order, through a map over the window's samples
    const std::int64_t ww = std::int64_t(w.x1) - w.x0 + 1, wh = std::int64_t(w.y1) - w.y0 + 1;
    const auto local = [&](std::int32_t s) {
      const std::int64_t row = std::int64_t(s) / m_n0, x = s - m_n0 * row - w.x0, y = row - w.y0;
      if (x < 0 || x >= ww || y < 0 || y >= wh)
        throw InvalidArgument("removeLatticeVertices: a triangle corner (sample " + std::to_string(s) +
                              ") lies outside the window");
      return std::size_t(x + ww * y);
    };
    std::vector<std::int32_t> vertexOf(std::size_t(ww * wh), -1), corner(3 * m_out.size());
    for (std::size_t t = 0; t < m_out.size(); ++t)
      for (std::size_t k = 0; k < 3; ++k) vertexOf[std::size_t(corner[3 * t + k] = std::int32_t(local(m_out[t].v[k])))] = 0;
    for (std::int64_t y = 0; y < wh; ++y)
      for (std::int64_t x = 0; x < ww; ++x)
        if (vertexOf[std::size_t(x + ww * y)] == 0) {
          vertexOf[std::size_t(x + ww * y)] = std::int32_t(m_sample.size());
          m_sample.push_back(std::int32_t(x + w.x0 + m_n0 * (y + w.y0)));
        }
    const std::size_t nv = m_sample.size(), nh = 3 * m_out.size();
    m_xy.resize(2 * nv);
    for (std::size_t v = 0; v < nv; ++v) {
      const std::int32_t c = std::int32_t(std::int64_t(m_sample[v]) / m_n0); // one division: rows
      m_xy[2 * v] = m_sample[v] - std::int32_t(m_n0) * c;
      m_xy[2 * v + 1] = c;
    }
    m_origin.resize(nh);
    for (std::size_t e = 0; e < nh; ++e) m_origin[e] = vertexOf[std::size_t(corner[e])];
    m_vertexEdge.assign(nv, -1);
    for (std::size_t e = 0; e < nh; ++e) m_vertexEdge[std::size_t(m_origin[e])] = std::int32_t(e);
    if (twins) {
      m_twin.swap(*twins);
    } else { // outgoing half-edges per vertex (CSR), then each half-edge's twin among its head's
      std::vector<std::int32_t> start(nv + 1, 0), list(nh);
      for (std::int32_t o : m_origin) ++start[std::size_t(o) + 1];
      for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
      std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t e = 0; e < nh; ++e) list[std::size_t(fill[std::size_t(m_origin[e])]++)] = std::int32_t(e);
      m_twin.assign(nh, -1);
      for (std::size_t e = 0; e < nh; ++e) {
        const std::int32_t a = m_origin[e], b = m_origin[std::size_t(next(std::int32_t(e)))];
        for (std::int32_t k = start[std::size_t(b)]; k < start[std::size_t(b) + 1]; ++k) {
          const std::int32_t f = list[std::size_t(k)];
          if (m_origin[std::size_t(next(f))] == a) {
            m_twin[e] = f;
            break;
          }
        }
      }
    }
    m_alive.assign(m_out.size(), 1);
  }

  /// The samples of the closed triangle within ε of its plane.
  bool within(std::int32_t a, std::int32_t b, std::int32_t c) const {
    const std::int64_t x[3] = {xOf(a), xOf(b), xOf(c)}, y[3] = {yOf(a), yOf(b), yOf(c)};
    return !(detail::planeError(m_h, m_n0, x, y, m_eps).error > m_eps);
  }

  /// Delaunay-preferring ear clipping of the simple counter-clockwise polygon sc.ring (positions);
  /// false if no valid ear is found (not expected for a simple polygon).
  bool earClip(Scratch& sc) const {
    sc.cand.clear();
    std::array<std::int32_t, kMaxRing> poly{};
    std::size_t n = sc.ring.size();
    for (std::size_t i = 0; i < n; ++i) poly[i] = std::int32_t(i);
    while (n > 3) {
      std::size_t chosen = n, fallback = n;
      for (std::size_t i = 0; i < n && chosen == n; ++i) {
        const std::int32_t pa = poly[(i + n - 1) % n], pb = poly[i], pc = poly[(i + 1) % n];
        const std::int32_t a = sc.ring[std::size_t(pa)], b = sc.ring[std::size_t(pb)], c = sc.ring[std::size_t(pc)];
        if (orient(a, b, c) <= 0) continue;
        bool ear = true, empty = true;
        for (std::size_t j = 0; j < n && ear; ++j) {
          const std::int32_t q = poly[j];
          if (q == pa || q == pb || q == pc) continue;
          const std::int32_t d = sc.ring[std::size_t(q)];
          if (orient(a, b, d) >= 0 && orient(b, c, d) >= 0 && orient(c, a, d) >= 0) ear = false;
          else if (empty && inCircle(a, b, c, d)) empty = false;
        }
        if (!ear) continue;
        if (empty) chosen = i;
        else if (fallback == n) fallback = i;
      }
      if (chosen == n) chosen = fallback;
      if (chosen == n) return false;
      sc.cand.push_back({poly[(chosen + n - 1) % n], poly[chosen], poly[(chosen + 1) % n]});
      for (std::size_t j = chosen; j + 1 < n; ++j) poly[j] = poly[j + 1];
      --n;
    }
    sc.cand.push_back({poly[0], poly[1], poly[2]});
    return true;
  }

  /// Fan from ring position j; false if a triangle is not counter-clockwise.
  bool fan(Scratch& sc, std::size_t j) const {
    sc.cand.clear();
    const std::size_t n = sc.ring.size();
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const std::int32_t pb = std::int32_t((j + i) % n), pc = std::int32_t((j + i + 1) % n);
      if (orient(sc.ring[j], sc.ring[std::size_t(pb)], sc.ring[std::size_t(pc)]) <= 0) return false;
      sc.cand.push_back({std::int32_t(j), pb, pc});
    }
    return true;
  }

  /// The removed vertex's own sample against the candidate (the likeliest to fail: greedy
  /// insertion put it there because it was the worst), then every sample of the hole.
  bool candidateWithin(const Scratch& sc, std::int32_t v) const {
    for (const auto& t : sc.cand) {
      const std::int32_t a = sc.ring[std::size_t(t[0])], b = sc.ring[std::size_t(t[1])], c = sc.ring[std::size_t(t[2])];
      const std::int64_t wa = orient(b, c, v), wb = orient(c, a, v), wc = orient(a, b, v);
      if (wa < 0 || wb < 0 || wc < 0) continue;
      const double z = (double(wa) * heightOf(a) + double(wb) * heightOf(b) + double(wc) * heightOf(c)) /
                       double(wa + wb + wc);
      if (std::fabs(z - heightOf(v)) > m_eps) return false;
      break;
    }
    for (const auto& t : sc.cand)
      if (!within(sc.ring[std::size_t(t[0])], sc.ring[std::size_t(t[1])], sc.ring[std::size_t(t[2])])) return false;
    return true;
  }

  /// Removes v if it can go; with \p avoidColumn ≥ 0 leaves it (deferred = true) when its ring
  /// touches that column, so that two threads on either side never write the same elements.
  bool tryRemove(Scratch& sc, std::int32_t v, std::int64_t avoidColumn, bool& deferred) {
    // the star: triangles (v, r_i, r_i+1) counter-clockwise; a border vertex starts at its border edge
    std::int32_t e = m_vertexEdge[std::size_t(v)];
    for (std::size_t guard = 0; m_twin[std::size_t(e)] >= 0 && guard < kMaxRing; ++guard) {
      e = next(m_twin[std::size_t(e)]);
      if (e == m_vertexEdge[std::size_t(v)]) break;
    }
    const bool border = m_twin[std::size_t(e)] < 0;
    sc.ring.clear();
    sc.outer.clear();
    sc.star.clear();
    const std::int32_t first = e;
    while (true) {
      if (sc.ring.size() + 1 >= kMaxRing) return false;
      sc.star.push_back(e / 3);
      sc.ring.push_back(m_origin[std::size_t(next(e))]);
      sc.outer.push_back(m_twin[std::size_t(next(e))]);
      const std::int32_t back = m_twin[std::size_t(prev(e))];
      if (back < 0) {
        sc.ring.push_back(m_origin[std::size_t(prev(e))]);
        sc.outer.push_back(-1); // the new border edge r_m → r_0
        break;
      }
      e = back;
      if (e == first) break;
    }
    if (border != (sc.outer.back() == -1 && sc.ring.size() == sc.star.size() + 1)) return false;
    if (border && orient(sc.ring.front(), v, sc.ring.back()) != 0) return false; // a corner
    if (sc.ring.size() < 3) return false;
    if (avoidColumn >= 0)
      for (std::int32_t r : sc.ring)
        if (xOf(r) == avoidColumn) {
          deferred = true;
          return false;
        }
    // any triangulation of the hole interpolates the ring's heights: v must be within ε of their range
    double lo = heightOf(sc.ring[0]), hi = lo;
    for (std::int32_t r : sc.ring) {
      lo = std::min(lo, heightOf(r));
      hi = std::max(hi, heightOf(r));
    }
    if (heightOf(v) > hi + m_eps || heightOf(v) < lo - m_eps) return false;
    bool ok = earClip(sc) && candidateWithin(sc, v);
    for (std::size_t j = 0; !ok && j < sc.ring.size(); ++j) ok = fan(sc, j) && candidateWithin(sc, v);
    if (!ok) return false;
    commit(sc, v);
    return true;
  }

  void commit(const Scratch& sc, std::int32_t v) {
    const std::size_t n = sc.ring.size();
    // new triangle i goes to star slot i; the star has one (border) or two (interior) slots more
    for (std::size_t i = 0; i < sc.cand.size(); ++i) {
      const std::int32_t t = sc.star[i];
      for (int k = 0; k < 3; ++k) m_origin[3 * std::size_t(t) + std::size_t(k)] = sc.ring[std::size_t(sc.cand[i][std::size_t(k)])];
    }
    for (std::size_t i = sc.cand.size(); i < sc.star.size(); ++i) m_alive[std::size_t(sc.star[i])] = 0;
    for (std::size_t i = 0; i < sc.cand.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const std::int32_t he = 3 * sc.star[i] + k;
        const std::int32_t pa = sc.cand[i][std::size_t(k)], pb = sc.cand[i][std::size_t((k + 1) % 3)];
        m_vertexEdge[std::size_t(sc.ring[std::size_t(pa)])] = he;
        if (std::size_t(pb) == (std::size_t(pa) + 1) % n) { // a hole edge: its outside twin
          const std::int32_t o = sc.outer[std::size_t(pa)];
          m_twin[std::size_t(he)] = o;
          if (o >= 0) m_twin[std::size_t(o)] = he;
          continue;
        }
        for (std::size_t j = 0; j < sc.cand.size(); ++j) // a diagonal: its reverse in another new triangle
          for (int l = 0; l < 3; ++l)
            if (sc.cand[j][std::size_t(l)] == pb && sc.cand[j][std::size_t((l + 1) % 3)] == pa)
              m_twin[std::size_t(he)] = 3 * sc.star[j] + l;
      }
    m_vertexEdge[std::size_t(v)] = -1;
  }

  std::vector<LatticeTriangle>& m_out;
  const double* m_h;
  std::int64_t m_n0, m_n1;
  double m_eps;
  bool m_smallGrid;
  std::vector<std::int32_t> m_sample;             // per vertex: linear sample index
  std::vector<std::int32_t> m_xy;                 // per vertex: x, y
  std::vector<std::int32_t> m_origin, m_twin;     // per half-edge
  std::vector<std::int32_t> m_vertexEdge;               // per vertex: an outgoing half-edge, −1 when removed
  std::vector<std::uint8_t> m_alive;              // per triangle slot
};

} // namespace

std::size_t removeLatticeVertices(std::vector<LatticeTriangle>& triangles, const LatticeValues& heights, double epsilon,
                                  int passes, std::vector<std::int32_t>* twins, std::int32_t seamColumn,
                                  unsigned threads) {
  if (!(epsilon >= 0)) throw InvalidArgument("removeLatticeVertices: epsilon must be ≥ 0");
  if (heights.components != 1 || heights.values.size() != heights.n0 * heights.n1)
    throw InvalidArgument("removeLatticeVertices: heights must be one component of N0 · N1 values");
  if (std::int64_t(std::max(heights.n0, heights.n1)) > detail::kMaxLatticeSide)
    throw InvalidArgument("removeLatticeVertices: a side above 2^20 samples");
  if (triangles.empty() || passes <= 0) return 0;
  if (twins && twins->size() != 3 * triangles.size())
    throw InvalidArgument("removeLatticeVertices: twins must have 3 entries per triangle");
  const LatticeWindow all{0, std::int32_t(heights.n0) - 1, 0, std::int32_t(heights.n1) - 1};
  return VertexRemover(triangles, heights, epsilon, twins, all).run(passes, seamColumn, threads);
}

namespace {

void checkSweepInput(const std::vector<LatticeTriangle>& triangles, const std::vector<std::int32_t>& twins,
                     const LatticeValues& heights, double epsilon, const std::vector<std::uint8_t>* keep,
                     const char* what) {
  const std::string name(what);
  if (!(epsilon >= 0)) throw InvalidArgument(name + ": epsilon must be ≥ 0");
  if (heights.components != 1 || heights.values.size() != heights.n0 * heights.n1)
    throw InvalidArgument(name + ": heights must be one component of N0 · N1 values");
  if (std::int64_t(std::max(heights.n0, heights.n1)) > detail::kMaxLatticeSide)
    throw InvalidArgument(name + ": a side above 2^20 samples");
  if (twins.size() != 3 * triangles.size()) throw InvalidArgument(name + ": twins must have 3 entries per triangle");
  if (keep && keep->size() != heights.values.size()) throw InvalidArgument(name + ": keep must have N0 · N1 entries");
}

} // namespace

std::size_t removeLatticeVerticesInWindow(std::vector<LatticeTriangle>& triangles, std::vector<std::int32_t>& twins,
                                          const LatticeValues& heights, double epsilon, const LatticeWindow& window,
                                          const std::vector<std::uint8_t>* keep) {
  checkSweepInput(triangles, twins, heights, epsilon, keep, "removeLatticeVerticesInWindow");
  if (window.x0 < 0 || window.y0 < 0 || window.x1 <= window.x0 || window.y1 <= window.y0 ||
      std::size_t(window.x1) >= heights.n0 || std::size_t(window.y1) >= heights.n1)
    throw InvalidArgument("removeLatticeVerticesInWindow: the window is empty or outside the grid");
  if (triangles.empty()) return 0;
  VertexRemover remover(triangles, heights, epsilon, &twins, window);
  // a side inside the grid is shared with a neighbouring window: its vertices stay
  const bool left = window.x0 > 0, right = std::size_t(window.x1) + 1 < heights.n0, bottom = window.y0 > 0,
             top = std::size_t(window.y1) + 1 < heights.n1;
  const std::size_t removed = remover.sweep([&](std::int64_t x, std::int64_t y) {
    return !((left && x == window.x0) || (right && x == window.x1) || (bottom && y == window.y0) ||
             (top && y == window.y1) || (keep && (*keep)[std::size_t(x) + heights.n0 * std::size_t(y)]));
  });
  remover.finish(&twins);
  return removed;
}

std::size_t removeLatticeVerticesOnLines(std::vector<LatticeTriangle>& triangles, std::vector<std::int32_t>& twins,
                                         const LatticeValues& heights, double epsilon,
                                         const std::vector<std::int32_t>& columns,
                                         const std::vector<std::int32_t>& rows, const std::vector<std::uint8_t>* keep) {
  checkSweepInput(triangles, twins, heights, epsilon, keep, "removeLatticeVerticesOnLines");
  std::vector<std::uint8_t> onColumn(heights.n0, 0), onRow(heights.n1, 0);
  for (std::int32_t c : columns) {
    if (c < 0 || std::size_t(c) >= heights.n0) throw InvalidArgument("removeLatticeVerticesOnLines: a column outside the grid");
    onColumn[std::size_t(c)] = 1;
  }
  for (std::int32_t r : rows) {
    if (r < 0 || std::size_t(r) >= heights.n1) throw InvalidArgument("removeLatticeVerticesOnLines: a row outside the grid");
    onRow[std::size_t(r)] = 1;
  }
  if (triangles.empty()) return 0;
  const LatticeWindow all{0, std::int32_t(heights.n0) - 1, 0, std::int32_t(heights.n1) - 1};
  VertexRemover remover(triangles, heights, epsilon, &twins, all);
  const std::size_t removed = remover.sweep([&](std::int64_t x, std::int64_t y) {
    return (onColumn[std::size_t(x)] != 0 || onRow[std::size_t(y)] != 0) &&
           !(keep && (*keep)[std::size_t(x) + heights.n0 * std::size_t(y)]);
  });
  remover.finish(&twins);
  return removed;
}

} // namespace splinewave::mesh
