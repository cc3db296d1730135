// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/mesh/octree_tet_split.hpp"

#include "octree_test_support.hpp"
#include "splinewave/error.hpp"

#include <gtest/gtest.h>

#include <random>

namespace splinewave::mesh {
namespace {

/// Random refinement of an arbitrary-size tree (several levels apart before balancing).
Octree randomTree(std::array<std::size_t, 3> dims, int levels, int splits, unsigned seed) {
  Octree t(dims, levels);
  std::mt19937 rng(seed);
  for (int k = 0; k < splits; ++k) {
    // Prefer deep leaves so that neighbours end up several levels apart.
    const auto leaves = t.leaves();
    std::size_t best = leaves[rng() % leaves.size()];
    for (int tries = 0; tries < 3; ++tries) {
      const std::size_t c = leaves[rng() % leaves.size()];
      if (t.node(c).level > t.node(best).level) best = c;
    }
    t.split(best);
  }
  return t;
}

bool touches(const Octree& t, const OctreeNode& a, const OctreeNode& b) {
  for (std::size_t ax = 0; ax < 3; ++ax) {
    const std::uint32_t a0 = a.lo[ax], a1 = a0 + t.cellSize(a), b0 = b.lo[ax], b1 = b0 + t.cellSize(b);
    if (a1 < b0 || b1 < a0) return false;
  }
  return true;
}

TEST(MeshOctreeTetSplit, BalanceLeavesNoTouchingLeavesTwoLevelsApart) {
  Octree t = randomTree({29, 21, 18}, 4, 60, 3);
  const auto before = t.leafCount();
  const std::size_t splits = balanceOctree(t);
  EXPECT_GT(splits, 0u);
  EXPECT_GT(t.leafCount(), before);
  const auto leaves = t.leaves();
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < leaves.size(); ++i)
    for (std::size_t j = i + 1; j < leaves.size(); ++j) {
      const auto& a = t.node(leaves[i]);
      const auto& b = t.node(leaves[j]);
      if (!touches(t, a, b)) continue;
      ++pairs;
      EXPECT_LE(std::abs(int(a.level) - int(b.level)), 1);
    }
  EXPECT_GT(pairs, leaves.size());
}

TEST(MeshOctreeTetSplit, MeshIsConformingPositiveAndFillsTheDomain) {
  // Borders 26, 21, 18 and 29, 22, 36: clipped border cells (remainders past a multiple of 8
  // of 2…7) next to refined ones.
  const std::vector<std::vector<std::size_t>> sizes{{27, 22, 19}, {30, 23, 37}, {27, 22, 19}};
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<std::size_t>& dv = sizes[seed - 1];
    // Vertices inserted at random points: the tree is refined unevenly down to size 1.
    OctreeRefineSettings s;
    s.epsilon = 1e9; // no refinement by the field
    std::mt19937 rng(seed);
    for (int k = 0; k < 12; ++k) {
      constraint::Polyline p;
      p.rank = 3;
      p.coords = {double(rng() % dv[0]), double(rng() % dv[1]), double(rng() % dv[2])};
      p.values = {0.0};
      p.width = 0.0;
      s.constraints.push_back(p);
    }
    const auto vol = test::makeVolume(dv, 3);
    OctreeRefiner r(dv, 3, s);
    for (int level = 0; level <= 3; ++level) r.addLevel(vol.field(level));
    OctreeTetSplitReport rep;
    const TetMesh m = octreeTetSplit(r, &rep);
    test::expectConformingBox(m, dv);
    EXPECT_GT(rep.transitionLeaves, 0u);
    EXPECT_GT(rep.kuhnLeaves, 0u);
    EXPECT_EQ(m.tetCount(), octreeTetSplitCount(r.tree()));
  }
}

TEST(MeshOctreeTetSplit, UniformTreeIsTheReflectedKuhnGrid) {
  // Every leaf of size 1: 6 tetrahedra per voxel, no Steiner points, every sample a vertex.
  const std::vector<std::size_t> dv{6, 5, 4};
  const auto vol = test::makeVolume(dv, 2);
  const OctreeRefiner r = test::oneShotRefiner(dv, 2, 0.0, vol.full()); // ε = 0: splits wherever f is not trilinear
  OctreeTetSplitReport rep;
  const TetMesh m = octreeTetSplit(r, &rep);
  EXPECT_EQ(rep.steinerPoints, 0u);
  EXPECT_EQ(m.pointCount(), 6u * 5 * 4);
  EXPECT_EQ(m.tetCount(), 6u * 5 * 4 * 3);
  test::expectConformingBox(m, dv);
}

TEST(MeshOctreeTetSplit, VertexValuesAreFieldValues) {
  const std::vector<std::size_t> dv{21, 18, 17};
  const auto vol = test::makeVolume(dv, 2);
  const auto f = vol.full();
  const OctreeRefiner r = test::oneShotRefiner(dv, 2, 2.0, f);
  const TetMesh m = octreeTetSplit(r);
  ASSERT_GT(m.pointCount(), 8u);
  for (std::size_t i = 0; i < m.pointCount(); ++i) EXPECT_NEAR(m.values[i], f.value(m.points[i]), 1e-9);
}

TEST(MeshOctreeTetSplit, RejectsARefinerWithoutField) {
  const OctreeRefiner r({9, 9, 9}, 2);
  EXPECT_THROW(octreeTetSplit(r), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
