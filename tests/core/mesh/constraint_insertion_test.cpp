// SPDX-License-Identifier: AGPL-3.0-or-later
// Constraint polylines (§3.3, Fig. 10) in one-shot insertion on the DEM: every lattice vertex
// within the width is kept, the polyline's vertices are in the mesh with their lossless values,
// and the mesh stays crack-free and within ε.
#include "splinewave/mesh/constraint_insertion.hpp"

#include "mesh_test_support.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace splinewave::mesh {
namespace {

double segmentDistance(double px, double py, double ax, double ay, double bx, double by) {
  const double ux = bx - ax, uy = by - ay;
  const double t = std::clamp(((px - ax) * ux + (py - ay) * uy) / (ux * ux + uy * uy), 0.0, 1.0);
  return std::hypot(ax + t * ux - px, ay + t * uy - py);
}

TEST(MeshConstraintInsertion, DemPathIsDenseAndItsVerticesGoInLosslessly) {
  const grid::Grid& g = test::dem();
  constraint::Polyline path;
  // off-lattice vertices, one exactly on a lattice vertex (200, 100), one on a unit edge (250.5, 150)
  path.coords = {20.3, 30.7, 120.25, 80.5, 200.0, 100.0, 250.5, 150.0, 390.9, 330.1};
  // lossless values as the compressor fills them in: the data at the vertex (bilinear off-lattice)
  for (std::size_t k = 0; k < 5; ++k) {
    const double x = path.coords[2 * k], y = path.coords[2 * k + 1];
    const std::size_t i = std::size_t(x), j = std::size_t(y);
    const double u = x - double(i), t = y - double(j);
    auto f = [&](std::size_t a, std::size_t b) { return g.values[std::min(a, g.dims[0] - 1) + g.dims[0] * std::min(b, g.dims[1] - 1)]; };
    path.values.push_back((1 - t) * ((1 - u) * f(i, j) + u * f(i + 1, j)) + t * ((1 - u) * f(i, j + 1) + u * f(i + 1, j + 1)) + 0.25);
  }
  path.width = 2.5;
  InsertionSettings s;
  s.epsilon = 20.0;
  s.constraints = {path};
  const TerrainMesh m = meshTerrain(g, s);
  test::expectCrackFreeRectangle(m.mesh, g.dims[0], g.dims[1], test::pointParams(m.mesh));
  EXPECT_GT(m.report.forcedSplits, 0u);
  std::set<std::int32_t> vertices(m.vertexSample.begin(), m.vertexSample.end());
  std::size_t near = 0;
  for (std::size_t j = 0; j < g.dims[1]; ++j)
    for (std::size_t i = 0; i < g.dims[0]; ++i) {
      double d = 1e300;
      for (std::size_t k = 0; k + 1 < path.vertexCount(); ++k)
        d = std::min(d, segmentDistance(double(i), double(j), path.coords[2 * k], path.coords[2 * k + 1],
                                        path.coords[2 * k + 2], path.coords[2 * k + 3]));
      if (d > path.width) continue;
      ++near;
      EXPECT_TRUE(vertices.count(std::int32_t(i + g.dims[0] * j))) << i << ", " << j;
    }
  EXPECT_GT(near, 1000u);
  const auto value = findValueProperty(m.mesh);
  for (std::size_t k = 0; k < path.vertexCount(); ++k) {
    bool found = false;
    for (const auto v : m.mesh.vertices()) {
      const auto p = m.mesh.point(v);
      if (std::abs(p[0] - path.coords[2 * k]) < 1e-12 && std::abs(p[1] - path.coords[2 * k + 1]) < 1e-12) {
        EXPECT_EQ(p[2], path.values[k]);
        EXPECT_EQ(m.mesh.property(value, v), path.values[k]);
        found = true;
      }
    }
    EXPECT_TRUE(found) << "polyline vertex " << k;
  }
  // four off-lattice vertices added, the on-lattice one replaced a value
  EXPECT_EQ(std::count(m.vertexSample.begin(), m.vertexSample.end(), -1), 4);
  // samples are lattice points, all vertices near the path: the guarantee still holds (the lattice
  // vertex whose value the polyline replaced is off by its 0.25)
  EXPECT_LE(verticalError(m.mesh, g.values, g.dims[0], g.dims[1]).maxError, 20.0 + 1e-9);
}

TEST(MeshConstraintInsertion, BoxDistanceToAPolyline) {
  constraint::Polyline p;
  p.coords = {0, 0, 10, 0};
  p.values = {0, 0};
  p.width = 1.0;
  EXPECT_TRUE(boxNearPolyline(4, 0.5, 5, 3, p));  // 0.5 away
  EXPECT_TRUE(boxNearPolyline(4, 1.0, 5, 3, p));  // exactly the width
  EXPECT_FALSE(boxNearPolyline(4, 1.5, 5, 3, p));
  EXPECT_TRUE(boxNearPolyline(4, -3, 5, 3, p));   // crossing
  EXPECT_FALSE(boxNearPolyline(11.8, -0.5, 13, 0.5, p)); // beyond the end by 1.8
}

TEST(MeshConstraintInsertion, RejectsVerticesOutsideTheGridAndVolumePolylines) {
  grid::Grid g = grid::Grid::filled({9, 9}, 0.0);
  constraint::Polyline p;
  p.coords = {1, 1, 9.5, 2};
  p.values = {0, 0};
  InsertionSettings s;
  s.constraints = {p};
  EXPECT_THROW(meshTerrain(g, s), InvalidArgument);
  p.rank = 3;
  p.coords = {1, 1, 1, 2, 2, 2};
  s.constraints = {p};
  EXPECT_THROW(meshTerrain(g, s), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
