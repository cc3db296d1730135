// SPDX-License-Identifier: AGPL-3.0-or-later
// Isolines (paper §5.1): accuracy of the B-spline search against linear interpolation on an
// analytic field, closed loops, orientation, several τ, degenerate vertex values.
#include "splinewave/implicit/isolines.hpp"

#include "analytic_field.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace splinewave::implicit {
namespace {

double rmsRadiusError(const std::vector<mesh::Polyline3>& lines, const test::GaussianField& g) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& line : lines)
    for (const auto& p : line.points) {
      const double e = g.distance(p.data()) - g.radius(line.value);
      sum += e * e;
      ++n;
    }
  return std::sqrt(sum / double(n));
}

/// Twice the signed area of a closed polyline in (x, y).
double signedArea2(const mesh::Polyline3& line) {
  double a = 0.0;
  for (std::size_t i = 0; i < line.points.size(); ++i) {
    const auto& p = line.points[i];
    const auto& q = line.points[(i + 1) % line.points.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a;
}

class IsolinesOnGaussian : public ::testing::Test {
protected:
  test::GaussianField g = test::gaussianField({64, 64}, {31.3, 32.6}, 9.0);
  mesh::TriMesh grid = mesh::uniformGridTriMesh({64, 64}, g.samples.data);
};

TEST_F(IsolinesOnGaussian, BSplineSearchIsAHundredTimesMoreAccurateThanLinear) {
  const double taus[] = {0.3, 0.5, 0.8};
  const auto spline = extractIsolines(grid, &g.field, taus, Method::BSpline);
  const auto linear = extractIsolines(grid, nullptr, taus, Method::Linear);
  const double eSpline = rmsRadiusError(spline, g), eLinear = rmsRadiusError(linear, g);
  RecordProperty("rms_bspline", std::to_string(eSpline));
  RecordProperty("rms_linear", std::to_string(eLinear));
  std::printf("isoline RMS distance: bspline %.3g, linear %.3g (ratio %.0f)\n", eSpline, eLinear, eLinear / eSpline);
  EXPECT_GT(eLinear, 1e-5); // the baseline really is worse (the test cannot pass vacuously)
  EXPECT_LT(eSpline * 100.0, eLinear);
}

TEST_F(IsolinesOnGaussian, OneClosedCounterClockwiseLoopPerTau) {
  const double taus[] = {0.2, 0.6};
  const auto lines = extractIsolines(grid, &g.field, taus);
  ASSERT_EQ(lines.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(lines[i].closed);
    EXPECT_EQ(lines[i].value, taus[i]);
    // The interior (f > τ, the disc around the maximum) is on the left: counter-clockwise, and
    // the enclosed area is close to π r².
    const double r = g.radius(taus[i]);
    EXPECT_NEAR(0.5 * signedArea2(lines[i]), M_PI * r * r, 0.01 * M_PI * r * r);
    for (const auto& p : lines[i].points) EXPECT_EQ(p[2], taus[i]);
  }
}

TEST_F(IsolinesOnGaussian, OpenPolylinesEndOnTheBoundary) {
  // Shift the Gaussian's level set out of the domain on one side: τ small enough that the circle
  // (radius ≈ 40) leaves the 64 × 64 grid.
  const double taus[] = {0.0001};
  const auto lines = extractIsolines(grid, &g.field, taus);
  ASSERT_FALSE(lines.empty());
  for (const auto& line : lines) {
    ASSERT_FALSE(line.closed);
    for (const auto* p : {&line.points.front(), &line.points.back()}) {
      const bool onBorder = (*p)[0] < 1e-9 || (*p)[1] < 1e-9 || (*p)[0] > 63 - 1e-9 || (*p)[1] > 63 - 1e-9;
      EXPECT_TRUE(onBorder) << (*p)[0] << ", " << (*p)[1];
    }
  }
}

TEST(Isolines, VertexValuesEqualToTauCountAsExterior) {
  // A pyramid of integers: many vertices sit exactly on τ = 2. They are exterior, so the isoline
  // passes around the plateau of values > 2 and stays one closed loop.
  const std::size_t n = 9;
  std::vector<double> values(n * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i)
      values[i + n * j] = 4.0 - std::max(std::abs(double(i) - 4.0), std::abs(double(j) - 4.0));
  const mesh::TriMesh grid = mesh::uniformGridTriMesh({n, n}, values);
  const double taus[] = {2.0};
  const auto lines = extractIsolines(grid, nullptr, taus, Method::Linear);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].closed);
  // Every crossing of the linear interpolant lies on the ring of value-2 vertices.
  for (const auto& p : lines[0].points) EXPECT_NEAR(std::max(std::abs(p[0] - 4.0), std::abs(p[1] - 4.0)), 2.0, 1e-12);
}

TEST(Isolines, BSplineNeedsATwoDimensionalField) {
  const mesh::TriMesh grid = mesh::uniformGridTriMesh({3, 3}, std::vector<double>(9, 1.0));
  const double taus[] = {0.5};
  EXPECT_THROW(extractIsolines(grid, nullptr, taus, Method::BSpline), InvalidArgument);
  EXPECT_TRUE(extractIsolines(grid, nullptr, taus, Method::Linear).empty());
}

} // namespace
} // namespace splinewave::implicit
