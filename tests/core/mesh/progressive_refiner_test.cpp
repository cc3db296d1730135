// SPDX-License-Identifier: AGPL-3.0-or-later
// Channel-wise progressive insertion (eq. 9) on the real DEM's compressed stream: every step's
// mesh is crack-free, the tree only grows, and the final mesh is within ε0 of the decoded function.
#include "splinewave/mesh/progressive_refiner.hpp"

#include "mesh_test_support.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/wavelet/grid_function.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace splinewave::mesh {
namespace {

TEST(MeshProgressiveRefiner, DemStreamRefinesChannelByChannelAndNeverShrinks) {
  const grid::Grid& g = test::dem();
  const auto bytes = compress::compressGrid(g, compress::CompressSettings{});
  stream::StreamDecoder decoder;
  ASSERT_TRUE(decoder.feed(bytes));
  ASSERT_TRUE(decoder.complete());
  const int M = decoder.plan().layout.levels;
  ASSERT_EQ(M, 5);
  ProgressiveSettings s;
  s.epsilon0 = 2.0;
  ProgressiveRefiner refiner(decoder.plan(), s);
  std::vector<std::uint8_t> previousKept;
  std::size_t previousTriangles = 0;
  for (int step = 0; step <= M; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    const TerrainMesh& m = refiner.refine(decoder.field(std::size_t(step) + 1), step);
    test::expectCrackFreeRectangle(m.mesh, g.dims[0], g.dims[1], test::pointParams(m.mesh));
    EXPECT_GE(m.mesh.n_faces(), previousTriangles);
    previousTriangles = m.mesh.n_faces();
    const auto& kept = refiner.tree().kept();
    for (std::size_t i = 0; i < previousKept.size(); ++i)
      if (previousKept[i]) {
        ASSERT_TRUE(kept[i]) << "vertex " << i << " was dropped";
      }
    previousKept = kept;
    // every kept vertex lies on the step's lattice (or the last row / column)
    const std::size_t stride = std::size_t(1) << (M - step);
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if (!kept[i]) continue;
      const std::size_t x = i % g.dims[0], y = i / g.dims[0];
      ASSERT_TRUE((x % stride == 0 || x == g.dims[0] - 1) && (y % stride == 0 || y == g.dims[1] - 1));
    }
    EXPECT_NEAR(refiner.threshold(step), 2.0 * std::exp(double(M - step)), 1e-12);
  }
  EXPECT_GT(previousTriangles, 1000u);
  // final step: the guarantee against the decoded function at every sample
  const VerticalError e = verticalError(refiner.mesh().mesh, refiner.values().values, g.dims[0], g.dims[1]);
  EXPECT_LE(e.maxError, 2.0 + 1e-9);
  EXPECT_EQ(e.uncovered, 0u);
}

TEST(MeshProgressiveRefiner, LaterChannelsRefineCellsRejectedEarlier) {
  // a bump that only the finest details carry: invisible to the coarse steps, refined at the end
  grid::Grid g = grid::Grid::filled({65, 65}, 0.0);
  for (std::size_t j = 0; j < 65; ++j)
    for (std::size_t i = 0; i < 65; ++i) {
      const double r2 = std::pow(double(i) - 20.0, 2) + std::pow(double(j) - 41.0, 2);
      g.values[i + 65 * j] = 10.0 * std::exp(-r2 / 2.0);
    }
  const wavelet::GridFunction f(g, 4, 4);
  ProgressiveSettings s;
  s.epsilon0 = 0.05;
  ProgressiveRefiner refiner(65, 65, 4, s);
  std::size_t coarse = 0;
  for (int step = 0; step <= 4; ++step) {
    const TerrainMesh& m = refiner.refine(f.field(step), step);
    if (step == 1) coarse = m.mesh.n_faces();
  }
  EXPECT_GT(refiner.mesh().mesh.n_faces(), 4 * coarse);
  // the finest cells sit at the bump
  const std::int32_t c = refiner.tree().leafAt(20, 41);
  EXPECT_EQ(refiner.tree().nominalSize(c), 1);
  EXPECT_LE(verticalError(refiner.mesh().mesh, g.values, 65, 65).maxError, 0.05 + 1e-6);
}

TEST(MeshProgressiveRefiner, TriangleBudgetHoldsAtEveryStep) {
  const grid::Grid& g = test::dem();
  const wavelet::GridFunction f(g);
  ProgressiveSettings s;
  s.target = ErrorTarget::TriangleBudget;
  s.maxTriangles = 5000;
  ProgressiveRefiner refiner(f.plan(), s);
  for (int step = 0; step <= f.finestLevel(); ++step) {
    const auto& tris = refiner.refineLattice(f.field(step), step);
    EXPECT_LE(tris.size(), 5000u);
    EXPECT_EQ(tris.size(), refiner.tree().triangleCount());
  }
  EXPECT_GT(refiner.triangles().size(), 4500u);
  test::expectCrackFreeRectangle(refiner.mesh().mesh, g.dims[0], g.dims[1], test::pointParams(refiner.mesh().mesh));
}

TEST(MeshProgressiveRefiner, ParametricGobletRefinesWithThreeCoordinateFields) {
  const grid::Grid g = io::readGrid(splinewave::test::sampleDataPath("parametric/goblet.json"));
  std::vector<wavelet::GridFunction> coords;
  for (std::size_t k = 0; k < 3; ++k) {
    grid::Grid c = grid::Grid::filled({100, 100});
    std::copy(g.values.begin() + std::ptrdiff_t(k * 10000), g.values.begin() + std::ptrdiff_t((k + 1) * 10000), c.values.begin());
    coords.emplace_back(c);
  }
  const int M = coords[0].finestLevel();
  ProgressiveSettings s;
  s.target = ErrorTarget::RelativeToRange; // of the bounding-box diagonal for 3 components
  s.epsilon0 = 0.005;
  ProgressiveRefiner refiner(100, 100, M, s, 3);
  std::size_t previous = 0;
  for (int step = 0; step <= M; ++step) {
    const std::vector<wavelet::BSplineField> fields{coords[0].field(step), coords[1].field(step), coords[2].field(step)};
    const TerrainMesh& m = refiner.refine(fields, step);
    EXPECT_GE(m.mesh.n_faces(), previous);
    previous = m.mesh.n_faces();
    const auto params = [&m](OpenMesh::VertexHandle v) {
      const std::int32_t i = m.vertexSample[std::size_t(v.idx())];
      return std::array<double, 2>{double(i % 100), double(i / 100)};
    };
    test::expectCrackFreeRectangle(m.mesh, 100, 100, params);
  }
  // mapped to 3-D: a vertex's point is the goblet's sample, not its (u, v)
  const TerrainMesh& m = refiner.mesh();
  const OpenMesh::VertexHandle v(int(m.mesh.n_vertices() / 2));
  const std::size_t i = std::size_t(m.vertexSample[std::size_t(v.idx())]);
  EXPECT_NEAR(m.mesh.point(v)[0], g.values[i], 1e-9); // the finest function interpolates the samples
  EXPECT_NEAR(m.mesh.point(v)[2], g.values[i + 20000], 1e-9);
  EXPECT_LT(previous, 2u * 99u * 99u);
}

TEST(MeshProgressiveRefiner, RejectsStepsBackwardsAndBadSettings) {
  const grid::Grid g = grid::Grid::filled({17, 17}, 1.0);
  const wavelet::GridFunction f(g, 4, 2);
  ProgressiveRefiner refiner(17, 17, 2, ProgressiveSettings{});
  refiner.refine(f.field(1), 1);
  EXPECT_THROW(refiner.refine(f.field(0), 0), InvalidArgument);
  EXPECT_THROW(refiner.refine(f.field(2), 3), InvalidArgument);
  ProgressiveSettings bad;
  bad.epsilon0 = -1;
  EXPECT_THROW(ProgressiveRefiner(17, 17, 2, bad), InvalidArgument);
  EXPECT_THROW(ProgressiveRefiner(17, 17, 2, ProgressiveSettings{}, 2), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
