// SPDX-License-Identifier: AGPL-3.0-or-later
// The B-spline restricted to lattice edges: the edge polynomials equal pointwise evaluation of
// the field, on all 7 directions, including the domain's last lattice planes and coarser levels.
#include "splinewave/implicit/lattice_edge_spline.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/grid_isosurface.hpp"
#include "splinewave/implicit/interpolating_field.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace splinewave::implicit {
namespace {

TEST(LatticeEdgeSpline, EdgePolynomialsMatchPointwiseEvaluation) {
  const std::vector<std::size_t> dims = {11, 9, 10};
  grid::NdArray samples(dims);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& v : samples.data) v = u(rng);
  const auto plan = wavelet::planTransform(dims, 4);
  const auto pyramid = wavelet::forwardTransform(samples, plan);
  for (int level : {plan.layout.levels, 0}) {
    const auto field = wavelet::fieldAtLevel(pyramid, plan, level);
    const LatticeEdgeSpline spline(field, {dims[0], dims[1], dims[2]});
    double worst = 0.0;
    for (int trial = 0; trial < 300; ++trial) {
      const unsigned dir = 1 + unsigned(trial % 7);
      std::array<std::size_t, 3> p{};
      for (std::size_t a = 0; a < 3; ++a) {
        const std::size_t limit = dims[a] - ((dir >> a) & 1u); // the edge stays inside
        p[a] = (trial % 5 == 0) ? limit - 1 : std::size_t(rng() % limit);
      }
      double coeffs[LatticeEdgeSpline::kMaxDegree + 1];
      const int degree = spline.edgePolynomial(p, dir, coeffs);
      EXPECT_EQ(degree, 3 * __builtin_popcount(dir));
      for (double t : {0.0, 0.3, 0.77, 1.0}) {
        double g = 0.0;
        for (int d = degree; d >= 0; --d) g = g * t + coeffs[d];
        const double x[3] = {double(p[0]) + t * (dir & 1), double(p[1]) + t * ((dir >> 1) & 1),
                             double(p[2]) + t * ((dir >> 2) & 1)};
        worst = std::max(worst, std::abs(g - field.value(x)));
      }
    }
    EXPECT_LT(worst, 1e-12) << "level " << level;
  }
}

TEST(LatticeEdgeSpline, CrossingSolvesTheEdgeEquation) {
  // A cubic along x: the crossing of f = 0.2 matches the closed-form root.
  const double coeffs[4] = {1.0, -1.5, 0.2, 0.1}; // g(t) = 1 − 1.5t + 0.2t² + 0.1t³
  const double t = polynomialCrossing(coeffs, 3, true, 0.2);
  const double g = 1.0 - 1.5 * t + 0.2 * t * t + 0.1 * t * t * t;
  EXPECT_NEAR(g, 0.2, 1e-13);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 1.0);
  // Rising from an exterior start: g(t) = 0.1 + 0.5t crosses 0.3 at t = 0.4.
  const double rising[2] = {0.1, 0.5};
  EXPECT_NEAR(polynomialCrossing(rising, 1, false, 0.3), 0.4, 1e-13);
}

TEST(LatticeEdgeSpline, LinearSplineGivesLinearCrossingsOnAxisEdges) {
  // Order 2: along a lattice axis the tensor-product spline is the linear interpolant, so the
  // B-spline isosurface's axis-edge vertices are those of linear marching tetrahedra.
  const std::vector<std::size_t> dims = {9, 8, 10};
  grid::NdArray samples(dims);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double& v : samples.data) v = u(rng);
  const auto field = interpolatingField(samples, 2);
  const IndexedSurface spline = gridIsosurface(samples, &field, 0.5, Method::BSpline);
  const IndexedSurface linear = gridIsosurface(samples, nullptr, 0.5, Method::Linear);
  ASSERT_EQ(spline.points.size(), linear.points.size());
  std::size_t axisVertices = 0;
  for (std::size_t i = 0; i < spline.points.size(); ++i) {
    int fractional = 0;
    for (double c : spline.points[i]) fractional += c != std::floor(c);
    if (fractional != 1) continue;
    ++axisVertices;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(spline.points[i][std::size_t(k)], linear.points[i][std::size_t(k)], 1e-12);
  }
  EXPECT_GT(axisVertices, 50u);
}

TEST(LatticeEdgeSpline, RejectsTwoDimensionalFields) {
  grid::NdArray samples({6, 6}, 1.0);
  const auto plan = wavelet::planTransform({6, 6}, 4);
  const auto field = wavelet::fieldAtLevel(wavelet::forwardTransform(samples, plan), plan, plan.layout.levels);
  EXPECT_THROW(LatticeEdgeSpline(field, {6, 6, 2}), InvalidArgument);
}

} // namespace
} // namespace splinewave::implicit
