// SPDX-License-Identifier: AGPL-3.0-or-later
// Crack-free triangulation of unbalanced quadtrees: OpenMesh topology, orientation, area.
#include "splinewave/mesh/quadtree_triangulation.hpp"

#include "mesh_test_support.hpp"
#include "splinewave/error.hpp"

#include <gtest/gtest.h>

#include <random>

namespace splinewave::mesh {
namespace {

LatticeValues planeValues(std::size_t n0, std::size_t n1) {
  LatticeValues v{n0, n1, 1, std::vector<double>(n0 * n1)};
  for (std::size_t j = 0; j < n1; ++j)
    for (std::size_t i = 0; i < n0; ++i) v.at(0, i, j) = 0.5 * double(i) - 0.25 * double(j);
  return v;
}

/// A tree of \p n0 × \p n1 samples (6 levels) with \p splits random leaves split.
Quadtree randomTree(std::size_t n0, std::size_t n1, int splits, std::mt19937& rng) {
  Quadtree tree(n0, n1, 6);
  std::uniform_int_distribution<std::int32_t> dx(0, std::int32_t(n0) - 2), dy(0, std::int32_t(n1) - 2);
  for (int k = 0; k < splits; ++k) {
    const std::int32_t c = tree.leafAt(dx(rng), dy(rng));
    if (tree.canSplit(c)) tree.split(c);
  }
  return tree;
}

TEST(MeshQuadtreeTriangulation, RandomUnbalancedTreesAreCrackFreeAndOriented) {
  std::mt19937 rng(7);
  for (auto [n0, n1] : {std::pair<std::size_t, std::size_t>{33, 33}, {403, 344}, {7, 50}, {2, 2}}) {
    const Quadtree tree = randomTree(n0, n1, 400, rng);
    const LatticeValues v = planeValues(n0, n1);
    const auto tris = triangulateLeaves(tree, &v);
    EXPECT_EQ(tris.size(), tree.triangleCount());
    const TriMesh mesh = latticeMesh(tris, v, LatticeEmbedding::HeightField);
    EXPECT_EQ(mesh.n_vertices(), tree.keptCount()); // no vertex duplicated by a refused face
    test::expectCrackFreeRectangle(mesh, n0, n1, test::pointParams(mesh));
  }
}

// latticeTwins pairs every interior half-edge with its reverse (the border has none), and the
// mesh written from them is the face-by-face one, on random unbalanced trees; a triangle twice
// (an edge used twice in one direction) gives no twins.
TEST(MeshQuadtreeTriangulation, TwinsBuildTheSameMeshAsTheFaceByFaceSearch) {
  std::mt19937 rng(11);
  for (auto [n0, n1] : {std::pair<std::size_t, std::size_t>{33, 33}, {403, 344}, {7, 50}, {2, 2}}) {
    const Quadtree tree = randomTree(n0, n1, 300, rng);
    const LatticeValues v = planeValues(n0, n1);
    const std::vector<LatticeTriangle> tris = triangulateLeaves(tree, &v);
    const std::vector<std::int32_t> twins = latticeTwins(tris, n0 * n1);
    ASSERT_EQ(twins.size(), 3 * tris.size());
    std::size_t border = 0;
    for (std::size_t e = 0; e < twins.size(); ++e) {
      if (twins[e] < 0) { // on one side of the rectangle
        ++border;
        const std::size_t a = std::size_t(tris[e / 3].v[e % 3]), b = std::size_t(tris[e / 3].v[(e % 3 + 1) % 3]);
        const bool sameColumn = a % n0 == b % n0 && (a % n0 == 0 || a % n0 == n0 - 1);
        const bool sameRow = a / n0 == b / n0 && (a / n0 == 0 || a / n0 == n1 - 1);
        EXPECT_TRUE(sameColumn || sameRow) << a << " → " << b;
        continue;
      }
      const LatticeTriangle &t = tris[e / 3], &u = tris[std::size_t(twins[e]) / 3];
      const std::size_t f = std::size_t(twins[e]);
      EXPECT_EQ(t.v[e % 3], u.v[(f % 3 + 1) % 3]);
      EXPECT_EQ(t.v[(e % 3 + 1) % 3], u.v[f % 3]);
      EXPECT_EQ(std::size_t(twins[f]), e);
    }
    EXPECT_GE(border, 4u);
    test::expectSameMeshes(latticeMesh(tris, v, LatticeEmbedding::HeightField),
                           latticeMesh(tris, v, LatticeEmbedding::HeightField, nullptr, {}, &twins));
  }
  const std::vector<LatticeTriangle> twice{{{0, 1, 2}, 0}, {{0, 1, 2}, 0}};
  EXPECT_TRUE(latticeTwins(twice, 3).empty());
}

TEST(MeshQuadtreeTriangulation, CellNextToFineNeighboursUsesTheirCornersWithoutTJunctions) {
  Quadtree tree(9, 9, 3);
  const std::int32_t first = tree.split(0);
  std::int32_t c = first; // lower-left quadrant, split twice more at its upper-right corner
  for (int k = 0; k < 2; ++k) c = tree.split(c) + 3;
  const auto tris = triangulateLeaves(tree);
  // the lower-right quadrant [4,8]×[0,4] has the finer neighbours' corners (4,2) and (4,3) on its
  // left side: a hexagon → 4 triangles
  std::size_t inRight = 0;
  for (const auto& t : tris)
    if (t.cell == first + 1) ++inRight;
  EXPECT_EQ(inRight, 2u + 2u);
  const LatticeValues v = planeValues(9, 9);
  const TriMesh mesh = latticeMesh(tris, v, LatticeEmbedding::HeightField);
  test::expectCrackFreeRectangle(mesh, 9, 9, test::pointParams(mesh));
}

TEST(MeshQuadtreeTriangulation, DiagonalFollowsTheData) {
  // a ridge along the anti-diagonal: f = 1 − |x + y − 2| on [0,2]²; only the anti diagonal
  // represents it exactly at the samples
  Quadtree tree(3, 3, 1);
  LatticeValues v{3, 3, 1, std::vector<double>(9)};
  for (std::size_t j = 0; j < 3; ++j)
    for (std::size_t i = 0; i < 3; ++i) v.at(0, i, j) = 1.0 - std::abs(double(i + j) - 2.0);
  const auto tris = triangulateLeaves(tree, &v);
  ASSERT_EQ(tris.size(), 2u);
  // the shared edge is (2,0)–(0,2): linear indices 2 and 6
  int shared = 0;
  for (std::int32_t a : tris[0].v)
    for (std::int32_t b : tris[1].v) shared += a == b && (a == 2 || a == 6);
  EXPECT_EQ(shared, 2);
}

TEST(MeshQuadtreeTriangulation, Components3NeedsThreeComponents) {
  Quadtree tree(3, 3, 1);
  const LatticeValues v = planeValues(3, 3);
  EXPECT_THROW(latticeMesh(triangulateLeaves(tree), v, LatticeEmbedding::Components3), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
