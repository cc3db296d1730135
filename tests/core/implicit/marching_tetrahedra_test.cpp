// SPDX-License-Identifier: AGPL-3.0-or-later
// Marching tetrahedra on a tetrahedral mesh (paper §5.2): shared vertices, orientation, one
// tetrahedron per case, TriMesh output.
#include "splinewave/implicit/marching_tetrahedra.hpp"

#include "analytic_field.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"
#include "surface_checks.hpp"

#include <gtest/gtest.h>

namespace splinewave::implicit {
namespace {

TEST(MarchingTetrahedra, SingleTetrahedronCases) {
  mesh::TetMesh tet;
  tet.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (unsigned bits = 0; bits < 16; ++bits) {
    tet.values.clear();
    for (int i = 0; i < 4; ++i) tet.values.push_back((bits >> i) & 1u ? 1.0 : 0.0);
    tet.tets = {{0, 1, 2, 3}};
    const IndexedSurface s = marchingTetrahedra(tet, nullptr, 0.5, Method::Linear);
    const int in = __builtin_popcount(bits);
    EXPECT_EQ(s.triangles.size(), std::size_t(in == 0 || in == 4 ? 0 : in == 2 ? 2 : 1));
    EXPECT_EQ(s.points.size(), std::size_t(in * (4 - in))); // one per crossed edge
    // Normals point from the interior vertices toward the exterior ones.
    const double along = test::fractionAlong(s, [&](const std::array<double, 3>&) {
      std::array<double, 3> d{};
      for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k) d[std::size_t(k)] += ((bits >> i) & 1u ? -1.0 : 1.0) * tet.points[std::size_t(i)][std::size_t(k)];
      return d;
    });
    if (!s.triangles.empty()) {
      EXPECT_EQ(along, 1.0) << bits;
    }
  }
}

TEST(MarchingTetrahedra, SphereOnTheKuhnMeshIsClosedAndOutwardOriented) {
  const auto g = test::gaussianField({16, 16, 16}, {7.6, 7.2, 8.1}, 3.5);
  const mesh::TetMesh tets = mesh::uniformGridTetMesh(g.samples.dims, g.samples.data);
  const IndexedSurface s = marchingTetrahedra(tets, &g.field, 0.5);
  ASSERT_FALSE(s.triangles.empty());
  EXPECT_EQ(test::unmatchedEdges(s), 0u);
  EXPECT_EQ(test::fractionAlong(s, [&](const std::array<double, 3>& p) {
              return std::array<double, 3>{p[0] - g.center[0], p[1] - g.center[1], p[2] - g.center[2]};
            }),
            1.0);
  const mesh::TriMesh m = isosurface(tets, &g.field, 0.5);
  EXPECT_EQ(m.n_vertices(), s.points.size());
  EXPECT_EQ(m.n_faces(), s.triangles.size());
  std::size_t boundary = 0;
  for (const auto e : m.edges()) boundary += m.is_boundary(e);
  EXPECT_EQ(boundary, 0u);
}

TEST(MarchingTetrahedra, BSplineNeedsAThreeDimensionalField) {
  const mesh::TetMesh tets = mesh::uniformGridTetMesh({2, 2, 2}, std::vector<double>(8, 0.0));
  EXPECT_THROW(marchingTetrahedra(tets, nullptr, 0.5), InvalidArgument);
}

} // namespace
} // namespace splinewave::implicit
