// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.2 (crossings on the B-spline) with issue 14's refinement: tetrahedra crossed by
// f = τ are bisected at their longest edge, conformingly (an edge is split in every
// tetrahedron around it), until the linear cut of each follows the B-spline's level set within
// the tolerance.
#include "splinewave/implicit/level_set_refinement.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/edge_crossing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace splinewave::implicit {
namespace {

using Point = std::array<double, 3>;
constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
}

double distance2(const Point& a, const Point& b) {
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}

Point midpoint(const Point& a, const Point& b) {
  return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
}

class Refinement {
public:
  Refinement(mesh::TetMesh& mesh, const wavelet::BSplineField& field, double tau, double tolerance)
      : m_mesh(mesh), m_field(field), m_tau(tau), m_tolerance(tolerance) {
    m_interior.resize(mesh.points.size());
    for (std::size_t i = 0; i < m_interior.size(); ++i) m_interior[i] = isInterior(mesh.values[i], tau);
    // Point → tetrahedra of the input (counting sort); later ones go to linked lists.
    m_start.assign(mesh.points.size() + 1, 0);
    for (const auto& t : mesh.tets)
      for (std::uint32_t v : t) ++m_start[v + 1];
    for (std::size_t i = 1; i < m_start.size(); ++i) m_start[i] += m_start[i - 1];
    m_list.resize(m_start.back());
    std::vector<std::size_t> fill(m_start.begin(), m_start.end() - 1);
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
      for (std::uint32_t v : mesh.tets[t]) m_list[fill[v]++] = std::uint32_t(t);
    m_head.assign(mesh.points.size(), -1);
  }

  bool cut(std::size_t t) const {
    const auto& v = m_mesh.tets[t];
    const int n = m_interior[v[0]] + m_interior[v[1]] + m_interior[v[2]] + m_interior[v[3]];
    return n != 0 && n != 4;
  }

  /// The cut test of the header on tetrahedron \p t (which must be cut).
  bool fails(std::size_t t) {
    Point poly[4];
    bool twice = false;
    const int n = cutPolygon(t, poly, &twice);
    if (twice) return true;
    Point centroid{0, 0, 0};
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) centroid[std::size_t(k)] += poly[i][std::size_t(k)] / n;
    double nearest2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) nearest2 = std::min(nearest2, distance2(centroid, poly[i]));
    if (deviation(centroid, nearest2) > m_tolerance) return true;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (deviation(midpoint(poly[i], poly[j]), 0.25 * distance2(poly[i], poly[j])) > m_tolerance) return true;
    return false;
  }

  /// The largest deviation estimate of fails() over tetrahedron \p t's test points (0 if uncut).
  double worstDeviation(std::size_t t) {
    Point poly[4];
    const int n = cutPolygon(t, poly, nullptr);
    double worst = 0;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        worst = std::max(worst, deviation(midpoint(poly[i], poly[j]), 0.25 * distance2(poly[i], poly[j])));
    return worst;
  }

  /// Local numbers of the longest edge of \p t (ties: the smaller edge key) and its squared length.
  std::pair<int, double> longestEdge(std::size_t t) const {
    const auto& v = m_mesh.tets[t];
    int best = -1;
    double bestLen = -1;
    std::uint64_t bestKey = 0;
    for (int e = 0; e < 6; ++e) {
      const std::uint32_t a = v[std::size_t(kEdges[e][0])], b = v[std::size_t(kEdges[e][1])];
      const double len = distance2(m_mesh.points[a], m_mesh.points[b]);
      const std::uint64_t key = edgeKey(a, b);
      if (len > bestLen || (len == bestLen && key < bestKey)) best = e, bestLen = len, bestKey = key;
    }
    return {best, bestLen};
  }

  /// Marks edge (a, b) for bisection: its midpoint becomes a point now.
  void mark(std::uint32_t a, std::uint32_t b) {
    const auto [it, fresh] = m_marked.try_emplace(edgeKey(a, b), std::uint32_t(m_mesh.points.size()));
    if (!fresh) return;
    const Point m = midpoint(m_mesh.points[a], m_mesh.points[b]);
    const double f = m_field.value(m);
    m_mesh.points.push_back(m);
    m_mesh.values.push_back(f);
    m_interior.push_back(isInterior(f, m_tau));
    m_head.push_back(-1);
    m_flag.resize(m_mesh.points.size(), 0);
    m_flag[a] = m_flag[b] = 1;
    m_order.emplace_back(a, b);
  }

  bool anyMarked() const { return !m_marked.empty(); }
  std::size_t markedCount() const { return m_marked.size(); }

  /// Splits every tetrahedron that contains a marked edge (recursively, so that children split
  /// the other marked edges they contain); appends the cut tetrahedra among the results to \p cut.
  void splitMarked(std::vector<std::uint32_t>& cutOut) {
    std::vector<std::uint32_t> around;
    for (const auto& [a, b] : m_order) {
      // The tetrahedra that contain the edge now: those around a (its lists may name slots that
      // no longer contain a) that also contain b.
      around.clear();
      auto has = [&](std::uint32_t t, std::uint32_t p) {
        const auto& v = m_mesh.tets[t];
        return v[0] == p || v[1] == p || v[2] == p || v[3] == p;
      };
      if (a < m_start.size() - 1)
        for (std::size_t i = m_start[a]; i < m_start[a + 1]; ++i)
          if (has(m_list[i], a) && has(m_list[i], b)) around.push_back(m_list[i]);
      // Linked nodes whose slot lost a are unlinked on the way, keeping the lists short.
      for (std::int32_t* link = &m_head[a]; *link >= 0;) {
        const auto& node = m_nodes[std::size_t(*link)];
        if (!has(node.first, a)) {
          *link = node.second;
          continue;
        }
        if (has(node.first, b)) around.push_back(node.first);
        link = &m_nodes[std::size_t(*link)].second;
      }
      for (std::uint32_t t : around) splitRecursively(t, false, cutOut);
    }
    for (const auto& [a, b] : m_order) m_flag[a] = m_flag[b] = 0;
    m_order.clear();
    m_marked.clear();
  }

private:
  /// The crossings of tetrahedron \p t's cut edges into \p poly (returns their number); with
  /// \p twice, whether an uncut edge's midpoint lies on the other side (stops there).
  int cutPolygon(std::size_t t, Point* poly, bool* twice) {
    const auto& v = m_mesh.tets[t];
    int n = 0;
    for (const auto& e : kEdges) {
      const std::uint32_t a = v[std::size_t(e[0])], b = v[std::size_t(e[1])];
      if (m_interior[a] != m_interior[b]) {
        poly[n++] = crossing(a, b);
      } else if (twice && isInterior(m_field.value(midpoint(m_mesh.points[a], m_mesh.points[b])), m_tau) !=
                              bool(m_interior[a])) {
        *twice = true;
        return n;
      }
    }
    return n;
  }

  void splitRecursively(std::size_t t, bool isNew, std::vector<std::uint32_t>& cutOut) {
    const auto v = m_mesh.tets[t];
    int best = -1;
    double bestLen = -1;
    std::uint32_t mid = 0;
    for (int e = 0; e < 6; ++e) {
      const std::uint32_t a = v[std::size_t(kEdges[e][0])], b = v[std::size_t(kEdges[e][1])];
      if (!m_flag[a] || !m_flag[b]) continue;
      const auto it = m_marked.find(edgeKey(a, b));
      if (it == m_marked.end()) continue;
      const double len = distance2(m_mesh.points[a], m_mesh.points[b]);
      if (len > bestLen) best = e, bestLen = len, mid = it->second;
    }
    if (best < 0) {
      if (isNew && cut(t)) cutOut.push_back(std::uint32_t(t));
      return;
    }
    // Replacing one end of the edge by its midpoint keeps the orientation (half the volume).
    auto first = v, second = v;
    first[std::size_t(kEdges[best][1])] = mid;
    second[std::size_t(kEdges[best][0])] = mid;
    m_mesh.tets[t] = first;
    m_mesh.tets.push_back(second);
    const std::size_t other = m_mesh.tets.size() - 1;
    // The slot t gained the midpoint; the new slot has all of second's points.
    link(mid, std::uint32_t(t));
    for (std::uint32_t p : second) link(p, std::uint32_t(other));
    splitRecursively(t, true, cutOut);
    splitRecursively(other, true, cutOut);
  }

  void link(std::uint32_t point, std::uint32_t tet) {
    m_nodes.emplace_back(tet, m_head[point]);
    m_head[point] = std::int32_t(m_nodes.size() - 1);
  }

  const Point& crossing(std::uint32_t a, std::uint32_t b) {
    const auto [it, fresh] = m_crossings.try_emplace(edgeKey(a, b));
    if (fresh) {
      const Point& p0 = m_mesh.points[a];
      const Point& p1 = m_mesh.points[b];
      const double s = bsplineCrossing(m_field, p0, p1, m_interior[a] != 0, m_tau);
      it->second = {p0[0] + s * (p1[0] - p0[0]), p0[1] + s * (p1[1] - p0[1]), p0[2] + s * (p1[2] - p0[2])};
    }
    return it->second;
  }

  /// Distance estimate from \p x to the level set: the first-order |f − τ| / |∇f|, but at most
  /// the distance to a crossing (squared: \p crossing2), which lies on the level set.
  double deviation(const Point& x, double crossing2) const {
    double g[3];
    const double f = m_field.valueAndGradient(x, g);
    const double grad = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    const double bound = std::sqrt(crossing2);
    return std::abs(f - m_tau) >= bound * grad ? bound : std::abs(f - m_tau) / grad;
  }

  mesh::TetMesh& m_mesh;
  const wavelet::BSplineField& m_field;
  double m_tau, m_tolerance;
  std::vector<std::uint8_t> m_interior, m_flag;
  std::unordered_map<std::uint64_t, std::uint32_t> m_marked;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> m_order; ///< marked edges in marking order
  std::vector<std::size_t> m_start;                             ///< input tetrahedra per point (CSR)
  std::vector<std::uint32_t> m_list;
  std::vector<std::int32_t> m_head;                             ///< per point: newest linked node, −1
  std::vector<std::pair<std::uint32_t, std::int32_t>> m_nodes;  ///< (tetrahedron, next node)
  std::unordered_map<std::uint64_t, Point> m_crossings;
};

} // namespace

mesh::TetMesh refineAlongLevelSet(const mesh::TetMesh& mesh, const wavelet::BSplineField& field, double tau,
                                  double tolerance, LevelSetRefinementReport* report) {
  if (field.rank() != 3)
    throw InvalidArgument("field: level-set refinement needs a 3-D field, got rank " + std::to_string(field.rank()));
  if (mesh.values.size() != mesh.points.size()) throw InvalidArgument("mesh: one value per point expected");
  if (!std::isfinite(tolerance)) throw InvalidArgument("tolerance: must be finite");
  LevelSetRefinementReport rep;
  mesh::TetMesh out = mesh;
  if (tolerance > 0) {
    Refinement r(out, field, tau, tolerance);
    std::vector<std::uint32_t> candidates, next;
    for (std::size_t t = 0; t < out.tets.size(); ++t)
      if (r.cut(t)) candidates.push_back(std::uint32_t(t));
    const double shortest = std::max(tolerance, kMinimumEdge), shortest2 = shortest * shortest;
    const std::size_t budget = kBudgetFactor * mesh.tets.size() + kBudgetExtra;
    while (!candidates.empty()) {
      const bool full = out.tets.size() >= budget;
      rep.budgetReached = rep.budgetReached || full;
      for (std::uint32_t t : candidates) {
        if (!r.fails(t)) continue;
        const auto [e, len2] = r.longestEdge(t);
        if (len2 <= shortest2 || full) {
          if (len2 > tolerance * tolerance) {
            ++rep.unresolvedTetrahedra;
            rep.unresolvedDeviation = std::max(rep.unresolvedDeviation, r.worstDeviation(t));
          }
          continue;
        }
        const auto& v = out.tets[t];
        r.mark(v[std::size_t(kEdges[e][0])], v[std::size_t(kEdges[e][1])]);
      }
      if (!r.anyMarked()) break;
      ++rep.rounds;
      rep.bisectedEdges += r.markedCount();
      next.clear();
      r.splitMarked(next);
      candidates.swap(next);
    }
    for (std::size_t t = 0; t < out.tets.size(); ++t) rep.cutTetrahedra += r.cut(t) ? 1 : 0;
  }
  if (report) *report = rep;
  return out;
}

} // namespace splinewave::implicit
