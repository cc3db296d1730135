// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §4.2 (Fig. 14, "the leaves of the tree ... can be triangulated"): a crack-free
// triangulation of quadtree leaves with the finer neighbours' corners as polygon vertices.
#include "splinewave/mesh/quadtree_triangulation.hpp"

#include "lattice_error.hpp"
#include "splinewave/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace splinewave::mesh {
namespace {

struct P {
  std::int32_t x, y;
};

std::int64_t cross(P o, P a, P b) {
  return std::int64_t(a.x - o.x) * (b.y - o.y) - std::int64_t(a.y - o.y) * (b.x - o.x);
}

// Ear clipping of a convex polygon (CCW) whose sides carry collinear vertices.
void clipEars(std::vector<P>& poly, std::int32_t n0, std::int32_t cell, std::vector<LatticeTriangle>& out) {
  auto idx = [&](P p) { return p.x + n0 * p.y; };
  while (poly.size() > 3) {
    const std::size_t n = poly.size();
    std::size_t best = n;
    std::int64_t bestLen = std::numeric_limits<std::int64_t>::max();
    for (std::size_t i = 0; i < n; ++i) {
      const P a = poly[(i + n - 1) % n], b = poly[i], c = poly[(i + 1) % n];
      if (cross(a, b, c) <= 0) continue; // not a true corner
      const std::int64_t dx = c.x - a.x, dy = c.y - a.y, len = dx * dx + dy * dy;
      if (len >= bestLen) continue;
      // the remainder must keep a vertex off the chord a–c
      bool degenerate = true;
      for (std::size_t k = 2; k + 1 < n && degenerate; ++k)
        if (cross(a, c, poly[(i + k) % n]) != 0) degenerate = false;
      if (degenerate) continue;
      best = i;
      bestLen = len;
    }
    const std::size_t i = best;
    const P a = poly[(i + n - 1) % n], b = poly[i], c = poly[(i + 1) % n];
    out.push_back({{idx(a), idx(b), idx(c)}, cell});
    poly.erase(poly.begin() + std::ptrdiff_t(i));
  }
  out.push_back({{idx(poly[0]), idx(poly[1]), idx(poly[2])}, cell});
}

} // namespace

void triangulateLeaf(const Quadtree& tree, std::int32_t c, const LatticeValues* values, std::int32_t stride,
                     std::vector<LatticeTriangle>& out) {
  const std::int32_t n0 = std::int32_t(tree.n0());
  const std::vector<std::uint8_t>& kept = tree.kept();
  auto isKept = [&](std::int32_t x, std::int32_t y) { return kept[std::size_t(x) + std::size_t(n0) * std::size_t(y)] != 0; };
  thread_local std::vector<P> poly;
  const QuadCell& q = tree.cell(c);
  poly.clear();
  poly.push_back({q.x0, q.y0});
  for (std::int32_t x = q.x0 + 1; x < q.x1; ++x)
    if (isKept(x, q.y0)) poly.push_back({x, q.y0});
  poly.push_back({q.x1, q.y0});
  for (std::int32_t y = q.y0 + 1; y < q.y1; ++y)
    if (isKept(q.x1, y)) poly.push_back({q.x1, y});
  poly.push_back({q.x1, q.y1});
  for (std::int32_t x = q.x1 - 1; x > q.x0; --x)
    if (isKept(x, q.y1)) poly.push_back({x, q.y1});
  poly.push_back({q.x0, q.y1});
  for (std::int32_t y = q.y1 - 1; y > q.y0; --y)
    if (isKept(q.x0, y)) poly.push_back({q.x0, y});
  if (poly.size() > 4) {
    clipEars(poly, n0, c, out);
    return;
  }
  const std::int32_t i00 = q.x0 + n0 * q.y0, i10 = q.x1 + n0 * q.y0;
  const std::int32_t i01 = q.x0 + n0 * q.y1, i11 = q.x1 + n0 * q.y1;
  bool mainDiagonal = true;
  if (values) {
    if (q.x1 - q.x0 > stride && q.y1 - q.y0 > stride) { // available samples inside
      const detail::ErrorModel model{values, std::vector<double>(values->components, 1.0), stride};
      detail::cellSampleError(tree, c, model, &mainDiagonal);
    } else {
      double dMain = 0, dAnti = 0;
      for (std::size_t k = 0; k < values->components; ++k) {
        dMain = std::max(dMain, std::abs(values->atIndex(k, std::size_t(i11)) - values->atIndex(k, std::size_t(i00))));
        dAnti = std::max(dAnti, std::abs(values->atIndex(k, std::size_t(i01)) - values->atIndex(k, std::size_t(i10))));
      }
      mainDiagonal = dMain <= dAnti;
    }
  }
  if (mainDiagonal) {
    out.push_back({{i00, i10, i11}, c});
    out.push_back({{i00, i11, i01}, c});
  } else {
    out.push_back({{i00, i10, i01}, c});
    out.push_back({{i10, i11, i01}, c});
  }
}

void triangulateLeaves(const Quadtree& tree, const LatticeValues* values, std::int32_t stride,
                       std::vector<LatticeTriangle>& out) {
  out.reserve(out.size() + tree.triangleCount());
  const auto& cells = tree.cells();
  for (std::size_t ci = 0; ci < cells.size(); ++ci)
    if (cells[ci].isLeaf()) triangulateLeaf(tree, std::int32_t(ci), values, stride, out);
}

std::vector<LatticeTriangle> triangulateLeaves(const Quadtree& tree, const LatticeValues* values, std::int32_t stride) {
  std::vector<LatticeTriangle> out;
  triangulateLeaves(tree, values, stride, out);
  return out;
}

namespace {

/// The faces of \p triangles over mesh vertices \p vertexOf (per sample), their connectivity
/// written from the half-edge twins: one OpenMesh edge per twin pair or border half-edge, each
/// face's loop, and the border loop (the border half-edge into a vertex continues with the one
/// out of it; a vertex's outgoing half-edge is its border one, as OpenMesh keeps it).
void addFacesByTwins(TriMesh& mesh, const std::vector<LatticeTriangle>& triangles, const std::vector<std::int32_t>& twins,
                     const std::vector<std::int32_t>& vertexOf) {
  if (twins.size() != 3 * triangles.size()) throw InvalidArgument("latticeMesh: twins must have 3 entries per triangle");
  using HH = OpenMesh::HalfedgeHandle;
  using VH = OpenMesh::VertexHandle;
  const std::size_t nh = twins.size();
  const auto vertex = [&](std::size_t e) { return vertexOf[std::size_t(triangles[e / 3].v[e % 3])]; };
  const auto nextOf = [](std::size_t e) { return e % 3 == 2 ? e - 2 : e + 1; };
  std::vector<std::int32_t> heOf(nh, -1);
  for (std::size_t e = 0; e < nh; ++e) {
    const std::int32_t f = twins[e];
    if (f >= 0 && std::size_t(f) < e) continue; // made with its twin
    if (f >= 0 && (std::size_t(f) >= nh || std::size_t(twins[std::size_t(f)]) != e))
      throw InvalidArgument("latticeMesh: twins are not symmetric at half-edge " + std::to_string(e));
    const HH h = mesh.new_edge(VH(vertex(e)), VH(vertex(nextOf(e))));
    heOf[e] = h.idx();
    if (f >= 0) heOf[std::size_t(f)] = h.idx() ^ 1; // OpenMesh's opposite half-edge
  }
  std::vector<std::int32_t> borderOut(mesh.n_vertices(), -1);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const OpenMesh::FaceHandle fh = mesh.new_face();
    mesh.set_halfedge_handle(fh, HH(heOf[3 * t]));
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t e = 3 * t + k;
      const HH h(heOf[e]);
      mesh.set_face_handle(h, fh);
      mesh.set_next_halfedge_handle(h, HH(heOf[nextOf(e)]));
      mesh.set_halfedge_handle(VH(vertex(e)), h);
      if (twins[e] < 0) borderOut[std::size_t(vertex(nextOf(e)))] = heOf[e] ^ 1; // runs v[k + 1] → v[k]
    }
  }
  for (std::size_t e = 0; e < nh; ++e) {
    if (twins[e] >= 0) continue;
    const std::int32_t b = heOf[e] ^ 1, onward = borderOut[std::size_t(vertex(e))];
    if (onward < 0) throw InvalidArgument("latticeMesh: the border is not one loop");
    mesh.set_next_halfedge_handle(HH(b), HH(onward));
    mesh.set_halfedge_handle(VH(vertex(nextOf(e))), HH(b));
  }
}

} // namespace

TriMesh latticeMesh(const std::vector<LatticeTriangle>& triangles, const LatticeValues& values,
                    LatticeEmbedding embedding, std::vector<std::int32_t>* sampleOfVertex,
                    const std::vector<std::array<double, 3>>& extraPoints, const std::vector<std::int32_t>* twins) {
  TriMesh mesh;
  latticeMesh(mesh, triangles, values, embedding, sampleOfVertex, extraPoints, twins);
  return mesh;
}

void latticeMesh(TriMesh& mesh, const std::vector<LatticeTriangle>& triangles, const LatticeValues& values,
                 LatticeEmbedding embedding, std::vector<std::int32_t>* sampleOfVertex,
                 const std::vector<std::array<double, 3>>& extraPoints, const std::vector<std::int32_t>* twins) {
  if (mesh.n_vertices() != 0 || mesh.n_faces() != 0) throw InvalidArgument("latticeMesh: the mesh to fill must be empty");
  if (embedding == LatticeEmbedding::Components3 && values.components < 3)
    throw InvalidArgument("latticeMesh: Components3 needs 3 components, values has " +
                          std::to_string(values.components));
  if (embedding == LatticeEmbedding::Components3 && !extraPoints.empty())
    throw InvalidArgument("latticeMesh: extraPoints are for the HeightField embedding only");
  const std::size_t lattice = values.n0 * values.n1, count = lattice + extraPoints.size();
  std::vector<std::int32_t> vertexOf(count, -1);
  for (const LatticeTriangle& t : triangles)
    for (std::int32_t v : t.v) vertexOf[std::size_t(v)] = 0;
  const auto value = valueProperty(mesh);
  std::size_t nv = 0;
  for (std::int32_t v : vertexOf) nv += v == 0 ? 1 : 0;
  mesh.reserve(nv, nv + triangles.size(), triangles.size());
  if (sampleOfVertex) {
    sampleOfVertex->clear();
    sampleOfVertex->reserve(nv);
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (vertexOf[i] < 0) continue;
    TriMesh::Point p;
    double f;
    if (i >= lattice) {
      const auto& e = extraPoints[i - lattice];
      f = e[2];
      p = TriMesh::Point(e[0], e[1], f);
    } else if (embedding == LatticeEmbedding::HeightField) {
      f = values.atIndex(0, i);
      p = TriMesh::Point(double(i % values.n0), double(i / values.n0), f);
    } else {
      p = TriMesh::Point(values.atIndex(0, i), values.atIndex(1, i), values.atIndex(2, i));
      f = p[2];
    }
    const OpenMesh::VertexHandle h = mesh.add_vertex(p);
    mesh.property(value, h) = f;
    vertexOf[i] = h.idx();
    if (sampleOfVertex) sampleOfVertex->push_back(std::int32_t(i));
  }
  if (twins) {
    addFacesByTwins(mesh, triangles, *twins, vertexOf);
    return;
  }
  for (const LatticeTriangle& t : triangles)
    addTriangle(mesh, OpenMesh::VertexHandle(vertexOf[std::size_t(t.v[0])]),
                OpenMesh::VertexHandle(vertexOf[std::size_t(t.v[1])]), OpenMesh::VertexHandle(vertexOf[std::size_t(t.v[2])]));
}

std::vector<std::int32_t> latticeTwins(const std::vector<LatticeTriangle>& triangles, std::size_t vertexCount) {
  const std::size_t nh = 3 * triangles.size();
  std::vector<std::int32_t> to(nh), first(vertexCount + 1, 0);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      to[3 * t + k] = triangles[t].v[k == 2 ? 0 : k + 1];
      ++first[std::size_t(triangles[t].v[k]) + 1];
    }
  // The outgoing half-edges of every vertex, grouped (counting sort by origin).
  for (std::size_t v = 0; v < vertexCount; ++v) first[v + 1] += first[v];
  std::vector<std::int32_t> out(nh), fill(first.begin(), first.end() - 1);
  for (std::size_t e = 0; e < nh; ++e) out[std::size_t(fill[std::size_t(triangles[e / 3].v[e % 3])]++)] = std::int32_t(e);
  std::vector<std::int32_t> twins(nh, -1);
  for (std::size_t a = 0; a < vertexCount; ++a)
    for (std::int32_t i = first[a]; i < first[a + 1]; ++i) {
      const std::size_t e = std::size_t(out[std::size_t(i)]);
      const std::int32_t b = to[e];
      for (std::int32_t k = i + 1; k < first[a + 1]; ++k) // a → b once only
        if (to[std::size_t(out[std::size_t(k)])] == b) return {};
      for (std::int32_t k = first[std::size_t(b)]; k < first[std::size_t(b) + 1]; ++k) {
        const std::int32_t f = out[std::size_t(k)];
        if (to[std::size_t(f)] == std::int32_t(a)) {
          twins[e] = f;
          break;
        }
      }
    }
  return twins;
}

} // namespace splinewave::mesh
