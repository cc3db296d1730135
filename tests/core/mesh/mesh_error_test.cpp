// SPDX-License-Identifier: AGPL-3.0-or-later
// The true vertical error against analytic references.
#include "splinewave/mesh/mesh_error.hpp"

#include "splinewave/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace splinewave::mesh {
namespace {

// Two triangles over [0, 4]² with corner heights of the plane z = x + 2y.
TriMesh twoTriangles() {
  TriMesh m;
  auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({4, 0, 4}), c = m.add_vertex({4, 4, 12}), d = m.add_vertex({0, 4, 8});
  m.add_face(a, b, c);
  m.add_face(a, c, d);
  return m;
}

TEST(MeshMeshError, PlaneMeshAgainstAParaboloidGivesTheAnalyticErrors) {
  const std::size_t n = 5;
  std::vector<double> s(n * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) s[i + n * j] = double(i) + 2.0 * double(j) + 0.1 * double(i * i + j * j);
  const VerticalError e = verticalError(twoTriangles(), s, n, n);
  // error at (i, j) is 0.1 (i² + j²) (the plane is exact on the mesh); max at (4, 4) = 3.2
  EXPECT_EQ(e.covered, 25u);
  EXPECT_EQ(e.uncovered, 0u);
  EXPECT_NEAR(e.maxError, 3.2, 1e-12);
  EXPECT_EQ(e.worstSample, 24u);
  double sum = 0;
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) sum += std::pow(0.1 * double(i * i + j * j), 2);
  EXPECT_NEAR(e.rmsError, std::sqrt(sum / 25.0), 1e-12);
}

TEST(MeshMeshError, LatticeTrianglesAtOtherHeightsGiveTheMeshsMaxError) {
  // The same two triangles on the 5 × 5 lattice (corners 0, 4, 24, 20), their vertex heights
  // from the plane, measured against the paraboloid: the max error of the mesh, 3.2 at (4, 4).
  const std::size_t n = 5;
  std::vector<double> plane(n * n), s(n * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      plane[i + n * j] = double(i) + 2.0 * double(j);
      s[i + n * j] = plane[i + n * j] + 0.1 * double(i * i + j * j);
    }
  const std::vector<LatticeTriangle> tris{{{0, 4, 24}, 0}, {{0, 24, 20}, 0}};
  EXPECT_NEAR(maxVerticalError(tris, plane, s, n, n), verticalError(twoTriangles(), s, n, n).maxError, 1e-12);
  EXPECT_NEAR(maxVerticalError(tris, plane, s, n, n), 3.2, 1e-12);
  std::vector<std::uint8_t> skip(n * n, 0);
  skip[24] = 1; // the worst sample skipped: next worst (3, 4) or (4, 3), 0.1 · 25
  EXPECT_NEAR(maxVerticalError(tris, plane, s, n, n, skip), 2.5, 1e-12);
  EXPECT_THROW(maxVerticalError({{{0, 4, 25}, 0}}, plane, s, n, n), InvalidArgument);
  EXPECT_THROW(maxVerticalError(tris, std::vector<double>(3), s, n, n), InvalidArgument);
}

TEST(MeshMeshError, SamplesOutsideTheMeshAreCountedAsUncovered) {
  std::vector<double> s(36, 0.0);
  const VerticalError e = verticalError(twoTriangles(), s, 6, 6); // the mesh covers 5 × 5 of 6 × 6
  EXPECT_EQ(e.uncovered, 11u);
  EXPECT_THROW(verticalError(twoTriangles(), s, 5, 5), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
