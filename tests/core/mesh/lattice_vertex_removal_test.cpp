// SPDX-License-Identifier: AGPL-3.0-or-later
// Vertex removal on lattice triangulations: fewer triangles, the ε guarantee kept, still a
// crack-free counter-clockwise triangulation of the rectangle.
#include "splinewave/mesh/lattice_vertex_removal.hpp"

#include "mesh_test_support.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/greedy_insertion.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"

#include <gtest/gtest.h>

#include <random>

namespace splinewave::mesh {
namespace {

std::vector<LatticeTriangle> fullGrid(std::size_t n0, std::size_t n1) {
  std::vector<LatticeTriangle> t;
  for (std::int32_t y = 0; y + 1 < std::int32_t(n1); ++y)
    for (std::int32_t x = 0; x + 1 < std::int32_t(n0); ++x) {
      const std::int32_t a = x + std::int32_t(n0) * y, b = a + 1, c = a + std::int32_t(n0), d = c + 1;
      t.push_back({{a, b, d}, -1});
      t.push_back({{a, d, c}, -1});
    }
  return t;
}

void expectValidWithin(const std::vector<LatticeTriangle>& tris, const LatticeValues& h, double eps) {
  const TriMesh m = latticeMesh(tris, h, LatticeEmbedding::HeightField);
  test::expectCrackFreeRectangle(m, h.n0, h.n1, test::pointParams(m));
  const VerticalError e = verticalError(m, h.values, h.n0, h.n1);
  EXPECT_EQ(e.uncovered, 0u);
  EXPECT_LE(e.maxError, eps + 1e-9);
}

TEST(MeshLatticeVertexRemoval, PlaneCollapsesToTwoTriangles) {
  LatticeValues h{21, 13, 1, std::vector<double>(21 * 13)};
  for (std::size_t y = 0; y < 13; ++y)
    for (std::size_t x = 0; x < 21; ++x) h.values[x + 21 * y] = 0.5 * double(x) + 2.0 * double(y);
  std::vector<LatticeTriangle> t = fullGrid(21, 13);
  const std::size_t removed = removeLatticeVertices(t, h, 1e-9, 8);
  EXPECT_EQ(removed, 21u * 13u - 4u);
  EXPECT_EQ(t.size(), 2u);
  expectValidWithin(t, h, 1e-9);
}

TEST(MeshLatticeVertexRemoval, RandomTerrainKeepsTheGuarantee) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  LatticeValues h{61, 47, 1, std::vector<double>(61 * 47)};
  for (std::size_t y = 0; y < 47; ++y)
    for (std::size_t x = 0; x < 61; ++x)
      h.values[x + 61 * y] = 10.0 * std::sin(0.2 * double(x) + 0.1 * double(y)) + noise(rng);
  for (double eps : {0.5, 2.0, 6.0}) {
    SCOPED_TRACE("eps " + std::to_string(eps));
    std::vector<LatticeTriangle> full = fullGrid(61, 47);
    EXPECT_GT(removeLatticeVertices(full, h, eps), 0u);
    expectValidWithin(full, h, eps);
    std::vector<LatticeTriangle> greedy = greedyInsertion(h, eps).triangles;
    const std::size_t before = greedy.size();
    removeLatticeVertices(greedy, h, eps);
    EXPECT_LE(greedy.size(), before);
    expectValidWithin(greedy, h, eps);
  }
}

TEST(MeshLatticeVertexRemoval, DemGreedyMeshLosesTrianglesDeterministically) {
  const grid::Grid& g = test::dem();
  const LatticeValues h{g.dims[0], g.dims[1], 1, g.values};
  const GreedyTriangulation greedy = greedyInsertion(h, 5.0);
  ASSERT_GE(greedy.seamColumn, 0);
  std::vector<LatticeTriangle> a = greedy.triangles, b = a, c = a, d = a;
  std::vector<std::int32_t> tc = greedy.twins, td = greedy.twins;
  const std::size_t ra = removeLatticeVertices(a, h, 5.0), rb = removeLatticeVertices(b, h, 5.0);
  // the two halves swept on their own (two threads, then one), twins given
  const std::size_t rc = removeLatticeVertices(c, h, 5.0, 1, &tc, greedy.seamColumn, 2);
  const std::size_t rd = removeLatticeVertices(d, h, 5.0, 1, &td, greedy.seamColumn, 1);
  EXPECT_GT(ra, 0u);
  EXPECT_EQ(ra, rb);
  EXPECT_EQ(rc, rd);
  EXPECT_GT(rc, ra * 9 / 10);
  EXPECT_LT(a.size(), greedy.triangles.size());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t t = 0; t < a.size(); ++t)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(a[t].v[k], b[t].v[k]);
  ASSERT_EQ(c.size(), d.size());
  for (std::size_t t = 0; t < c.size(); ++t)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(c[t].v[k], d[t].v[k]);
  expectValidWithin(a, h, 5.0);
  expectValidWithin(c, h, 5.0);
}

TEST(MeshLatticeVertexRemoval, RejectsBadInput) {
  std::vector<LatticeTriangle> t = fullGrid(3, 3);
  EXPECT_THROW(removeLatticeVertices(t, LatticeValues{3, 3, 1, std::vector<double>(9)}, -1.0), InvalidArgument);
  EXPECT_THROW(removeLatticeVertices(t, LatticeValues{3, 3, 1, std::vector<double>(4)}, 1.0), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
