// SPDX-License-Identifier: AGPL-3.0-or-later
// Choosing a prefix of a rejection order (paper §2.2): by error bound, count and PSNR; applying it.
#include "splinewave/oracle/rejection_order.hpp"

#include "splinewave/oracle/greedy_oracle.hpp"
#include "splinewave/wavelet/channel_layout.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include "core/oracle/oracle_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace splinewave::oracle {
namespace {


using namespace splinewave::oracle::testing;


wavelet::Pyramid testPyramid() {
  const std::vector<std::size_t> dims = {80, 61};
  return wavelet::forwardTransform(smoothNoisyField(dims, 0.05), wavelet::planTransform(dims, 4));
}

TEST(RejectionOrder, RejectionsForErrorStopsAtBound) {
  const auto pyr = testPyramid();
  const auto order = greedyOrder(pyr);
  const double all = order.cumulativeError.back();
  for (double frac : {1e-6, 1e-4, 1e-2, 0.1, 0.5}) {
    const double bound = frac * all;
    const std::size_t t = rejectionsForError(order, bound);
    ASSERT_GT(t, 0u);
    EXPECT_LE(order.cumulativeError[t - 1], bound);
    for (std::size_t s = t; s < order.size(); ++s) ASSERT_GT(order.cumulativeError[s], bound) << s;
    EXPECT_LE(measuredError(pyr, order, t), bound * (1.0 + 1e-9));
  }
  EXPECT_EQ(rejectionsForError(order, 2.0 * all), order.size());
  EXPECT_EQ(rejectionsForError(order, -1.0), 0u);
}

TEST(RejectionOrder, RejectionsForCountLeavesKeepCount) {
  const auto pyr = testPyramid();
  const auto order = greedyOrder(pyr);
  const std::size_t total = pyr.layout.coefficientCount();
  const std::size_t coarse = total - order.size();
  EXPECT_EQ(rejectionsForCount(order, total, total), 0u);
  EXPECT_EQ(rejectionsForCount(order, total + 5, total), 0u);
  EXPECT_EQ(rejectionsForCount(order, total / 10, total), total - total / 10);
  EXPECT_EQ(rejectionsForCount(order, coarse, total), order.size());
  EXPECT_EQ(rejectionsForCount(order, 0, total), order.size());
}

TEST(RejectionOrder, RejectionsForPsnrMeetsTarget) {
  const auto pyr = testPyramid();
  const auto order = greedyOrder(pyr);
  for (double db : {30.0, 40.0, 50.0}) {
    const std::size_t t = rejectionsForPsnr(order, db);
    ASSERT_GT(t, 0u);
    EXPECT_GE(10.0 * std::log10(1.0 / order.cumulativeError[t - 1]), db);
    if (t < order.size()) {
      EXPECT_LT(10.0 * std::log10(1.0 / order.cumulativeError[t]), db);
    }
  }
}

TEST(RejectionOrder, ApplyRejectionsZeroesExactlyThePrefix) {
  const auto pyr = testPyramid();
  const auto order = greedyOrder(pyr);
  const std::size_t count = order.size() / 3;
  auto kept = pyr;
  applyRejections(kept, order, count);
  const wavelet::ChannelLayout layout(pyr.layout);
  const auto before = layout.flatten(pyr), after = layout.flatten(kept);
  std::vector<bool> rejected(before.size(), false);
  for (std::size_t t = 0; t < count; ++t) rejected[order.flat[t]] = true;
  for (std::size_t i = 0; i < before.size(); ++i) ASSERT_EQ(after[i], rejected[i] ? 0.0 : before[i]) << i;
  // The L2 error of the kept pyramid is the predicted one.
  std::vector<double> diff(before.size());
  for (std::size_t i = 0; i < diff.size(); ++i) diff[i] = before[i] - after[i];
  const auto e = wavelet::channelEnergies(layout.unflatten(diff));
  EXPECT_NEAR(std::accumulate(e.begin(), e.end(), 0.0), order.cumulativeError[count - 1],
              1e-9 * order.cumulativeError[count - 1]);
}

TEST(RejectionOrder, CumulativeErrorOfArbitraryOrderIsExact) {
  const auto pyr = testPyramid();
  const wavelet::ChannelLayout layout(pyr.layout);
  RejectionOrder order;
  for (std::size_t i = layout.size(); i-- > layout.channelBegin(1);)
    if (i % 3 != 0) order.flat.push_back(i);
  order.cumulativeError = cumulativeErrorOf(pyr, order.flat);
  for (std::size_t t : {std::size_t(1), order.size() / 2, order.size()})
    EXPECT_NEAR(order.cumulativeError[t - 1], measuredError(pyr, order, t), 1e-9 * measuredError(pyr, order, t));
}

} // namespace
} // namespace splinewave::oracle
