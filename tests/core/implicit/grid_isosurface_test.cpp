// SPDX-License-Identifier: AGPL-3.0-or-later
// Full-resolution isosurfaces (paper §5.2): accuracy of the B-spline crossings against marching
// cubes on an analytic sphere, orientation, watertightness, agreement with the TetMesh path.
#include "splinewave/implicit/grid_isosurface.hpp"

#include "analytic_field.hpp"
#include "splinewave/error.hpp"
#include "splinewave/implicit/marching_tetrahedra.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"
#include "surface_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace splinewave::implicit {
namespace {

double rmsRadiusError(const IndexedSurface& s, const test::GaussianField& g, double tau) {
  double sum = 0.0;
  for (const auto& p : s.points) {
    const double e = g.distance(p.data()) - g.radius(tau);
    sum += e * e;
  }
  return std::sqrt(sum / double(s.points.size()));
}

class SphereField : public ::testing::Test {
protected:
  static void SetUpTestSuite() { g = new test::GaussianField(test::gaussianField({64, 64, 64}, {31.4, 32.3, 30.8}, 11.0)); }
  static void TearDownTestSuite() { delete g; }
  static test::GaussianField* g;
};
test::GaussianField* SphereField::g = nullptr;

TEST_F(SphereField, BSplineVerticesAreAHundredTimesCloserThanMarchingCubes) {
  const double tau = 0.4;
  const IndexedSurface spline = gridIsosurface(g->samples, &g->field, tau, Method::BSpline);
  const IndexedSurface linear = gridIsosurface(g->samples, nullptr, tau, Method::Linear);
  const IndexedSurface mc = gridIsosurface(g->samples, nullptr, tau, Method::MarchingCubes);
  const double eSpline = rmsRadiusError(spline, *g, tau), eLinear = rmsRadiusError(linear, *g, tau),
               eMc = rmsRadiusError(mc, *g, tau);
  std::printf("isosurface RMS vertex error: bspline %.3g, linear MT %.3g, MC %.3g; triangles %zu / %zu / %zu\n",
              eSpline, eLinear, eMc, spline.triangles.size(), linear.triangles.size(), mc.triangles.size());
  EXPECT_GT(eMc, 1e-4);
  EXPECT_LT(eSpline * 100.0, eMc);
  EXPECT_LT(eSpline * 100.0, eLinear);
  // Same topology for the two marching-tetrahedra variants (same edges crossed).
  EXPECT_EQ(spline.points.size(), linear.points.size());
  EXPECT_EQ(spline.triangles.size(), linear.triangles.size());
}

TEST_F(SphereField, BSplineCubesHaveTheTopologyOfMarchingCubesAndTheSplinesPrecision) {
  const double tau = 0.4;
  const IndexedSurface cubes = gridIsosurface(g->samples, &g->field, tau, Method::BSplineCubes);
  const IndexedSurface mc = gridIsosurface(g->samples, nullptr, tau, Method::MarchingCubes);
  const IndexedSurface tets = gridIsosurface(g->samples, &g->field, tau, Method::BSpline);
  EXPECT_EQ(cubes.points.size(), mc.points.size());
  EXPECT_EQ(cubes.triangles, mc.triangles);
  const double eCubes = rmsRadiusError(cubes, *g, tau), eMc = rmsRadiusError(mc, *g, tau),
               eTets = rmsRadiusError(tets, *g, tau);
  std::printf("RMS vertex error: bspline-mc %.3g, bspline %.3g, mc %.3g\n", eCubes, eTets, eMc);
  EXPECT_LT(eCubes * 100.0, eMc);
  double worst = 0.0;
  for (const auto& p : cubes.points) worst = std::max(worst, std::abs(g->field.value(p) - tau));
  EXPECT_LT(worst, 1e-11);
}

TEST_F(SphereField, BSplineVerticesLieOnTheSplineLevelSet) {
  const double tau = 0.3;
  const IndexedSurface s = gridIsosurface(g->samples, &g->field, tau, Method::BSpline);
  ASSERT_FALSE(s.points.empty());
  double worst = 0.0;
  for (const auto& p : s.points) worst = std::max(worst, std::abs(g->field.value(p) - tau));
  EXPECT_LT(worst, 1e-11); // |∇f| ≈ 0.05 per sample here: a position error ≪ 1e-9 of a cell
}

TEST_F(SphereField, SurfacesAreClosedAndNormalsPointTowardDecreasingF) {
  const double tau = 0.55;
  for (Method m : {Method::BSpline, Method::Linear, Method::MarchingCubes, Method::BSplineCubes}) {
    const IndexedSurface s = gridIsosurface(g->samples, &g->field, tau, m);
    EXPECT_EQ(test::unmatchedEdges(s), 0u) << methodName(m);
    // f decreases away from the center: −∇f points outward.
    const auto& c = g->center;
    const double along = test::fractionAlong(s, [&](const std::array<double, 3>& p) {
      return std::array<double, 3>{p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    });
    EXPECT_EQ(along, 1.0) << methodName(m);
  }
}

TEST(GridIsosurface, LatticePathEqualsMarchingTetrahedraOnTheKuhnMesh) {
  const auto g = test::gaussianField({14, 12, 13}, {6.3, 5.8, 6.1}, 3.0);
  const mesh::TetMesh tets = mesh::uniformGridTetMesh(g.samples.dims, g.samples.data);
  for (Method m : {Method::BSpline, Method::Linear}) {
    const IndexedSurface fast = gridIsosurface(g.samples, &g.field, 0.45, m);
    const IndexedSurface slow = marchingTetrahedra(tets, &g.field, 0.45, m, 0.0); // the mesh as it is
    ASSERT_EQ(fast.points.size(), slow.points.size());
    ASSERT_EQ(fast.triangles.size(), slow.triangles.size());
    // Every vertex of one has a vertex of the other within 1e-9 (nearest neighbour, brute force).
    double worst = 0.0;
    for (const auto& p : fast.points) {
      double best = 1e300;
      for (const auto& q : slow.points)
        best = std::min(best, std::max({std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])}));
      worst = std::max(worst, best);
    }
    EXPECT_LT(worst, 1e-9) << methodName(m);
  }
}

TEST(GridIsosurface, SameOutputForEveryThreadCount) {
  const auto g = test::gaussianField({23, 19, 29}, {11.3, 9.8, 14.1}, 6.0);
  for (Method m : {Method::BSpline, Method::Linear, Method::MarchingCubes, Method::BSplineCubes}) {
    const IndexedSurface one = gridIsosurface(g.samples, &g.field, 0.4, m, 1);
    ASSERT_GT(one.triangles.size(), 1000u);
    for (unsigned threads : {2u, 3u, 7u}) {
      const IndexedSurface many = gridIsosurface(g.samples, &g.field, 0.4, m, threads);
      EXPECT_EQ(many.points, one.points) << methodName(m) << " " << threads;
      EXPECT_EQ(many.triangles, one.triangles) << methodName(m) << " " << threads;
    }
  }
}

TEST(GridIsosurface, StreamedPiecesJoinToTheReturnedSurface) {
  const auto g = test::gaussianField({23, 19, 29}, {11.3, 9.8, 14.1}, 6.0);
  const double tau = 0.4;
  std::vector<std::uint8_t> inside(g.samples.data.size());
  for (std::size_t i = 0; i < inside.size(); ++i) inside[i] = g.samples.data[i] > tau;
  const std::array<std::size_t, 3> dims{23, 19, 29};
  for (Method m : {Method::BSpline, Method::BSplineCubes}) {
    const IndexedSurface whole = gridIsosurface(g.samples, &g.field, tau, m, 1);
    for (unsigned threads : {1u, 2u, 7u}) {
      IndexedSurface joined;
      std::size_t pieces = 0;
      gridIsosurface(inside, dims, g.field, tau, m,
                     [&](std::span<const std::array<double, 3>> points, std::span<const std::array<std::uint32_t, 3>> tris) {
                       ++pieces;
                       joined.points.insert(joined.points.end(), points.begin(), points.end());
                       for (const auto& t : tris) // only points already given
                         EXPECT_LT(*std::max_element(t.begin(), t.end()), joined.points.size());
                       joined.triangles.insert(joined.triangles.end(), tris.begin(), tris.end());
                     },
                     threads);
      EXPECT_EQ(joined.points, whole.points) << methodName(m) << " " << threads;
      EXPECT_EQ(joined.triangles, whole.triangles) << methodName(m) << " " << threads;
      EXPECT_EQ(pieces, threads == 1 ? 1u : 4u * threads) << "one piece per chunk of layers";
    }
  }
  // What the sink throws stops the extraction and reaches the caller.
  EXPECT_THROW(gridIsosurface(inside, dims, g.field, tau, Method::BSpline,
                              [](auto, auto) { throw FileError("x.obj", "disk full"); }, 3),
               FileError);
}

// Planes across each axis: rows of constant flags that differ from their neighbours (f = y, f = z)
// and rows with one change (f = x) — the trimmed cube walk must still visit every crossed cube.
// Marching cubes gives two triangles per cube of the crossed layer, every vertex used.
TEST(GridIsosurface, AxisPlanesCrossEveryCubeOfTheirLayer) {
  const std::size_t n[3] = {13, 11, 9};
  for (std::size_t axis = 0; axis < 3; ++axis) {
    grid::NdArray values({n[0], n[1], n[2]});
    for (std::size_t k = 0; k < n[2]; ++k)
      for (std::size_t j = 0; j < n[1]; ++j)
        for (std::size_t i = 0; i < n[0]; ++i) values.data[i + n[0] * (j + n[1] * k)] = double(axis == 0 ? i : axis == 1 ? j : k);
    for (unsigned threads : {1u, 3u}) {
      const IndexedSurface s = gridIsosurface(values, nullptr, 4.5, Method::MarchingCubes, threads);
      const std::size_t across = (n[0] - 1) * (n[1] - 1) * (n[2] - 1) / (n[axis] - 1);
      EXPECT_EQ(s.triangles.size(), 2 * across) << "axis " << axis;
      std::vector<int> used(s.points.size(), 0);
      for (const auto& t : s.triangles)
        for (std::uint32_t v : t) used.at(v) = 1;
      EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "axis " << axis;
      for (const auto& p : s.points) EXPECT_DOUBLE_EQ(p[axis], 4.5) << "axis " << axis;
    }
  }
}

TEST(GridIsosurface, RejectsFlagsOtherThanZeroOrOne) {
  const auto g = test::gaussianField({9, 8, 7}, {4.0, 3.5, 3.0}, 3.0);
  std::vector<std::uint8_t> inside(9 * 8 * 7, 0);
  inside[100] = 2;
  try {
    (void)gridIsosurface(inside, {9, 8, 7}, g.field, 0.5, Method::BSplineCubes);
    FAIL() << "a flag of 2 was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("flag 100"), std::string::npos) << e.what();
  }
}

TEST(GridIsosurface, RejectsWrongInput) {
  grid::NdArray flat({4, 4}, 0.0);
  EXPECT_THROW(gridIsosurface(flat, nullptr, 0.5, Method::Linear), InvalidArgument);
  grid::NdArray cube({3, 3, 3}, 0.0);
  EXPECT_THROW(gridIsosurface(cube, nullptr, 0.5, Method::BSpline), InvalidArgument);
  EXPECT_TRUE(gridIsosurface(cube, nullptr, 0.5, Method::MarchingCubes).triangles.empty());
}

} // namespace
} // namespace splinewave::implicit
