// SPDX-License-Identifier: AGPL-3.0-or-later
// Greedy insertion: the ε guarantee on random and real terrain, a valid Delaunay triangulation
// of the whole rectangle, budgets, no-data flags and determinism.
#include "splinewave/mesh/greedy_insertion.hpp"

#include "mesh_test_support.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/constraint_insertion.hpp"
#include "splinewave/mesh/mesh_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

namespace splinewave::mesh {
namespace {

LatticeValues randomTerrain(std::size_t n0, std::size_t n1, unsigned seed, double roughness) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, roughness);
  LatticeValues v{n0, n1, 1, std::vector<double>(n0 * n1)};
  for (std::size_t y = 0; y < n1; ++y)
    for (std::size_t x = 0; x < n0; ++x)
      v.values[x + n0 * y] = 30.0 * std::sin(0.13 * double(x)) * std::cos(0.07 * double(y)) + noise(rng);
  return v;
}

LatticeValues demHeights() {
  const grid::Grid& g = test::dem();
  return {g.dims[0], g.dims[1], 1, g.values};
}

double maxErrorOf(const TerrainMesh& m, const LatticeValues& h) {
  const VerticalError e = verticalError(m.mesh, h.values, h.n0, h.n1);
  EXPECT_EQ(e.uncovered, 0u);
  return e.maxError;
}

// Every interior edge of the triangulation is locally Delaunay: the opposite vertex of either
// triangle is not strictly inside the other's circumcircle (exact integer test). With
// \p skipAxisAligned, horizontal and vertical edges are skipped (tile sides lie among them).
std::size_t nonDelaunayEdges(const std::vector<LatticeTriangle>& tris, std::size_t n0, bool skipAxisAligned = false) {
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> apexOf; // directed edge → apex
  for (const LatticeTriangle& t : tris)
    for (int k = 0; k < 3; ++k) apexOf[{t.v[k], t.v[(k + 1) % 3]}] = t.v[(k + 2) % 3];
  auto xy = [n0](std::int32_t s) { return std::array<std::int64_t, 2>{s % std::int64_t(n0), s / std::int64_t(n0)}; };
  std::size_t bad = 0;
  for (const auto& [edge, apex] : apexOf) {
    const auto other = apexOf.find({edge.second, edge.first});
    if (other == apexOf.end()) continue;
    const auto a = xy(edge.first), b = xy(edge.second), c = xy(apex), d = xy(other->second);
    if (skipAxisAligned && (a[0] == b[0] || a[1] == b[1])) continue;
    const std::int64_t ax = a[0] - d[0], ay = a[1] - d[1], bx = b[0] - d[0], by = b[1] - d[1], cx = c[0] - d[0],
                       cy = c[1] - d[1];
    const __int128 det = ax * (__int128(by) * (cx * cx + cy * cy) - __int128(bx * bx + by * by) * cy) -
                         ay * (__int128(bx) * (cx * cx + cy * cy) - __int128(bx * bx + by * by) * cx) +
                         __int128(ax * ax + ay * ay) * (bx * cy - by * cx);
    if (det > 0) ++bad;
  }
  return bad;
}

TEST(MeshGreedyInsertion, RandomTerrainStaysWithinEpsilonAndCoversTheRectangle) {
  const std::pair<std::size_t, std::size_t> sizes[] = {{2, 2}, {3, 7}, {40, 25}, {129, 65}, {300, 200}}; // the last: 2 × 2 tiles
  unsigned seed = 1;
  for (const auto& [n0, n1] : sizes)
    for (double eps : {0.0, 0.5, 4.0, 25.0}) {
      SCOPED_TRACE(std::to_string(n0) + "x" + std::to_string(n1) + " eps " + std::to_string(eps));
      const LatticeValues h = randomTerrain(n0, n1, seed++, 2.0);
      InsertionSettings s;
      s.epsilon = eps;
      const TerrainMesh m = meshTerrainGreedy(h, s);
      EXPECT_LE(maxErrorOf(m, h), eps + 1e-9);
      test::expectCrackFreeRectangle(m.mesh, n0, n1, test::pointParams(m.mesh));
      ASSERT_EQ(m.vertexSample.size(), m.mesh.n_vertices());
      for (const auto v : m.mesh.vertices()) {
        const auto p = m.mesh.point(v);
        ASSERT_EQ(m.vertexSample[std::size_t(v.idx())], std::int32_t(p[0]) + std::int32_t(n0) * std::int32_t(p[1]));
        ASSERT_EQ(p[2], h.values[std::size_t(m.vertexSample[std::size_t(v.idx())])]);
      }
    }
}

TEST(MeshGreedyInsertion, ExactAtZeroEpsilonKeepsEveryNonPlanarSample) {
  const LatticeValues h = randomTerrain(33, 17, 7, 5.0);
  const GreedyTriangulation g = greedyInsertion(h, 0.0);
  EXPECT_LE(g.report.maxError, 1e-9);
  EXPECT_EQ(nonDelaunayEdges(g.triangles, h.n0), 0u);
}

TEST(MeshGreedyInsertion, DemStaysWithinEpsilonAtEveryThreshold) {
  const LatticeValues h = demHeights();
  std::size_t previous = std::numeric_limits<std::size_t>::max();
  for (double eps : {1.0, 2.0, 5.0, 10.0, 20.0}) {
    SCOPED_TRACE("eps " + std::to_string(eps));
    InsertionSettings s;
    s.epsilon = eps;
    const TerrainMesh m = meshTerrainGreedy(h, s);
    const double err = maxErrorOf(m, h);
    EXPECT_LE(err, eps + 1e-9);
    EXPECT_GT(err, 0.5 * eps); // not over-refined
    EXPECT_LT(m.mesh.n_faces(), previous);
    previous = m.mesh.n_faces();
    test::expectCrackFreeRectangle(m.mesh, h.n0, h.n1, test::pointParams(m.mesh));
  }
}

TEST(MeshGreedyInsertion, TriangulationIsDelaunayInEachTileAndTheTilesMeet) {
  const LatticeValues h = demHeights();
  const GreedyTriangulation g = greedyInsertion(h, 5.0);
  EXPECT_GT(g.report.flips, 0u);
  EXPECT_EQ(nonDelaunayEdges(g.triangles, h.n0, true), 0u);
  for (const LatticeTriangle& t : g.triangles) EXPECT_EQ(t.cell, -1);
  // twins are mutual and reversed, and only the grid's border has none: the tiles meet
  const std::int32_t n0 = std::int32_t(h.n0), x1 = n0 - 1, y1 = std::int32_t(h.n1) - 1;
  ASSERT_EQ(g.twins.size(), 3 * g.triangles.size());
  for (std::size_t e = 0; e < g.twins.size(); ++e) {
    const LatticeTriangle& t = g.triangles[e / 3];
    const std::int32_t u = t.v[e % 3], w = t.v[(e + 1) % 3], f = g.twins[e];
    if (f < 0) {
      const bool border = (u % n0 == w % n0 && (u % n0 == 0 || u % n0 == x1)) ||
                          (u / n0 == w / n0 && (u / n0 == 0 || u / n0 == y1));
      EXPECT_TRUE(border) << "open edge " << u << " → " << w;
      continue;
    }
    EXPECT_EQ(g.twins[std::size_t(f)], std::int32_t(e));
    const LatticeTriangle& o = g.triangles[std::size_t(f) / 3];
    EXPECT_EQ(o.v[std::size_t(f) % 3], w);
    EXPECT_EQ(o.v[(std::size_t(f) + 1) % 3], u);
  }
  EXPECT_GT(g.seamColumn, 0);
}

TEST(MeshGreedyInsertion, SameTrianglesForAnyThreadCountAndRun) {
  const LatticeValues h = demHeights();
  const GreedyTriangulation a = greedyInsertion(h, 2.0), b = greedyInsertion(h, 2.0), c = greedyInsertion(h, 2.0, 0, 1);
  for (const GreedyTriangulation* o : {&b, &c}) {
    ASSERT_EQ(a.triangles.size(), o->triangles.size());
    for (std::size_t t = 0; t < a.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(a.triangles[t].v[k], o->triangles[t].v[k]);
    EXPECT_EQ(a.report.flips, o->report.flips);
  }
}

TEST(MeshGreedyInsertion, PlaneNeedsOnlyTheTwoCornerTriangles) {
  LatticeValues h{50, 30, 1, std::vector<double>(1500)};
  for (std::size_t y = 0; y < 30; ++y)
    for (std::size_t x = 0; x < 50; ++x) h.values[x + 50 * y] = 3.0 * double(x) - 2.0 * double(y) + 7.0;
  const GreedyTriangulation g = greedyInsertion(h, 0.0);
  EXPECT_EQ(g.triangles.size(), 2u);
  EXPECT_EQ(g.report.insertions, 0u);
}

TEST(MeshGreedyInsertion, BudgetAndRelativeTargets) {
  const LatticeValues h = demHeights();
  InsertionSettings s;
  s.target = ErrorTarget::TriangleBudget;
  s.maxTriangles = 5000;
  const TerrainMesh b = meshTerrainGreedy(h, s);
  EXPECT_LE(b.mesh.n_faces(), 5000u);
  EXPECT_GT(b.mesh.n_faces(), 4900u);
  test::expectCrackFreeRectangle(b.mesh, h.n0, h.n1, test::pointParams(b.mesh));
  s.target = ErrorTarget::RelativeToRange;
  s.epsilon = 0.01;
  const TerrainMesh r = meshTerrainGreedy(h, s);
  EXPECT_DOUBLE_EQ(r.epsilon, 0.01 * (1076.0 - 236.0));
  EXPECT_LE(maxErrorOf(r, h), r.epsilon + 1e-9);
}

TEST(MeshGreedyInsertion, SimplifyKeepsTheGuaranteeWithFewerTriangles) {
  const LatticeValues h = demHeights();
  InsertionSettings s;
  s.epsilon = 10.0;
  const TerrainMesh plain = meshTerrainGreedy(h, s);
  s.simplify = true;
  const TerrainMesh m = meshTerrainGreedy(h, s);
  EXPECT_LE(m.mesh.n_faces(), plain.mesh.n_faces());
  EXPECT_LE(maxErrorOf(m, h), 10.0 + 1e-9);
  test::expectCrackFreeRectangle(m.mesh, h.n0, h.n1, test::pointParams(m.mesh));
}

TEST(MeshGreedyInsertion, NoDataVerticesAreFlagged) {
  LatticeValues h = randomTerrain(40, 30, 3, 1.0);
  std::vector<std::uint8_t> mask(h.values.size(), 0);
  for (std::size_t y = 0; y < 12; ++y)
    for (std::size_t x = 0; x < 15; ++x) mask[x + 40 * y] = 1;
  InsertionSettings s;
  s.epsilon = 0.5;
  const TerrainMesh m = meshTerrainGreedy(h, s, mask);
  ASSERT_EQ(m.vertexNoData.size(), m.mesh.n_vertices());
  std::size_t flagged = 0;
  for (std::size_t v = 0; v < m.vertexNoData.size(); ++v) {
    EXPECT_EQ(m.vertexNoData[v], mask[std::size_t(m.vertexSample[v])]);
    flagged += m.vertexNoData[v];
  }
  EXPECT_GT(flagged, 0u);
  const std::vector<std::uint8_t> drop = noDataFaces(m.mesh, m.vertexNoData);
  EXPECT_GT(std::count(drop.begin(), drop.end(), std::uint8_t(1)), 0);
}

TEST(MeshGreedyInsertion, RejectsBadInput) {
  const LatticeValues h = randomTerrain(5, 5, 1, 1.0);
  EXPECT_THROW(greedyInsertion(h, -1.0), InvalidArgument);
  EXPECT_THROW(greedyInsertion(h, 1.0, 1), InvalidArgument);
  EXPECT_THROW(greedyInsertion(LatticeValues{1, 5, 1, std::vector<double>(5)}, 1.0), InvalidArgument);
  EXPECT_THROW(greedyInsertion(LatticeValues{5, 5, 1, std::vector<double>(3)}, 1.0), InvalidArgument);
  InsertionSettings s;
  s.constraints.push_back(constraint::Polyline{});
  EXPECT_THROW(meshTerrainGreedy(h, s), InvalidArgument);
}

TEST(MeshGreedyInsertion, LatticeNearPolylinesMarksTheCornersOfTheCellsItCrosses) {
  constraint::Polyline p;
  p.coords = {2.5, 3.5, 6.5, 3.5};
  p.values = {0.0, 0.0};
  p.width = 0.0;
  const std::vector<std::uint8_t> m = latticeNearPolylines(10, 8, {p});
  for (std::size_t y = 0; y < 8; ++y)
    for (std::size_t x = 0; x < 10; ++x)
      EXPECT_EQ(m[x + 10 * y], (x >= 2 && x <= 7 && (y == 3 || y == 4)) ? 1 : 0) << x << ", " << y;
  p.rank = 3;
  EXPECT_THROW(latticeNearPolylines(10, 8, {p}), InvalidArgument);
}

// Constraint polylines with the greedy mesher (no quadtree fallback): the lattice around them
// stays, their own (off-lattice) vertices are in the mesh with their values, every sample within
// ε, a crack-free rectangle, and the same triangles for any thread count.
TEST(MeshGreedyInsertion, ConstraintPolylinesKeepTheirLatticeAndVertices) {
  const LatticeValues h = demHeights();
  constraint::Polyline p;
  p.coords = {10.3, 20.7, 150.5, 120.25, 200.0, 100.0, 300.1, 40.9, 390.6, 300.4};
  for (std::size_t i = 0; i < 5; ++i) // lossless values: the nearest sample's height
    p.values.push_back(h.values[std::size_t(std::lround(p.coords[2 * i])) + h.n0 * std::size_t(std::lround(p.coords[2 * i + 1]))]);
  p.width = 1.0;
  InsertionSettings s;
  s.target = ErrorTarget::Absolute;
  s.epsilon = 5.0;
  s.simplify = true;
  s.constraints = {p};
  const TerrainMesh m = meshTerrainGreedy(h, s);
  EXPECT_LE(maxErrorOf(m, h), 5.0 + 1e-9);
  test::expectCrackFreeRectangle(m.mesh, h.n0, h.n1, test::pointParams(m.mesh));
  const std::vector<std::uint8_t> forced = latticeNearPolylines(h.n0, h.n1, s.constraints);
  std::vector<std::uint8_t> isVertex(h.n0 * h.n1, 0);
  std::size_t extras = 0;
  for (std::int32_t sample : m.vertexSample) {
    if (sample >= 0) isVertex[std::size_t(sample)] = 1;
    else ++extras;
  }
  std::size_t missing = 0, forcedCount = 0;
  for (std::size_t i = 0; i < forced.size(); ++i) {
    forcedCount += forced[i];
    if (forced[i] && !isVertex[i]) ++missing;
  }
  EXPECT_GT(forcedCount, 400u);
  EXPECT_EQ(missing, 0u) << "lattice vertices within the width removed or never inserted";
  EXPECT_EQ(extras, 4u); // the off-lattice vertices (200, 100) is a sample: its value overrides
  const auto value = findValueProperty(m.mesh);
  for (std::size_t i = 0; i < 5; ++i) {
    bool found = false;
    for (const auto v : m.mesh.vertices()) {
      const auto& q = m.mesh.point(v);
      if (std::abs(q[0] - p.coords[2 * i]) < 1e-12 && std::abs(q[1] - p.coords[2 * i + 1]) < 1e-12) {
        found = true;
        EXPECT_EQ(q[2], p.values[i]);
        EXPECT_EQ(m.mesh.property(value, v), p.values[i]);
      }
    }
    EXPECT_TRUE(found) << "polyline vertex " << i;
  }
  // fewer triangles than the quadtree with the same constraints
  EXPECT_LT(m.mesh.n_faces(), meshTerrain(h, s).mesh.n_faces());
  const GreedyTriangulation one = greedyInsertion(h, 5.0, 0, 1, true, &forced), two = greedyInsertion(h, 5.0, 0, 2, true, &forced);
  ASSERT_EQ(one.triangles.size(), two.triangles.size());
  for (std::size_t t = 0; t < one.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(one.triangles[t].v[k], two.triangles[t].v[k]);
  std::vector<std::uint8_t> wrongSize(7, 1);
  EXPECT_THROW(greedyInsertion(h, 5.0, 0, 0, true, &wrongSize), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
