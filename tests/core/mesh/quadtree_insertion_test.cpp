// SPDX-License-Identifier: AGPL-3.0-or-later
// One-shot 2-D point insertion on the real DEM: crack-free, oriented, and within ε of every
// sample (the guarantee), measured independently by verticalError.
#include "splinewave/mesh/quadtree_insertion.hpp"

#include "mesh_test_support.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/wavelet/grid_function.hpp"

#include <gtest/gtest.h>

namespace splinewave::mesh {
namespace {

TEST(MeshQuadtreeInsertion, DemMeshesAreCrackFreeAndWithinEpsilonOfEverySample) {
  const grid::Grid& g = test::dem();
  const std::size_t n0 = g.dims[0], n1 = g.dims[1];
  std::size_t previous = std::size_t(-1);
  for (double eps : {1.0, 2.0, 5.0, 20.0}) {
    for (SplitTest split : {SplitTest::AllSamples, SplitTest::NextLevelVertices}) {
      InsertionSettings s;
      s.epsilon = eps;
      s.splitTest = split;
      const TerrainMesh m = meshTerrain(g, s);
      SCOPED_TRACE("eps " + std::to_string(eps) + (split == SplitTest::AllSamples ? " all samples" : " paper test"));
      test::expectCrackFreeRectangle(m.mesh, n0, n1, test::pointParams(m.mesh));
      const VerticalError e = verticalError(m.mesh, g.values, n0, n1);
      EXPECT_EQ(e.uncovered, 0u);
      EXPECT_LE(e.maxError, eps + 1e-9);
      EXPECT_LT(m.mesh.n_faces(), 275772u);
      EXPECT_EQ(m.mesh.n_faces(), m.tree.triangleCount());
      if (split == SplitTest::AllSamples) {
        EXPECT_LT(m.mesh.n_faces(), previous); // coarser with a larger ε
        previous = m.mesh.n_faces();
      }
    }
  }
}

TEST(MeshQuadtreeInsertion, PaperTestAloneDoesNotGuaranteeTheError) {
  // the reason for the repair pass: the midpoint test of §4.2 misses samples between midpoints
  const grid::Grid& g = test::dem();
  InsertionSettings s;
  s.epsilon = 5.0;
  s.splitTest = SplitTest::NextLevelVertices;
  s.guarantee = false;
  const TerrainMesh m = meshTerrain(g, s);
  EXPECT_GT(verticalError(m.mesh, g.values, g.dims[0], g.dims[1]).maxError, 5.0 + 1e-6);
  s.guarantee = true;
  const TerrainMesh r = meshTerrain(g, s);
  EXPECT_GT(r.report.repairSplits, 0u);
  EXPECT_LE(verticalError(r.mesh, g.values, g.dims[0], g.dims[1]).maxError, 5.0 + 1e-9);
}

TEST(MeshQuadtreeInsertion, OneShotOnTheCompleteFunctionMatchesItsSamples) {
  const grid::Grid& g = test::dem();
  const wavelet::GridFunction f(g);
  InsertionSettings s;
  s.epsilon = 2.0;
  const TerrainMesh m = meshTerrain(f.finest(), g.dims[0], g.dims[1], s);
  // the finest function interpolates the samples, so the mesh is within ε of them (+ rounding)
  EXPECT_LE(verticalError(m.mesh, g.values, g.dims[0], g.dims[1]).maxError, 2.0 + 1e-6);
  test::expectCrackFreeRectangle(m.mesh, g.dims[0], g.dims[1], test::pointParams(m.mesh));
}

TEST(MeshQuadtreeInsertion, RelativeEpsilonIsAFractionOfTheRange) {
  const grid::Grid& g = test::dem();
  InsertionSettings s;
  s.target = ErrorTarget::RelativeToRange;
  s.epsilon = 0.01;
  const TerrainMesh m = meshTerrain(g, s);
  const auto [lo, hi] = g.valueRange();
  EXPECT_DOUBLE_EQ(m.epsilon, 0.01 * (hi - lo));
  EXPECT_LE(verticalError(m.mesh, g.values, g.dims[0], g.dims[1]).maxError, m.epsilon + 1e-9);
}

TEST(MeshQuadtreeInsertion, TriangleBudgetIsMetAndRefinesWorstFirst) {
  const grid::Grid& g = test::dem();
  double previousError = 1e300;
  for (std::size_t budget : {2000u, 10000u, 50000u}) {
    InsertionSettings s;
    s.target = ErrorTarget::TriangleBudget;
    s.maxTriangles = budget;
    const TerrainMesh m = meshTerrain(g, s);
    EXPECT_LE(m.mesh.n_faces(), budget);
    EXPECT_GT(m.mesh.n_faces(), budget * 9 / 10);
    const double e = verticalError(m.mesh, g.values, g.dims[0], g.dims[1]).maxError;
    EXPECT_LT(e, previousError);
    previousError = e;
  }
}

TEST(MeshQuadtreeInsertion, NoDataVerticesAreFlaggedAndMeshed) {
  grid::Grid g = grid::Grid::filled({33, 17}, 0.0);
  g.noData.assign(g.size(), 0);
  for (std::size_t j = 0; j < 17; ++j)
    for (std::size_t i = 0; i < 33; ++i) {
      g.values[i + 33 * j] = std::sin(0.3 * double(i)) * 10.0 + double(j);
      if (i < 8) g.noData[i + 33 * j] = 1;
    }
  InsertionSettings s;
  s.epsilon = 0.5;
  const TerrainMesh m = meshTerrain(g, s);
  test::expectCrackFreeRectangle(m.mesh, 33, 17, test::pointParams(m.mesh));
  ASSERT_EQ(m.vertexNoData.size(), m.mesh.n_vertices());
  std::size_t flagged = 0;
  for (std::size_t v = 0; v < m.vertexNoData.size(); ++v) {
    const auto p = m.mesh.point(OpenMesh::VertexHandle(int(v)));
    EXPECT_EQ(m.vertexNoData[v] != 0, p[0] < 8.0);
    flagged += m.vertexNoData[v];
  }
  EXPECT_GT(flagged, 0u);
  const auto faces = noDataFaces(m.mesh, m.vertexNoData);
  std::size_t dropped = 0;
  for (const auto f : m.mesh.faces()) {
    bool all = true;
    for (const auto v : m.mesh.fv_range(f)) all = all && m.mesh.point(v)[0] < 8.0;
    EXPECT_EQ(faces[std::size_t(f.idx())] != 0, all);
    dropped += faces[std::size_t(f.idx())];
  }
  EXPECT_GT(dropped, 0u);
}

TEST(MeshQuadtreeInsertion, RejectsBadSettings) {
  grid::Grid g = grid::Grid::filled({5, 5}, 1.0);
  InsertionSettings s;
  s.epsilon = -1.0;
  EXPECT_THROW(meshTerrain(g, s), InvalidArgument);
  s.epsilon = 1.0;
  s.levels = 31;
  EXPECT_THROW(meshTerrain(g, s), InvalidArgument);
  s.levels = -1;
  s.target = ErrorTarget::TriangleBudget;
  s.maxTriangles = 1;
  EXPECT_THROW(meshTerrain(g, s), InvalidArgument);
  EXPECT_THROW(meshTerrain(grid::Grid::filled({5, 5, 5}, 1.0), InsertionSettings{}), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
