// SPDX-License-Identifier: AGPL-3.0-or-later
// The derived look-up tables: every case uses exactly its crossed edges, triangle counts of the
// classic tables, and watertight surfaces on random cube configurations.
#include "splinewave/implicit/case_tables.hpp"

#include "splinewave/implicit/grid_isosurface.hpp"
#include "surface_checks.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace splinewave::implicit {
namespace {

std::set<int> crossedCubeEdges(unsigned bits, std::size_t edgeCount) {
  std::set<int> crossed;
  for (std::size_t e = 0; e < edgeCount; ++e) {
    const auto& edge = cubeEdges()[e];
    if (((bits >> edge.from) ^ (bits >> edge.to)) & 1u) crossed.insert(int(e));
  }
  return crossed;
}

TEST(CaseTables, TetrahedronCasesHaveOneOrTwoTrianglesOnTheCrossedEdges) {
  const TetCaseTable& t = tetCaseTable();
  for (unsigned bits = 0; bits < 16; ++bits) {
    const int in = __builtin_popcount(bits);
    const std::size_t expected = (in == 0 || in == 4) ? 0 : (in == 2 ? 2 : 1);
    ASSERT_EQ(t.triangles[bits].size(), expected) << bits;
    std::set<int> used, crossed;
    for (const auto& tri : t.triangles[bits]) used.insert(tri.begin(), tri.end());
    for (int e = 0; e < 6; ++e)
      if (((bits >> tetEdges()[std::size_t(e)][0]) ^ (bits >> tetEdges()[std::size_t(e)][1])) & 1u) crossed.insert(e);
    EXPECT_EQ(used, crossed) << bits;
  }
}

TEST(CaseTables, CubeTablesUseExactlyTheCrossedEdges) {
  for (const auto* table : {&marchingCubesTable(), &kuhnTetrahedraTable()}) {
    const std::size_t edgeCount = table == &marchingCubesTable() ? 12 : 19;
    for (unsigned bits = 0; bits < 256; ++bits) {
      std::set<int> used;
      for (auto t = table->offset[bits]; t < table->offset[bits + 1]; ++t)
        used.insert(table->triangles[t].begin(), table->triangles[t].end());
      EXPECT_EQ(used, crossedCubeEdges(bits, edgeCount)) << bits;
    }
  }
}

TEST(CaseTables, MarchingCubesCountsMatchTheClassicCases) {
  const CubeCaseTable& t = marchingCubesTable();
  auto count = [&](unsigned bits) { return t.offset[bits + 1] - t.offset[bits]; };
  EXPECT_EQ(count(0), 0u);
  EXPECT_EQ(count(255), 0u);
  EXPECT_EQ(count(0x01), 1u); // one corner
  EXPECT_EQ(count(0x03), 2u); // one edge
  EXPECT_EQ(count(0x0f), 2u); // one face: a quadrilateral
  EXPECT_EQ(count(0x81), 2u); // opposite corners: two separate triangles
  EXPECT_EQ(count(0x07), 3u); // three corners of a face: a pentagon
  EXPECT_EQ(count(0x17), 4u); // corner 0 with its three neighbours: a hexagon
  std::size_t total = 0;
  for (unsigned bits = 0; bits < 256; ++bits) total += count(bits);
  EXPECT_GT(total, 0u);
}

TEST(CaseTables, RandomFieldsGiveClosedSurfacesWithBothTables) {
  // Random values inside, a constant low value on the border: every surface is closed.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    grid::NdArray v({9, 8, 7}, 0.0);
    for (std::size_t k = 1; k + 1 < 7; ++k)
      for (std::size_t j = 1; j + 1 < 8; ++j)
        for (std::size_t i = 1; i + 1 < 9; ++i) v.data[i + 9 * (j + 8 * k)] = u(rng);
    for (Method m : {Method::MarchingCubes, Method::Linear}) {
      const IndexedSurface s = gridIsosurface(v, nullptr, 0.5, m);
      ASSERT_FALSE(s.triangles.empty());
      EXPECT_EQ(test::unmatchedEdges(s), 0u) << methodName(m) << " trial " << trial;
    }
  }
}

} // namespace
} // namespace splinewave::implicit
