// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/error.hpp"
#include "splinewave/mesh/tet_mesh_error.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace splinewave::mesh {
namespace {

TEST(MeshTetMeshError, LinearFunctionOnTheFullLatticeHasZeroError) {
  const std::vector<std::size_t> dims = {5, 4, 3};
  std::vector<double> v;
  for (std::size_t z = 0; z < 3; ++z)
    for (std::size_t y = 0; y < 4; ++y)
      for (std::size_t x = 0; x < 5; ++x) v.push_back(2.0 * x - y + 0.5 * z);
  const VolumeError e = volumeError(uniformGridTetMesh(dims, v), v, dims);
  EXPECT_EQ(e.covered, v.size());
  EXPECT_EQ(e.uncovered, 0u);
  EXPECT_LT(e.maxError, 1e-12);
}

TEST(MeshTetMeshError, CoarseTetsOverAQuadraticGiveTheAnalyticError) {
  // One cube [0,2]³ as 6 Kuhn tetrahedra with corner values of f = x²; the linear interpolant of
  // x² along x between 0 and 2 is 2x, so the error at x = 1 is |2 − 1| = 1, at x = 0, 2 it is 0.
  TetMesh m;
  const auto& kuhn = kuhnTetrahedra();
  for (int c = 0; c < 8; ++c) {
    const double x = 2.0 * (c & 1), y = 2.0 * ((c >> 1) & 1), z = 2.0 * ((c >> 2) & 1);
    m.points.push_back({x, y, z});
    m.values.push_back(x * x);
  }
  for (const auto& t : kuhn) m.tets.push_back({std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2]), std::uint32_t(t[3])});
  ASSERT_GT(totalVolume(m), 0.0);
  std::vector<double> s;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) s.push_back(double(x * x));
  const VolumeError e = volumeError(m, s, {3, 3, 3});
  EXPECT_EQ(e.covered, 27u);
  EXPECT_NEAR(e.maxError, 1.0, 1e-12);
  EXPECT_NEAR(e.rmsError, std::sqrt(9.0 / 27.0), 1e-12); // the 9 samples with x = 1 err by 1
}

TEST(MeshTetMeshError, SamplesOutsideAreCountedAsUncovered) {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.values = {0, 0, 0, 0};
  m.tets = {{0, 1, 2, 3}};
  const std::vector<double> s(8, 0.0);
  const VolumeError e = volumeError(m, s, {2, 2, 2});
  EXPECT_EQ(e.covered, 4u);
  EXPECT_EQ(e.uncovered, 4u);
  EXPECT_THROW(volumeError(m, s, {2, 2}), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
