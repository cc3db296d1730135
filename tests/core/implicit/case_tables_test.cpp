// SPDX-License-Identifier: AGPL-3.0-or-later
// The derived look-up tables: every case uses exactly its crossed edges, triangle counts of the
// classic tables, and watertight surfaces on random cube configurations.
#include "splinewave/implicit/case_tables.hpp"

#include "splinewave/implicit/grid_isosurface.hpp"
#include "surface_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(CaseTables, MarchingCubesDrawsOnEachFaceOnlyItsSegments) {
  // On every face the triangles' edges lying in that face are exactly the face's segments (one
  // per 2 crossed face edges), so the neighbour across the face sees the same curve.
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  const CubeCaseTable& t = marchingCubesTable();
  for (unsigned bits = 0; bits < 256; ++bits)
    for (const auto& face : faces) {
      auto onFace = [&](int e) {
        const auto& edge = cubeEdges()[std::size_t(e)];
        return std::count(face, face + 4, edge.from) && std::count(face, face + 4, edge.to);
      };
      std::set<std::pair<int, int>> segments;
      for (auto q = t.offset[bits]; q < t.offset[bits + 1]; ++q)
        for (int k = 0; k < 3; ++k) {
          const int a = t.triangles[q][std::size_t(k)], b = t.triangles[q][std::size_t((k + 1) % 3)];
          if (onFace(a) && onFace(b)) segments.insert({std::min(a, b), std::max(a, b)});
        }
      int crossed = 0;
      for (int i = 0; i < 4; ++i) crossed += ((bits >> face[i]) ^ (bits >> face[(i + 1) % 4])) & 1u;
      EXPECT_EQ(int(segments.size()) * 2, crossed) << "case " << bits;
    }
}

TEST(CaseTables, RandomFieldsGiveClosedSurfacesWithBothTables) {
  // Random near-binary values inside (every one of the 256 cube cases occurs many times), a
  // constant low value on the border: every surface must be closed and consistently oriented.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    const std::size_t n = 14;
    grid::NdArray v({n, n, n}, 0.0);
    for (std::size_t k = 1; k + 1 < n; ++k)
      for (std::size_t j = 1; j + 1 < n; ++j)
        for (std::size_t i = 1; i + 1 < n; ++i) v.data[i + n * (j + n * k)] = (u(rng) < 0.5 ? 0.0 : 0.7) + 0.3 * u(rng);
    for (Method m : {Method::MarchingCubes, Method::Linear}) {
      const IndexedSurface s = gridIsosurface(v, nullptr, 0.5, m);
      ASSERT_FALSE(s.triangles.empty());
      EXPECT_EQ(test::unmatchedEdges(s), 0u) << methodName(m) << " trial " << trial;
    }
  }
}

} // namespace
} // namespace splinewave::implicit
