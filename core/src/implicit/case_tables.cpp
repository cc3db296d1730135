// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.2 (Fig. 16b): the marching-tetrahedron look-up table, and the tables of the cube-based
// extractors it is contrasted with (marching cubes; Figs. 19, 20) — all derived here from the
// geometry of the cell, with the orientation fixed by the side of the interior vertices.
#include "splinewave/implicit/case_tables.hpp"

#include "splinewave/mesh/uniform_grid_mesh.hpp"

#include <algorithm>
#include <cassert>

namespace splinewave::implicit {
namespace {

using Vec = std::array<double, 3>;

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Cell geometry for orienting: vertex positions and edges as vertex pairs.
struct Cell {
  std::vector<Vec> corners;
  std::vector<std::array<int, 2>> edges;

  Vec midpoint(int e) const {
    const Vec& a = corners[std::size_t(edges[std::size_t(e)][0])];
    const Vec& b = corners[std::size_t(edges[std::size_t(e)][1])];
    return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
  }
  /// Σ over the polygon's edges of (interior end − exterior end): points into the interior.
  Vec towardInterior(const std::vector<int>& polygon, unsigned bits) const {
    Vec d{0, 0, 0};
    for (int e : polygon) {
      const int a = edges[std::size_t(e)][0], b = edges[std::size_t(e)][1];
      const Vec v = sub(corners[std::size_t(b)], corners[std::size_t(a)]);
      const double s = (bits >> a) & 1u ? -1.0 : 1.0; // a interior: interior is toward a
      for (int c = 0; c < 3; ++c) d[std::size_t(c)] += s * v[std::size_t(c)];
    }
    return d;
  }
  /// Newell normal of the polygon through the edge midpoints.
  Vec normal(const std::vector<int>& polygon) const {
    Vec n{0, 0, 0};
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec p = midpoint(polygon[i]), q = midpoint(polygon[(i + 1) % polygon.size()]);
      const Vec c = cross(p, q);
      for (int k = 0; k < 3; ++k) n[std::size_t(k)] += c[std::size_t(k)];
    }
    return n;
  }
  /// Reverses \p polygon unless its normal points away from the interior.
  void orient(std::vector<int>& polygon, unsigned bits) const {
    if (dot(normal(polygon), towardInterior(polygon, bits)) > 0.0)
      std::vector<int>(polygon.rbegin(), polygon.rend()).swap(polygon);
  }
};

/// Isosurface polygons of one tetrahedron (vertex ids v[0..3] into \p cell, edge ids given by
/// \p edgeId(a, b)), oriented.
template <class EdgeId>
std::vector<std::vector<int>> tetPolygons(const Cell& cell, const std::array<int, 4>& v, unsigned cellBits, EdgeId edgeId) {
  std::vector<int> in, out;
  for (int i = 0; i < 4; ++i) ((cellBits >> v[std::size_t(i)]) & 1u ? in : out).push_back(v[std::size_t(i)]);
  std::vector<std::vector<int>> polygons;
  if (in.empty() || out.empty()) return polygons;
  std::vector<int> polygon;
  if (in.size() == 1 || out.size() == 1) {
    const int lone = in.size() == 1 ? in[0] : out[0];
    for (int other : (in.size() == 1 ? out : in)) polygon.push_back(edgeId(lone, other));
  } else {
    // Quadrilateral in0–out0, in0–out1, in1–out1, in1–out0 (a cycle on the tetrahedron).
    polygon = {edgeId(in[0], out[0]), edgeId(in[0], out[1]), edgeId(in[1], out[1]), edgeId(in[1], out[0])};
  }
  cell.orient(polygon, cellBits);
  polygons.push_back(polygon);
  return polygons;
}

void appendFan(const std::vector<int>& polygon, std::vector<std::array<std::uint8_t, 3>>& out) {
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    out.push_back({std::uint8_t(polygon[0]), std::uint8_t(polygon[i]), std::uint8_t(polygon[i + 1])});
}

/// Whether cube edges \p e and \p f lie on one face of the cube (all four ends share a coordinate).
bool onCommonFace(int e, int f) {
  const auto& edges = cubeEdges();
  const int c[4] = {edges[std::size_t(e)].from, edges[std::size_t(e)].to, edges[std::size_t(f)].from, edges[std::size_t(f)].to};
  for (int axis = 0; axis < 3; ++axis) {
    const int bit = (c[0] >> axis) & 1;
    if (((c[1] >> axis) & 1) == bit && ((c[2] >> axis) & 1) == bit && ((c[3] >> axis) & 1) == bit) return true;
  }
  return false;
}

/// Fan-triangulates a marching-cubes loop from the first start whose diagonals all cross the
/// cube's inside: a diagonal between two crossings of one face would lie in that face, and the
/// neighbour across an ambiguous face may draw the same one — an edge of four triangles.
void appendCubeLoop(std::vector<int> loop, std::vector<std::array<std::uint8_t, 3>>& out) {
  const std::size_t n = loop.size();
  for (std::size_t start = 0; start < n; ++start) {
    bool clean = true;
    for (std::size_t i = 2; i + 1 < n && clean; ++i) clean = !onCommonFace(loop[start], loop[(start + i) % n]);
    if (clean) {
      std::rotate(loop.begin(), loop.begin() + std::ptrdiff_t(start), loop.end());
      break;
    }
  }
  appendFan(loop, out);
}

Cell cubeCell() {
  Cell cell;
  for (int c = 0; c < 8; ++c) cell.corners.push_back({double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)});
  for (const CubeEdge& e : cubeEdges()) cell.edges.push_back({e.from, e.to});
  return cell;
}

int cubeEdgeId(int a, int b) {
  if (a > b) std::swap(a, b);
  const auto& edges = cubeEdges();
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (edges[e].from == a && edges[e].to == b) return int(e);
  assert(false && "not a cube edge");
  return -1;
}

} // namespace

const std::array<std::array<int, 2>, 6>& tetEdges() {
  static const std::array<std::array<int, 2>, 6> edges = {{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};
  return edges;
}

const TetCaseTable& tetCaseTable() {
  static const TetCaseTable table = [] {
    TetCaseTable t;
    Cell cell;
    cell.corners = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; // positively oriented
    for (const auto& e : tetEdges()) cell.edges.push_back(e);
    auto edgeId = [](int a, int b) {
      if (a > b) std::swap(a, b);
      for (std::size_t e = 0; e < 6; ++e)
        if (tetEdges()[e][0] == a && tetEdges()[e][1] == b) return int(e);
      return -1;
    };
    for (unsigned bits = 0; bits < 16; ++bits)
      for (const auto& polygon : tetPolygons(cell, {0, 1, 2, 3}, bits, edgeId)) appendFan(polygon, t.triangles[bits]);
    return t;
  }();
  return table;
}

const std::array<CubeEdge, 19>& cubeEdges() {
  static const std::array<CubeEdge, 19> edges = [] {
    std::array<CubeEdge, 19> out{};
    std::size_t n = 0;
    // Axis edges first, then face diagonals, then the body diagonal: by the number of axes moved.
    for (int moved = 1; moved <= 3; ++moved)
      for (int from = 0; from < 8; ++from)
        for (int dir = 1; dir < 8; ++dir)
          if ((from & dir) == 0 && __builtin_popcount(unsigned(dir)) == moved)
            out[n++] = {std::uint8_t(from), std::uint8_t(from | dir), std::uint8_t(dir)};
    assert(n == 19);
    return out;
  }();
  return edges;
}

const CubeCaseTable& marchingCubesTable() {
  static const CubeCaseTable table = [] {
    const Cell cell = cubeCell();
    // Faces as corner cycles (orientation of the cycle is irrelevant for the walk).
    const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    CubeCaseTable t;
    for (unsigned bits = 0; bits < 256; ++bits) {
      t.offset[bits] = std::uint32_t(t.triangles.size());
      // Directed face segments: seen from outside the cube, the interior corners of a face lie
      // to the right of its segments; then the segments close head to tail into loops whose
      // right-hand normals point out of the interior (toward decreasing f).
      std::array<int, 12> next;
      next.fill(-1);
      for (const auto& face : faces) {
        Vec centre{0, 0, 0};
        for (int i = 0; i < 4; ++i)
          for (int k = 0; k < 3; ++k) centre[std::size_t(k)] += 0.25 * cell.corners[std::size_t(face[i])][std::size_t(k)];
        const Vec outward = sub(centre, {0.5, 0.5, 0.5});
        int crossed[4], n = 0;
        for (int i = 0; i < 4; ++i) {
          const int a = face[i], b = face[(i + 1) % 4];
          crossed[i] = (((bits >> a) ^ (bits >> b)) & 1u) ? cubeEdgeId(a, b) : -1;
          n += crossed[i] >= 0;
        }
        auto link = [&](int e, int f, int interiorCorner) {
          const Vec me = cell.midpoint(e), mf = cell.midpoint(f);
          const Vec side = cross(sub(mf, me), sub(cell.corners[std::size_t(interiorCorner)], me));
          if (dot(outward, side) > 0.0) std::swap(e, f);
          assert(next[std::size_t(e)] < 0);
          next[std::size_t(e)] = f;
        };
        if (n == 2) {
          int e[2], m = 0, interiorCorner = -1;
          for (int i = 0; i < 4; ++i) {
            if (crossed[i] >= 0) e[m++] = crossed[i];
            if ((bits >> face[i]) & 1u) interiorCorner = face[i];
          }
          link(e[0], e[1], interiorCorner);
        } else if (n == 4) {
          // Ambiguous face: cut off each interior corner by the segment between its two edges.
          for (int i = 0; i < 4; ++i)
            if ((bits >> face[i]) & 1u) link(crossed[(i + 3) % 4], crossed[i], face[i]);
        }
      }
      std::array<bool, 12> seen{};
      for (int start = 0; start < 12; ++start) {
        if (seen[std::size_t(start)] || next[std::size_t(start)] < 0) continue;
        std::vector<int> loop;
        for (int at = start; !seen[std::size_t(at)]; at = next[std::size_t(at)]) {
          assert(next[std::size_t(at)] >= 0);
          loop.push_back(at);
          seen[std::size_t(at)] = true;
        }
        appendCubeLoop(loop, t.triangles);
      }
    }
    t.offset[256] = std::uint32_t(t.triangles.size());
    return t;
  }();
  return table;
}

const CubeCaseTable& kuhnTetrahedraTable() {
  static const CubeCaseTable table = [] {
    const Cell cell = cubeCell();
    CubeCaseTable t;
    for (unsigned bits = 0; bits < 256; ++bits) {
      t.offset[bits] = std::uint32_t(t.triangles.size());
      for (const auto& tet : mesh::kuhnTetrahedra())
        for (const auto& polygon : tetPolygons(cell, tet, bits, cubeEdgeId)) appendFan(polygon, t.triangles);
    }
    t.offset[256] = std::uint32_t(t.triangles.size());
    return t;
  }();
  return table;
}

} // namespace splinewave::implicit
