// SPDX-License-Identifier: AGPL-3.0-or-later
// The insertion quadtree on grids of any size: clipped roots, normalised cells, labels, Euler count.
#include "splinewave/mesh/quadtree.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/quadtree_triangulation.hpp"

#include <gtest/gtest.h>

namespace splinewave::mesh {
namespace {

TEST(MeshQuadtree, RootsTileAGridThatIsNotAPowerOfTwoPlusOne) {
  Quadtree tree(403, 344, 5); // the DEM with the transform's M = 5: 13 × 11 roots of 32
  EXPECT_EQ(tree.leafCount(), 13u * 11u);
  const auto leaves = tree.leaves();
  const QuadCell& last = tree.cell(leaves.back());
  EXPECT_EQ(last.x0, 384);
  EXPECT_EQ(last.x1, 402); // clipped to the grid
  EXPECT_EQ(last.y0, 320);
  EXPECT_EQ(last.y1, 343);
  EXPECT_EQ(tree.keptCount(), 14u * 12u);
  EXPECT_EQ(tree.triangleCount(), 2u * 13u * 11u);
}

TEST(MeshQuadtree, ClippedCellsStoredAtTheLevelTheirExtentNeeds) {
  Quadtree tree(5, 3, 4); // one nominal 16-cell covering 4 × 2 intervals → stored at level 2 (size 4)
  ASSERT_EQ(tree.leafCount(), 1u);
  EXPECT_EQ(tree.cell(0).level, 2);
  EXPECT_EQ(tree.splitX(0), 2);
  EXPECT_EQ(tree.splitY(0), -1); // height 2 = half the nominal 4: no split line inside
  const std::int32_t first = tree.split(0);
  EXPECT_EQ(tree.cell(0).childCount, 2);
  EXPECT_EQ(tree.cell(first).x1, 2);
  EXPECT_EQ(tree.cell(first + 1).x0, 2);
  EXPECT_TRUE(tree.canSplit(first));
}

TEST(MeshQuadtree, LeafAtFindsTheCellContainingASample) {
  Quadtree tree(17, 17, 4);
  const std::int32_t first = tree.split(0);
  tree.split(first + 3); // upper-right quadrant
  const std::int32_t c = tree.leafAt(13, 9);
  const QuadCell& q = tree.cell(c);
  EXPECT_TRUE(q.isLeaf());
  EXPECT_LE(q.x0, 13);
  EXPECT_GE(q.x1, 13);
  EXPECT_LE(q.y0, 9);
  EXPECT_GE(q.y1, 9);
  EXPECT_EQ(q.x1 - q.x0, 4);
  EXPECT_EQ(tree.leafAt(16, 16), tree.leafAt(15, 15));
}

TEST(MeshQuadtree, EulerTriangleCountMatchesTheTriangulation) {
  Quadtree tree(40, 23, 6);
  // refine unevenly: split the cell containing a few points repeatedly
  for (int round = 0; round < 6; ++round)
    for (auto [x, y] : {std::pair{3, 4}, {30, 20}, {17, 2}}) {
      const std::int32_t c = tree.leafAt(x, y);
      if (tree.canSplit(c)) tree.split(c);
    }
  const auto tris = triangulateLeaves(tree);
  EXPECT_EQ(tris.size(), tree.triangleCount());
}

TEST(MeshQuadtree, RejectsBadArguments) {
  EXPECT_THROW(Quadtree(1, 5, 2), InvalidArgument);
  EXPECT_THROW(Quadtree(5, 5, 31), InvalidArgument);
  EXPECT_THROW(Quadtree(5, 5, -1), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
