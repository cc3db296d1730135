// SPDX-License-Identifier: AGPL-3.0-or-later
// Choosing a prefix of a rejection order (paper §2.2): by error bound, count and PSNR; applying it.
#include "splinewave/oracle/rejection_order.hpp"

#include "splinewave/oracle/greedy_oracle.hpp"
#include "splinewave/wavelet/channel_layout.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace splinewave::oracle {
namespace {


/// Deterministic uniform numbers in [−1, 1) (same on every platform).
class Lcg {
public:
  explicit Lcg(std::uint64_t seed) : m_state(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
  double next() {
    m_state = m_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(m_state >> 11) / double(1ULL << 52) - 1.0;
  }

private:
  std::uint64_t m_state;
};

/// Smooth field plus uniform noise of amplitude \p noise, in [0, 1]-ish, dims axis 0 fastest.
inline grid::NdArray smoothNoisyField(const std::vector<std::size_t>& dims, double noise, std::uint64_t seed = 7) {
  grid::NdArray a(dims);
  Lcg rng(seed);
  std::vector<std::size_t> idx(dims.size(), 0);
  for (std::size_t t = 0; t < a.size(); ++t) {
    double v = 0.5;
    for (std::size_t ax = 0; ax < dims.size(); ++ax) {
      const double u = double(idx[ax]) / double(dims[ax] - 1);
      v += 0.2 * std::sin(3.0 * u + 1.3 * double(ax)) * std::cos(5.0 * u * u);
    }
    a.data[t] = v + noise * rng.next();
    for (std::size_t ax = 0; ax < dims.size(); ++ax) {
      if (++idx[ax] < dims[ax]) break;
      idx[ax] = 0;
    }
  }
  return a;
}

/// ‖original − kept‖²_{L2} after rejecting the first \p count entries of \p order, measured with
/// channelEnergies (eq. 5) of the difference pyramid (only the rejected coefficients).
inline double measuredError(const wavelet::Pyramid& pyramid, const RejectionOrder& order, std::size_t count) {
  const wavelet::ChannelLayout layout(pyramid.layout);
  const std::vector<double> flat = layout.flatten(pyramid);
  std::vector<double> diff(flat.size(), 0.0);
  for (std::size_t t = 0; t < count; ++t) diff[order.flat[t]] = flat[order.flat[t]];
  const auto energies = wavelet::channelEnergies(layout.unflatten(diff));
  return std::accumulate(energies.begin(), energies.end(), 0.0);
}

/// Samples scaled linearly to [0, 1].
inline void normaliseToUnit(std::vector<double>& v) {
  double lo = v[0], hi = v[0];
  for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
  const double scale = hi > lo ? 1.0 / (hi - lo) : 1.0;
  for (double& x : v) x = (x - lo) * scale;
}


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
