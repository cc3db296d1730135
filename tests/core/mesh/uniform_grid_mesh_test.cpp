// SPDX-License-Identifier: AGPL-3.0-or-later
// Full-lattice triangulation and Kuhn tetrahedralization: counts, orientation, conformity.
#include "splinewave/mesh/uniform_grid_mesh.hpp"

#include "splinewave/error.hpp"

#include "tet_faces.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

namespace splinewave::mesh {
namespace {

std::vector<double> ramp(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = double(i) * 0.5;
  return v;
}

TEST(UniformGridTriMesh, CountsOrientationAndBorder) {
  const std::size_t nx = 7, ny = 5;
  const auto values = ramp(nx * ny);
  const TriMesh mesh = uniformGridTriMesh({nx, ny}, values);
  EXPECT_EQ(mesh.n_vertices(), nx * ny);
  EXPECT_EQ(mesh.n_faces(), 2 * (nx - 1) * (ny - 1));
  const auto value = findValueProperty(mesh);
  ASSERT_TRUE(value.is_valid());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    const std::size_t id = std::size_t(p[0]) + nx * std::size_t(p[1]);
    EXPECT_EQ(p[2], values[id]);
    EXPECT_EQ(mesh.property(value, v), values[id]);
  }
  double area = 0.0;
  for (const auto f : mesh.faces()) {
    std::vector<TriMesh::Point> p;
    for (const auto v : mesh.fv_range(f)) p.push_back(mesh.point(v));
    const double a2 = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
    EXPECT_GT(a2, 0.0); // counter-clockwise seen from +z
    area += 0.5 * a2;
  }
  EXPECT_DOUBLE_EQ(area, double((nx - 1) * (ny - 1)));
  std::size_t boundary = 0;
  for (const auto e : mesh.edges()) boundary += mesh.is_boundary(e);
  EXPECT_EQ(boundary, 2 * (nx - 1) + 2 * (ny - 1));
}

TEST(UniformGridTriMesh, RejectsBadDims) {
  EXPECT_THROW(uniformGridTriMesh({4}, ramp(4)), InvalidArgument);
  EXPECT_THROW(uniformGridTriMesh({1, 4}, ramp(4)), InvalidArgument);
  EXPECT_THROW(uniformGridTriMesh({3, 4}, ramp(11)), InvalidArgument);
}

TEST(KuhnTetrahedra, ArePositiveMonotonePathsFillingTheCube) {
  TetMesh cube;
  for (int c = 0; c < 8; ++c) cube.points.push_back({double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)});
  cube.values.assign(8, 0.0);
  for (const auto& t : kuhnTetrahedra()) {
    cube.tets.push_back({std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2]), std::uint32_t(t[3])});
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int a = std::min(t[i], t[j]), b = std::max(t[i], t[j]);
        EXPECT_EQ(a & ~b, 0) << "edge " << a << "-" << b << " is not monotone";
      }
  }
  for (std::size_t t = 0; t < cube.tets.size(); ++t) EXPECT_NEAR(signedVolume(cube, t), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(totalVolume(cube), 1.0, 1e-15);
}

TEST(UniformGridTetMesh, PositiveConformingAndFillsTheBox) {
  const std::size_t nx = 4, ny = 3, nz = 5;
  const auto values = ramp(nx * ny * nz);
  const TetMesh mesh = uniformGridTetMesh({nx, ny, nz}, values);
  ASSERT_EQ(mesh.pointCount(), nx * ny * nz);
  ASSERT_EQ(mesh.tetCount(), 6 * (nx - 1) * (ny - 1) * (nz - 1));
  EXPECT_EQ(mesh.values, values);
  for (std::size_t t = 0; t < mesh.tetCount(); ++t) ASSERT_NEAR(signedVolume(mesh, t), 1.0 / 6.0, 1e-14);
  EXPECT_NEAR(totalVolume(mesh), double((nx - 1) * (ny - 1) * (nz - 1)), 1e-12);
  // Conforming: every triangular face is shared by at most two tetrahedra, and the faces used
  // once are exactly the triangulated box surface (2 per boundary square).
  const auto faces = test::faceUseCounts(mesh);
  std::size_t once = 0;
  for (const auto& [f, count] : faces) {
    EXPECT_LE(count, 2);
    once += count == 1;
  }
  EXPECT_EQ(once, 4 * ((nx - 1) * (ny - 1) + (ny - 1) * (nz - 1) + (nx - 1) * (nz - 1)));
}

} // namespace
} // namespace splinewave::mesh
