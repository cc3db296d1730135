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

#include <map>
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

// Greedy insertion with the removal in its tiles (removeVertices): every sample within ε, fewer
// triangles than insertion alone, the same result on one or two threads, and the twins it
// returns build the same mesh as the face-by-face search.
TEST(MeshLatticeVertexRemoval, GreedyTilesRemoveOnTheirWorkersDeterministically) {
  const grid::Grid& g = test::dem();
  const LatticeValues h{g.dims[0], g.dims[1], 1, g.values};
  for (double eps : {1.0, 5.0, 20.0}) {
    SCOPED_TRACE("eps " + std::to_string(eps));
    const GreedyTriangulation plain = greedyInsertion(h, eps);
    const GreedyTriangulation one = greedyInsertion(h, eps, 0, 1, true), two = greedyInsertion(h, eps, 0, 2, true);
    EXPECT_GT(one.report.removedVertices, 0u);
    EXPECT_EQ(one.seamColumn, -1);
    EXPECT_LT(one.triangles.size(), plain.triangles.size() * 9 / 10);
    ASSERT_EQ(one.triangles.size(), two.triangles.size());
    EXPECT_EQ(one.report.removedVertices, two.report.removedVertices);
    for (std::size_t t = 0; t < one.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(one.triangles[t].v[k], two.triangles[t].v[k]);
    EXPECT_EQ(one.twins, two.twins);
    expectValidWithin(one.triangles, h, eps);
    const TriMesh searched = latticeMesh(one.triangles, h, LatticeEmbedding::HeightField);
    const TriMesh direct = latticeMesh(one.triangles, h, LatticeEmbedding::HeightField, nullptr, {}, &one.twins);
    test::expectSameMeshes(searched, direct);
  }
}

TEST(MeshLatticeVertexRemoval, WindowSweepKeepsTheSharedSides) {
  // a plane: every vertex could go, but those on the window's sides inside the grid stay
  LatticeValues h{21, 13, 1, std::vector<double>(21 * 13)};
  for (std::size_t y = 0; y < 13; ++y)
    for (std::size_t x = 0; x < 21; ++x) h.values[x + 21 * y] = 0.5 * double(x) - double(y);
  std::vector<LatticeTriangle> left;
  for (const LatticeTriangle& t : fullGrid(21, 13))
    if (std::max({t.v[0] % 21, t.v[1] % 21, t.v[2] % 21}) <= 10) left.push_back(t);
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> edges; // the left half's twins
  for (std::size_t t = 0; t < left.size(); ++t)
    for (int k = 0; k < 3; ++k) edges[{left[t].v[k], left[t].v[(k + 1) % 3]}] = std::int32_t(3 * t + std::size_t(k));
  std::vector<std::int32_t> twins(3 * left.size(), -1);
  for (const auto& [e, he] : edges) {
    const auto it = edges.find({e.second, e.first});
    if (it != edges.end()) twins[std::size_t(he)] = it->second;
  }
  const std::size_t removed = removeLatticeVerticesInWindow(left, twins, h, 1e-9, {0, 10, 0, 12});
  EXPECT_GT(removed, 0u);
  EXPECT_EQ(twins.size(), 3 * left.size());
  std::size_t onSide = 0;
  std::vector<std::uint8_t> used(21 * 13, 0);
  for (const LatticeTriangle& t : left)
    for (std::int32_t v : t.v) used[std::size_t(v)] = 1;
  for (std::int32_t y = 0; y < 13; ++y) onSide += used[std::size_t(10 + 21 * y)];
  EXPECT_EQ(onSide, 13u); // column 10 is shared with the right half: all of it stays
  // then the shared column's own sweep over the whole grid (the right half joined) is allowed to take them
  EXPECT_THROW(removeLatticeVerticesOnLines(left, twins, h, 1e-9, {21}, {}), InvalidArgument);
  EXPECT_THROW(removeLatticeVerticesInWindow(left, twins, h, 1e-9, {0, 21, 0, 12}), InvalidArgument);
  EXPECT_THROW(removeLatticeVerticesInWindow(left, twins, h, 1e-9, {11, 20, 0, 12}), InvalidArgument); // corners outside
  std::vector<std::int32_t> shortTwins(3);
  EXPECT_THROW(removeLatticeVerticesInWindow(left, shortTwins, h, 1e-9, {0, 10, 0, 12}), InvalidArgument);
}

TEST(MeshLatticeVertexRemoval, RejectsBadInput) {
  std::vector<LatticeTriangle> t = fullGrid(3, 3);
  EXPECT_THROW(removeLatticeVertices(t, LatticeValues{3, 3, 1, std::vector<double>(9)}, -1.0), InvalidArgument);
  EXPECT_THROW(removeLatticeVertices(t, LatticeValues{3, 3, 1, std::vector<double>(4)}, 1.0), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
