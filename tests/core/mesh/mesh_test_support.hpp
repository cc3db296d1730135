// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Topology checks shared by the 2-D point-insertion tests: a crack-free, oriented triangulation
// of the whole N0 × N1 parameter rectangle (OpenMesh's own topology queries).
#include "../test_data.hpp"
#include "splinewave/mesh/tri_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace splinewave::mesh::test {

/// The real DEM (403 × 344 int16 metres), read once.
inline const grid::Grid& dem() {
  static const grid::Grid g = io::readGrid(splinewave::test::sampleDataPath("terrain/jacksboro_fault_dem.tif"));
  return g;
}

/// (x, y) in parameter space of vertex v (the point itself for a height field).
using ParamOf = std::function<std::array<double, 2>(OpenMesh::VertexHandle)>;

inline ParamOf pointParams(const TriMesh& mesh) {
  return [&mesh](OpenMesh::VertexHandle v) {
    const auto& p = mesh.point(v);
    return std::array<double, 2>{p[0], p[1]};
  };
}

/// Checks: every edge interior (two faces) unless it lies on the grid border; every vertex
/// manifold; every boundary vertex on the border; every triangle counter-clockwise in (x, y)
/// (normal z > 0) and their areas summing to (N0 − 1)(N1 − 1).
inline void expectCrackFreeRectangle(const TriMesh& mesh, std::size_t n0, std::size_t n1, const ParamOf& param) {
  const double X = double(n0 - 1), Y = double(n1 - 1);
  auto onBorder = [&](const std::array<double, 2>& p) {
    return std::abs(p[0]) < 1e-12 || std::abs(p[1]) < 1e-12 || std::abs(p[0] - X) < 1e-12 || std::abs(p[1] - Y) < 1e-12;
  };
  std::size_t badEdges = 0, badVertices = 0, nonManifold = 0, badFaces = 0;
  for (const auto e : mesh.edges()) {
    if (!mesh.is_boundary(e)) continue;
    const auto h = mesh.halfedge_handle(e, 0);
    const auto a = param(mesh.from_vertex_handle(h)), b = param(mesh.to_vertex_handle(h));
    const bool sameLine = (std::abs(a[0] - b[0]) < 1e-12 && (std::abs(a[0]) < 1e-12 || std::abs(a[0] - X) < 1e-12)) ||
                          (std::abs(a[1] - b[1]) < 1e-12 && (std::abs(a[1]) < 1e-12 || std::abs(a[1] - Y) < 1e-12));
    if (!sameLine) ++badEdges;
  }
  for (const auto v : mesh.vertices()) {
    if (!mesh.is_manifold(v)) ++nonManifold;
    if (mesh.is_boundary(v) && !onBorder(param(v))) ++badVertices;
  }
  double area = 0.0;
  for (const auto f : mesh.faces()) {
    std::array<double, 2> p[3];
    int k = 0;
    for (const auto v : mesh.fv_range(f)) p[k++] = param(v);
    const double a = 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]));
    if (!(a > 0)) ++badFaces;
    area += a;
  }
  EXPECT_EQ(badEdges, 0u) << "boundary edges inside the domain (cracks or T-junctions)";
  EXPECT_EQ(nonManifold, 0u);
  EXPECT_EQ(badVertices, 0u) << "boundary vertices off the grid border";
  EXPECT_EQ(badFaces, 0u) << "triangles not counter-clockwise seen from +z";
  EXPECT_NEAR(area, X * Y, 1e-6 * X * Y);
}

/// Checks that \p b is \p a: the same points, each face the same vertex loop, and the same
/// connectivity as OpenMesh sees it (boundary flags, valences, each vertex's outgoing half-edge a
/// boundary one on the border, every half-edge's next and prev consistent).
inline void expectSameMeshes(const TriMesh& a, const TriMesh& b) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_edges(), b.n_edges());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  std::size_t badVertices = 0, badFaces = 0, badLinks = 0;
  for (const auto v : a.vertices()) {
    const auto w = b.vertex_handle(std::size_t(v.idx()));
    if (a.point(v) != b.point(w) || a.is_boundary(v) != b.is_boundary(w) || a.valence(v) != b.valence(w) ||
        (b.is_boundary(w) && !b.is_boundary(b.halfedge_handle(w))))
      ++badVertices;
  }
  for (const auto f : a.faces()) {
    std::vector<int> x, y;
    for (const auto v : a.fv_range(f)) x.push_back(v.idx());
    for (const auto v : b.fv_range(b.face_handle(std::size_t(f.idx())))) y.push_back(v.idx());
    const auto first = std::find(y.begin(), y.end(), x.front());
    if (first == y.end()) {
      ++badFaces;
      continue;
    }
    std::rotate(y.begin(), first, y.end());
    if (x != y) ++badFaces;
  }
  for (const auto h : b.halfedges())
    if (b.to_vertex_handle(h) != b.from_vertex_handle(b.next_halfedge_handle(h)) ||
        b.prev_halfedge_handle(b.next_halfedge_handle(h)) != h)
      ++badLinks;
  EXPECT_EQ(badVertices, 0u);
  EXPECT_EQ(badFaces, 0u);
  EXPECT_EQ(badLinks, 0u);
}

} // namespace splinewave::mesh::test
