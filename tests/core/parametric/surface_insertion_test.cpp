// SPDX-License-Identifier: AGPL-3.0-or-later
// Parametric point insertion (§4.3) on the sample goblet: the paper's Fig. 17 sequence, the OR of
// the label fields, crack-free parameter-space triangulation and the per-coordinate guarantee.
#include "splinewave/parametric/surface_insertion.hpp"

#include "../mesh/mesh_test_support.hpp"
#include "splinewave/error.hpp"
#include "splinewave/wavelet/grid_function.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace splinewave::parametric {
namespace {

const grid::Grid& goblet() {
  static const grid::Grid g = io::readGrid(splinewave::test::sampleDataPath("parametric/goblet.json"));
  return g;
}

mesh::test::ParamOf parameterOf(const SurfaceMesh& s, std::size_t nu) {
  return [&s, nu](OpenMesh::VertexHandle v) {
    const std::int32_t i = s.vertexSample[std::size_t(v.idx())];
    return std::array<double, 2>{double(std::size_t(i) % nu), double(std::size_t(i) / nu)};
  };
}

TEST(ParametricSurfaceInsertion, GobletFig17SequenceThinsMonotonicallyWithinEpsilon) {
  const grid::Grid& g = goblet();
  ASSERT_EQ(g.dims, (std::vector<std::size_t>{100, 100, 3}));
  double previous = 1.01;
  std::printf("| ε0 (× bbox diagonal) | ε | triangles | fraction of full grid | max 3-D error | max error / diagonal |\n"
              "|---:|---:|---:|---:|---:|---:|\n");
  for (double eps0 : {0.0, 0.005, 0.01, 0.02}) {
    SurfaceInsertionSettings s;
    s.epsilon0 = eps0;
    const SurfaceMesh m = insertSurfacePoints(g, s);
    const double fraction = double(m.mesh.n_faces()) / double(m.fullGridTriangles);
    std::printf("| %g | %.4g | %zu | %.3f | %.4g | %.4g |\n", eps0, m.epsilon, m.mesh.n_faces(), fraction, m.maxError,
                m.maxError / m.diagonal);
    EXPECT_LT(fraction, previous) << "ε0 " << eps0;
    previous = fraction;
    EXPECT_LE(m.maxError, std::sqrt(3.0) * m.epsilon + 1e-12);
    mesh::test::expectCrackFreeRectangle(m.mesh, 100, 100, parameterOf(m, 100));
    // the Boolean OR: every vertex any coordinate labelled is kept
    for (std::size_t i = 0; i < 100 * 100; ++i)
      if (m.labels[0][i] || m.labels[1][i] || m.labels[2][i]) {
        ASSERT_TRUE(m.tree.kept()[i]);
      }
  }
  EXPECT_LT(previous, 0.5);
}

TEST(ParametricSurfaceInsertion, OrCombinesLabelsThatDifferPerCoordinate) {
  const grid::Grid& g = goblet();
  SurfaceInsertionSettings s;
  s.epsilon0 = 0.01;
  const SurfaceMesh m = insertSurfacePoints(g, s);
  std::size_t onlyOne = 0, any = 0;
  for (std::size_t i = 0; i < 100 * 100; ++i) {
    const int c = m.labels[0][i] + m.labels[1][i] + m.labels[2][i];
    onlyOne += c == 1;
    any += c > 0;
  }
  EXPECT_GT(onlyOne, 0u); // the coordinates disagree, so the OR matters
  for (std::size_t k = 0; k < 3; ++k) {
    std::size_t count = 0;
    for (auto l : m.labels[k]) count += l;
    EXPECT_LT(count, any);
  }
}

TEST(ParametricSurfaceInsertion, ReconstructedCoordinateFieldsGiveTheSameGuarantee) {
  const grid::Grid& g = goblet();
  std::vector<wavelet::BSplineField> fields;
  for (std::size_t k = 0; k < 3; ++k) {
    grid::Grid c = grid::Grid::filled({100, 100});
    std::copy(g.values.begin() + std::ptrdiff_t(k * 10000), g.values.begin() + std::ptrdiff_t((k + 1) * 10000), c.values.begin());
    fields.push_back(wavelet::GridFunction(c).finest());
  }
  SurfaceInsertionSettings s;
  s.epsilon0 = 0.005;
  const SurfaceMesh m = insertSurfacePoints(fields, 100, 100, s);
  const SurfaceMesh direct = insertSurfacePoints(g, s);
  EXPECT_LE(m.maxError, std::sqrt(3.0) * m.epsilon + 1e-9);
  // the finest functions interpolate the samples: nearly the same mesh as on the samples
  EXPECT_NEAR(double(m.mesh.n_faces()), double(direct.mesh.n_faces()), 0.02 * double(direct.mesh.n_faces()));
}

TEST(ParametricSurfaceInsertion, RejectsGridsThatAreNotThreeCoordinateGrids) {
  EXPECT_THROW(insertSurfacePoints(grid::Grid::filled({10, 10}), SurfaceInsertionSettings{}), InvalidArgument);
  EXPECT_THROW(insertSurfacePoints(grid::Grid::filled({10, 10, 2}), SurfaceInsertionSettings{}), InvalidArgument);
  SurfaceInsertionSettings bad;
  bad.epsilon0 = -1;
  EXPECT_THROW(insertSurfacePoints(grid::Grid::filled({10, 10, 3}), bad), InvalidArgument);
}

} // namespace
} // namespace splinewave::parametric
