// SPDX-License-Identifier: AGPL-3.0-or-later
// Local oracle (paper §2.3): support boxes, box–ellipsoid distances, weights, and the
// "electronic magnifying glass" effect on the reconstruction inside a region.
#include "splinewave/oracle/local_oracle.hpp"

#include "splinewave/error.hpp"
#include "splinewave/oracle/greedy_oracle.hpp"
#include "splinewave/wavelet/channel_layout.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include "core/oracle/oracle_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <vector>

namespace splinewave::oracle {
namespace {


using namespace splinewave::oracle::testing;


/// RMSE of the reconstruction (all channels) inside the region's ellipse, over the samples.
double rmseInside(const grid::NdArray& samples, const wavelet::Pyramid& kept, const wavelet::TransformPlan& plan,
                  const Region& r) {
  const grid::NdArray rec = wavelet::inverseTransform(kept, plan, plan.layout.levels);
  const double co = std::cos(r.rotation[0]), si = std::sin(r.rotation[0]);
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t y = 0; y < samples.dims[1]; ++y)
    for (std::size_t x = 0; x < samples.dims[0]; ++x) {
      const double dx = double(x) - r.center[0], dy = double(y) - r.center[1];
      const double u = co * dx + si * dy, v = -si * dx + co * dy; // Rᵀ (p − c)
      if ((u / r.semiAxes[0]) * (u / r.semiAxes[0]) + (v / r.semiAxes[1]) * (v / r.semiAxes[1]) > 1.0) continue;
      const std::size_t i = x + samples.dims[0] * y;
      sum += (rec.data[i] - samples.data[i]) * (rec.data[i] - samples.data[i]);
      ++n;
    }
  EXPECT_GT(n, 30u);
  return std::sqrt(sum / double(n));
}

TEST(LocalOracle, LocalRegionLowersErrorInsideTenfold) {
  const std::vector<std::size_t> dims = {200, 150};
  const grid::NdArray samples = smoothNoisyField(dims, 0.05, 11);
  Region region;
  region.center = {140.0, 60.0};
  region.semiAxes = {8.0, 5.0};
  region.rotation = {0.5};
  region.falloff = 0.5;
  for (const int levels : {-1, 4, 5}) {
    const auto plan = wavelet::planTransform(dims, 4, levels);
    const auto pyr = wavelet::forwardTransform(samples, plan);
    const Weights weights(pyr.layout, plan.finestIntervals(), {region});
    const std::size_t total = pyr.layout.coefficientCount();
    const std::size_t keep = total / 20; // 5 %
    for (const bool greedy : {true, false}) {
      SCOPED_TRACE(::testing::Message() << (greedy ? "greedy" : "magnitude") << ", M = " << plan.layout.levels);
      const auto plain = greedy ? greedyOrder(pyr) : magnitudeOrder(pyr);
      const auto local = greedy ? greedyOrder(pyr, &weights) : magnitudeOrder(pyr, &weights);
      auto keptPlain = pyr, keptLocal = pyr;
      applyRejections(keptPlain, plain, rejectionsForCount(plain, keep, total));
      applyRejections(keptLocal, local, rejectionsForCount(local, keep, total));
      const double errPlain = rmseInside(samples, keptPlain, plan, region);
      const double errLocal = rmseInside(samples, keptLocal, plan, region);
      EXPECT_LE(10.0 * errLocal, errPlain) << "inside RMSE " << errLocal << " with region, " << errPlain << " without";
    }
  }
}

TEST(LocalOracle, SupportReachingIntoRegionCountsAsInside) {
  // 1-D: region [60, 68], hard edge. Every coefficient whose support overlaps it has weight
  // strength, including ones whose support centre lies well outside.
  const auto plan = wavelet::planTransform({129}, 4);
  const SupportBoxes boxes(plan.layout, plan.finestIntervals());
  Region region;
  region.center = {64.0};
  region.semiAxes = {4.0};
  region.falloff = 0.0;
  region.strength = 1e6;
  const Weights weights(plan.layout, plan.finestIntervals(), {region});
  const wavelet::ChannelLayout layout(plan.layout);
  std::size_t tails = 0;
  for (std::size_t i = layout.channelBegin(1); i < layout.size(); ++i) {
    double lo, hi;
    boxes.box(i, &lo, &hi);
    const bool overlaps = hi >= 60.0 && lo <= 68.0;
    EXPECT_EQ(weights[i], overlaps ? 1e6 : 1.0) << "coefficient " << i << " support [" << lo << ", " << hi << "]";
    const double centre = 0.5 * (lo + hi);
    if (overlaps && (centre < 60.0 || centre > 68.0)) ++tails;
  }
  EXPECT_GT(tails, 4u);

  // 2-D with a Gaussian falloff: a support box touching the region gets the full strength, a box
  // at distance 2σ gets 1 + (s − 1)·e^{−2}.
  Region r2;
  r2.center = {0.0, 0.0};
  r2.semiAxes = {5.0, 5.0};
  r2.falloff = 1.5;
  const double touchLo[2] = {4.0, -1.0}, touchHi[2] = {9.0, 1.0};
  EXPECT_EQ(distanceToRegion(r2, touchLo, touchHi), 0.0);
  const double nearLo[2] = {8.0, -1.0}, nearHi[2] = {12.0, 1.0};
  EXPECT_NEAR(distanceToRegion(r2, nearLo, nearHi), 3.0, 1e-6);
}

TEST(LocalOracle, SupportBoxesMatchKnotsAndWaveletColumns) {
  const auto plan = wavelet::planTransform({129}, 4, 3); // n_0 = 16, n_M = 128
  const SupportBoxes boxes(plan.layout, plan.finestIntervals());
  // Level-0 scaling function 0 covers [0, 1/16]·128 = [0, 8]; an interior one [ (i−3)/16, (i+1)/16 ].
  const auto& s0 = boxes.axisIntervals(0, 0, false);
  EXPECT_DOUBLE_EQ(s0[0].lo, 0.0);
  EXPECT_DOUBLE_EQ(s0[0].hi, 8.0);
  EXPECT_DOUBLE_EQ(s0[5].lo, 16.0);
  EXPECT_DOUBLE_EQ(s0[5].hi, 48.0);
  // Wavelets of level j: interior supports are 2k − 1 = 7 level-j intervals long; boundary
  // wavelet i = 0 … k − 2 spans [0, (k + i)/n_j].
  for (int j = 0; j < 3; ++j) {
    const auto& w = boxes.axisIntervals(0, j, true);
    const double h = 128.0 / double(16 << j);
    for (std::size_t i = 0; i + 1 < 4; ++i) {
      EXPECT_DOUBLE_EQ(w[i].lo, 0.0);
      EXPECT_NEAR(w[i].hi, double(4 + i) * h, 1e-12);
    }
    const std::size_t m = w.size() / 2;
    EXPECT_NEAR(w[m].hi - w[m].lo, 7.0 * h, 1e-12);
    EXPECT_NEAR(w[m].lo, (double(m) - 3.0) * h, 1e-12);
  }
}

TEST(LocalOracle, DistanceFollowsRotation) {
  // An ellipse with semi-axes (10, 1) rotated by 90° lies along axis 1.
  Region r;
  r.center = {0.0, 0.0};
  r.semiAxes = {10.0, 1.0};
  r.rotation = {std::numbers::pi / 2};
  const double alongLo[2] = {-0.5, 8.0}, alongHi[2] = {0.5, 9.0};
  EXPECT_EQ(distanceToRegion(r, alongLo, alongHi), 0.0);
  const double sideLo[2] = {2.0, -0.5}, sideHi[2] = {3.0, 0.5};
  EXPECT_NEAR(distanceToRegion(r, sideLo, sideHi), 1.0, 1e-6);
  // 3-D, Euler z rotation of 90°: semi-axis 0 along y.
  Region r3;
  r3.center = {0.0, 0.0, 0.0};
  r3.semiAxes = {10.0, 1.0, 1.0};
  r3.rotation = {std::numbers::pi / 2, 0.0, 0.0};
  const double lo3[3] = {-0.2, 9.0, -0.2}, hi3[3] = {0.2, 9.5, 0.2};
  EXPECT_EQ(distanceToRegion(r3, lo3, hi3), 0.0);
  const double far3[3] = {3.0, -0.2, -0.2}, farHi3[3] = {4.0, 0.2, 0.2};
  EXPECT_NEAR(distanceToRegion(r3, far3, farHi3), 2.0, 1e-6);
  // A box diagonal to a circle: distance from the corner.
  Region c;
  c.center = {0.0, 0.0};
  c.semiAxes = {1.0, 1.0};
  const double dLo[2] = {3.0, 4.0}, dHi[2] = {5.0, 6.0};
  EXPECT_NEAR(distanceToRegion(c, dLo, dHi), 4.0, 1e-6);
  // A rotated thin ellipse whose corner region overlaps a box only off its centre line.
  Region t;
  t.center = {0.0, 0.0};
  t.semiAxes = {10.0, 0.5};
  t.rotation = {std::numbers::pi / 4};
  const double tLo[2] = {4.0, 4.0}, tHi[2] = {6.0, 6.0};
  EXPECT_EQ(distanceToRegion(t, tLo, tHi), 0.0);
}

TEST(LocalOracle, SeveralRegionsTakeTheLargestWeight) {
  const auto plan = wavelet::planTransform({129}, 4);
  Region a, b;
  a.center = {20.0};
  a.semiAxes = {2.0};
  a.strength = 50.0;
  b.center = {100.0};
  b.semiAxes = {2.0};
  b.strength = 1000.0;
  const Weights wa(plan.layout, plan.finestIntervals(), {a});
  const Weights wb(plan.layout, plan.finestIntervals(), {b});
  const Weights both(plan.layout, plan.finestIntervals(), {a, b});
  for (std::size_t i = 0; i < both.size(); ++i) EXPECT_EQ(both[i], std::max(wa[i], wb[i]));
  const Weights none(plan.layout, plan.finestIntervals(), {});
  for (std::size_t i = 0; i < none.size(); ++i) EXPECT_EQ(none[i], 1.0);
}

TEST(LocalOracle, MalformedRegionIsRejected) {
  const auto plan = wavelet::planTransform({40, 30}, 4);
  Region r;
  r.center = {1.0};
  r.semiAxes = {1.0, 1.0};
  EXPECT_THROW(Weights(plan.layout, plan.finestIntervals(), {r}), InvalidArgument);
  r.center = {1.0, 1.0};
  r.semiAxes = {1.0, 0.0};
  EXPECT_THROW(Weights(plan.layout, plan.finestIntervals(), {r}), InvalidArgument);
  r.semiAxes = {1.0, 1.0};
  r.rotation = {0.1, 0.2, 0.3};
  EXPECT_THROW(Weights(plan.layout, plan.finestIntervals(), {r}), InvalidArgument);
  r.rotation = {};
  r.strength = 0.5;
  EXPECT_THROW(Weights(plan.layout, plan.finestIntervals(), {r}), InvalidArgument);
}

} // namespace
} // namespace splinewave::oracle
