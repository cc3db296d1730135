// SPDX-License-Identifier: AGPL-3.0-or-later
// The vertex-removal pass on the DEM: fewer triangles, still crack-free, oriented and ≤ ε.
#include "splinewave/mesh/guaranteed_simplification.hpp"

#include "mesh_test_support.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_error.hpp"

#include <gtest/gtest.h>

namespace splinewave::mesh {
namespace {

TEST(MeshGuaranteedSimplification, DemMeshLosesVerticesButKeepsTheGuarantee) {
  const grid::Grid& g = test::dem();
  for (double eps : {2.0, 10.0}) {
    SCOPED_TRACE("eps " + std::to_string(eps));
    InsertionSettings s;
    s.epsilon = eps;
    const TerrainMesh plain = meshTerrain(g, s);
    s.simplify = true;
    const TerrainMesh m = meshTerrain(g, s);
    EXPECT_GT(m.report.removedVertices, 0u);
    EXPECT_LT(m.mesh.n_faces(), plain.mesh.n_faces() * 95 / 100);
    test::expectCrackFreeRectangle(m.mesh, g.dims[0], g.dims[1], test::pointParams(m.mesh));
    const VerticalError e = verticalError(m.mesh, g.values, g.dims[0], g.dims[1]);
    EXPECT_EQ(e.uncovered, 0u);
    EXPECT_LE(e.maxError, eps + 1e-9);
    ASSERT_EQ(m.vertexSample.size(), m.mesh.n_vertices());
    for (const auto v : m.mesh.vertices()) {
      const auto p = m.mesh.point(v);
      const std::int32_t i = m.vertexSample[std::size_t(v.idx())];
      ASSERT_EQ(i, std::int32_t(p[0]) + std::int32_t(g.dims[0]) * std::int32_t(p[1]));
    }
  }
}

TEST(MeshGuaranteedSimplification, PlaneCollapsesToTheBorderAndConstraintsStay) {
  grid::Grid g = grid::Grid::filled({17, 17}, 0.0);
  for (std::size_t j = 0; j < 17; ++j)
    for (std::size_t i = 0; i < 17; ++i) g.values[i + 17 * j] = 0.5 * double(i) + 0.25 * double(j);
  constraint::Polyline p;
  p.coords = {8.0, 8.0};
  p.values = {0.5 * 8 + 0.25 * 8};
  p.width = 0.0;
  InsertionSettings s;
  s.epsilon = 1e-9; // a plane: exact (up to rounding) at any vertex count
  s.constraints = {p};
  s.simplify = true;
  const TerrainMesh m = meshTerrain(g, s);
  // every interior vertex (of the refinement forced around (8, 8)) goes but the constraint vertex
  EXPECT_GT(m.report.removedVertices, 0u);
  std::size_t border = 0, centre = 0;
  for (const auto v : m.mesh.vertices()) {
    border += m.mesh.is_boundary(v) ? 1 : 0;
    const auto q = m.mesh.point(v);
    centre += q[0] == 8.0 && q[1] == 8.0 ? 1 : 0;
  }
  EXPECT_EQ(centre, 1u);
  EXPECT_EQ(m.mesh.n_vertices(), border + 1);
  EXPECT_LE(verticalError(m.mesh, g.values, 17, 17).maxError, 1e-9);
  test::expectCrackFreeRectangle(m.mesh, 17, 17, test::pointParams(m.mesh));
}

} // namespace
} // namespace splinewave::mesh
