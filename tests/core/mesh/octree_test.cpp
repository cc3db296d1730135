// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/mesh/octree.hpp"

#include "splinewave/error.hpp"

#include <gtest/gtest.h>

#include <random>

namespace splinewave::mesh {
namespace {

double leafVolume(const Octree& t) {
  double v = 0;
  for (std::size_t i : t.leaves()) {
    const auto& n = t.node(i);
    const auto hi = t.upper(n);
    v += double(hi[0] - n.lo[0]) * double(hi[1] - n.lo[1]) * double(hi[2] - n.lo[2]);
  }
  return v;
}

/// Every leaf box is clipped to the domain and keeps its lattice midpoint strictly inside.
void expectLeavesWellPlaced(const Octree& t) {
  for (std::size_t i : t.leaves()) {
    const auto& n = t.node(i);
    const auto hi = t.upper(n);
    for (std::size_t a = 0; a < 3; ++a) {
      EXPECT_LE(hi[a], t.dims()[a] - 1);
      EXPECT_LT(n.lo[a], hi[a]);
      if (hi[a] < n.lo[a] + t.cellSize(n)) {
        EXPECT_LT(n.lo[a] + t.cellSize(n) / 2, t.dims()[a] - 1);
      }
    }
  }
}

TEST(MeshOctree, LevelZeroCellsTileAnArbitraryDomainExactly) {
  // 19 × 12 × 10 samples with roots of 8: the borders x = 18, y = 11, z = 9 are not multiples of
  // 8 and leave remainders 2, 3 and 1 past the last multiple, so border cells are small there.
  const Octree t({19, 12, 10}, 3);
  EXPECT_DOUBLE_EQ(leafVolume(t), 18.0 * 11.0 * 9.0);
  EXPECT_EQ(t.leafCount(), t.leaves().size());
  expectLeavesWellPlaced(t);
  // The eight domain corners are kept, the sample one step inside the border is not.
  for (int c = 0; c < 8; ++c) EXPECT_TRUE(t.isKept(c & 1 ? 18 : 0, c & 2 ? 11 : 0, c & 4 ? 9 : 0));
  expectLeavesWellPlaced(t);
  EXPECT_FALSE(t.isKept(1, 1, 1));
}

TEST(MeshOctree, BorderCellsAreClippedNotRefinedWhenTheirMidpointIsInside) {
  // 64 × 40 × 30: borders 63, 39, 29 lie 7, 7 and 5 past the last multiple of 8, so the last
  // root of each axis keeps its midpoint inside and is only clipped: 8 × 5 × 4 roots, no split.
  const Octree t({64, 40, 30}, 3);
  EXPECT_EQ(t.leafCount(), 8u * 5 * 4);
  EXPECT_EQ(t.keptCount(), 9u * 6 * 5);
  EXPECT_TRUE(t.isKept(63, 39, 29));
  EXPECT_TRUE(t.isKept(56, 32, 24));
  EXPECT_DOUBLE_EQ(leafVolume(t), 63.0 * 39 * 29);
  expectLeavesWellPlaced(t);
}

TEST(MeshOctree, SplitAddsEightChildrenAndNineteenVertices) {
  Octree t({17, 17, 17}, 4);
  ASSERT_EQ(t.leafCount(), 1u);
  EXPECT_EQ(t.keptCount(), 8u);
  EXPECT_TRUE(t.split(0));
  EXPECT_EQ(t.leafCount(), 8u);
  EXPECT_EQ(t.keptCount(), 27u);
  EXPECT_TRUE(t.isKept(8, 8, 8));
  EXPECT_FALSE(t.split(0)); // not a leaf any more
}

TEST(MeshOctree, InsertVertexSplitsDownToTheVertex) {
  Octree t({17, 17, 17}, 4);
  EXPECT_EQ(t.insertVertex({5, 3, 9}), 4u); // size 16 → 1
  EXPECT_TRUE(t.isKept(5, 3, 9));
  EXPECT_EQ(t.insertVertex({5, 3, 9}), 0u);
  EXPECT_DOUBLE_EQ(leafVolume(t), 16.0 * 16 * 16);
}

TEST(MeshOctree, LeafContainingReturnsTheLeafWhoseBoxHoldsThePoint) {
  Octree t({23, 14, 9}, 3);
  std::mt19937 rng(7);
  for (int k = 0; k < 60; ++k) t.split(t.leaves()[rng() % t.leafCount()]);
  for (std::uint32_t z = 0; z < 9; ++z)
    for (std::uint32_t y = 0; y < 14; ++y)
      for (std::uint32_t x = 0; x < 23; ++x) {
        const auto& n = t.node(t.leafContaining({x, y, z}));
        ASSERT_TRUE(n.isLeaf());
        const std::uint32_t h = t.cellSize(n), p[3] = {x, y, z};
        for (std::size_t a = 0; a < 3; ++a) {
          EXPECT_LE(n.lo[a], p[a]);
          EXPECT_LE(p[a], n.lo[a] + h);
        }
      }
  expectLeavesWellPlaced(t);
  EXPECT_DOUBLE_EQ(leafVolume(t), 22.0 * 13 * 8);
}

TEST(MeshOctree, RejectsBadDimsAndLevels) {
  EXPECT_THROW(Octree({1, 5, 5}, 2), InvalidArgument);
  EXPECT_THROW(Octree({5, 5, 5}, 21), InvalidArgument);
  EXPECT_THROW(Octree({5, 5, 5}, -1), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
