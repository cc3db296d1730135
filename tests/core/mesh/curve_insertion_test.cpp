// SPDX-License-Identifier: AGPL-3.0-or-later
// 1-D point insertion (§4.1) on analytic curves and the sample spirals: exact kept sets and the
// ε bound checked independently by re-interpolating every sample.
#include "splinewave/mesh/curve_insertion.hpp"

#include "../test_data.hpp"
#include "splinewave/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace splinewave::mesh {
namespace {

// Largest y-distance of every sample to the polyline through the kept samples.
double yDistanceError(const std::vector<double>& f, const std::vector<std::size_t>& kept) {
  double worst = 0;
  for (std::size_t s = 0; s + 1 < kept.size(); ++s)
    for (std::size_t k = kept[s]; k <= kept[s + 1]; ++k) {
      const double t = double(k - kept[s]) / double(kept[s + 1] - kept[s]);
      worst = std::max(worst, std::abs(f[k] - ((1 - t) * f[kept[s]] + t * f[kept[s + 1]])));
    }
  return worst;
}

TEST(MeshCurveInsertion, VShapeKeepsItsCornerOnly) {
  std::vector<double> f(21);
  for (std::size_t i = 0; i < 21; ++i) f[i] = std::abs(double(i) - 13.0);
  const CurveInsertion r = insertCurvePoints(std::span<const double>(f), 0.1);
  EXPECT_EQ(r.kept, (std::vector<std::size_t>{0, 13, 20}));
  EXPECT_EQ(r.tree.size(), 3u); // root split at 13 into two leaves (Fig. 14)
  EXPECT_EQ(r.tree[0].split, 13u);
  EXPECT_EQ(r.polyline.points.size(), 3u);
  EXPECT_DOUBLE_EQ(r.polyline.points[1][1], 0.0);
  EXPECT_NEAR(r.maxError, 0.0, 1e-12);
}

TEST(MeshCurveInsertion, SpiralSignalStaysWithinEpsilonWithFewerPointsForLargerEpsilon) {
  const grid::Grid g = io::readGrid(splinewave::test::sampleDataPath("curve/spiral.json"));
  std::size_t previous = g.values.size() + 1;
  for (double eps : {1e-4, 1e-3, 1e-2, 1e-1}) {
    const CurveInsertion r = insertCurvePoints(g, eps);
    EXPECT_LE(yDistanceError(g.values, r.kept), eps);
    EXPECT_LE(r.maxError, eps);
    EXPECT_LT(r.kept.size(), previous);
    EXPECT_EQ(r.kept.front(), 0u);
    EXPECT_EQ(r.kept.back(), g.values.size() - 1);
    previous = r.kept.size();
  }
  EXPECT_LT(previous, 100u);
}

TEST(MeshCurveInsertion, ParametricSpiralStaysWithinEpsilonOfTheChords) {
  const grid::Grid g = io::readGrid(splinewave::test::sampleDataPath("curve/spiral_xy.json"));
  ASSERT_EQ(g.dims, (std::vector<std::size_t>{500, 2}));
  const double eps = 0.005;
  const CurveInsertion r = insertCurvePoints(g, eps);
  const std::size_t n = 500;
  // independent check: every sample's distance to the polyline segment it lies between
  double worst = 0;
  for (std::size_t s = 0; s + 1 < r.kept.size(); ++s) {
    const std::size_t a = r.kept[s], b = r.kept[s + 1];
    const double ax = g.values[a], ay = g.values[a + n], ux = g.values[b] - ax, uy = g.values[b + n] - ay;
    for (std::size_t k = a; k <= b; ++k) {
      const double px = g.values[k] - ax, py = g.values[k + n] - ay;
      const double t = std::clamp((px * ux + py * uy) / (ux * ux + uy * uy), 0.0, 1.0);
      worst = std::max(worst, std::hypot(px - t * ux, py - t * uy));
    }
  }
  EXPECT_LE(worst, eps);
  EXPECT_GT(r.kept.size(), 20u); // five turns need many points
  EXPECT_LT(r.kept.size(), 250u);
  EXPECT_DOUBLE_EQ(r.polyline.points.back()[0], g.values[n - 1]);
}

TEST(MeshCurveInsertion, ThreeDimensionalHelixUsesTheZComponent) {
  const std::size_t n = 200;
  std::vector<double> c(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    c[i] = 0.0;                     // x constant
    c[i + n] = 0.0;                 // y constant
    c[i + 2 * n] = std::sin(0.05 * double(i)); // only z varies
  }
  const CurveInsertion r = insertParametricCurvePoints(c, n, 3, 0.01);
  EXPECT_GT(r.kept.size(), 3u); // a 2-D reading of it would keep only the ends
  EXPECT_DOUBLE_EQ(r.polyline.points[1][2], c[r.kept[1] + 2 * n]);
}

TEST(MeshCurveInsertion, RejectsBadArguments) {
  std::vector<double> one{1.0};
  EXPECT_THROW(insertCurvePoints(std::span<const double>(one), 0.1), InvalidArgument);
  std::vector<double> two{1.0, 2.0};
  EXPECT_THROW(insertCurvePoints(std::span<const double>(two), -0.1), InvalidArgument);
  EXPECT_THROW(insertParametricCurvePoints(two, 1, 4, 0.1), InvalidArgument);
  EXPECT_THROW(insertCurvePoints(grid::Grid::filled({4, 4}), 0.1), InvalidArgument);
}

} // namespace
} // namespace splinewave::mesh
