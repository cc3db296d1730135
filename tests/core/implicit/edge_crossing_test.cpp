// SPDX-License-Identifier: AGPL-3.0-or-later
// The crossing on one edge (paper §5.1 "binary search along the edge"): exactness on the spline,
// robustness when the ends disagree with the field, the linear baseline, method names.
#include "splinewave/implicit/edge_crossing.hpp"

#include "analytic_field.hpp"
#include "splinewave/error.hpp"

#include <gtest/gtest.h>

namespace splinewave::implicit {
namespace {

TEST(EdgeCrossing, BSplineCrossingLiesOnTheLevelSetOfTheSpline) {
  const auto g = test::gaussianField({20, 20}, {9.3, 10.1}, 4.0);
  const double tau = 0.5;
  const double p0[2] = {9.0, 10.0}, p1[2] = {17.0, 13.0}; // from the maximum outward
  const double t = bsplineCrossing(g.field, p0, p1, true, tau);
  const double x[2] = {p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1])};
  EXPECT_NEAR(g.field.value(x), tau, 1e-12);
  // The same crossing from the other end.
  const double back = bsplineCrossing(g.field, p1, p0, false, tau);
  EXPECT_NEAR(1.0 - back, t, 1e-11);
}

TEST(EdgeCrossing, StaysInTheEdgeWhenTheFieldDisagreesWithTheClassification) {
  const auto g = test::gaussianField({10, 10}, {4.5, 4.5}, 2.0);
  const double p0[2] = {0.0, 0.0}, p1[2] = {1.0, 0.0}; // both far below τ = 0.9
  const double t = bsplineCrossing(g.field, p0, p1, true, 0.9);
  EXPECT_GE(t, 0.0);
  EXPECT_LE(t, 1.0);
}

TEST(EdgeCrossing, LinearInterpolatesTheEndValues) {
  EXPECT_DOUBLE_EQ(linearCrossing(0.0, 4.0, 1.0), 0.25);
  EXPECT_DOUBLE_EQ(linearCrossing(4.0, 0.0, 1.0), 0.75);
  EXPECT_DOUBLE_EQ(linearCrossing(2.0, 2.0, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(linearCrossing(3.0, 2.0, 2.0), 1.0); // a vertex on τ: the crossing is that vertex
}

TEST(EdgeCrossing, MethodNamesRoundTrip) {
  for (Method m : {Method::BSpline, Method::Linear, Method::MarchingCubes}) EXPECT_EQ(parseMethod(methodName(m)), m);
  EXPECT_THROW(parseMethod("cubic"), InvalidArgument);
}

} // namespace
} // namespace splinewave::implicit
