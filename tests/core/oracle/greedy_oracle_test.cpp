// SPDX-License-Identifier: AGPL-3.0-or-later
// Greedy and magnitude global oracles (paper §2.2, eqs. 5–7): predicted error equals the measured
// L2 error, greedy beats magnitude ordering, magnitude order is sorted by weighted magnitude.
#include "splinewave/oracle/greedy_oracle.hpp"

#include "splinewave/grid/fill_no_data.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/oracle/coefficient_bands.hpp"
#include "splinewave/wavelet/channel_layout.hpp"
#include "splinewave/wavelet/sample_transform.hpp"
#include "core/test_data.hpp"

#include "core/oracle/oracle_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numeric>
#include <vector>

namespace splinewave::oracle {
namespace {


using namespace splinewave::oracle::testing;


struct Case {
  std::vector<std::size_t> dims;
  int order;
};

wavelet::Pyramid synthetic(const std::vector<std::size_t>& dims, int order, double noise = 0.05,
                           wavelet::TransformPlan* planOut = nullptr) {
  const auto plan = wavelet::planTransform(dims, order);
  if (planOut) *planOut = plan;
  return wavelet::forwardTransform(smoothNoisyField(dims, noise), plan);
}

void expectPredictedEqualsMeasured(const wavelet::Pyramid& pyr, const RejectionOrder& order) {
  const wavelet::ChannelLayout layout(pyr.layout);
  ASSERT_EQ(order.size(), layout.size() - layout.channelBegin(1));
  ASSERT_EQ(order.cumulativeError.size(), order.size());
  for (double frac : {0.01, 0.1, 0.5, 0.9, 0.99, 1.0}) {
    const std::size_t t = std::max<std::size_t>(1, std::size_t(frac * double(order.size())));
    const double predicted = order.cumulativeError[t - 1];
    const double measured = measuredError(pyr, order, t);
    EXPECT_NEAR(predicted, measured, 1e-9 * std::abs(measured)) << "after " << t << " of " << order.size();
  }
  // Rejecting everything leaves the coarse function: the error is the total detail energy.
  const auto energies = wavelet::channelEnergies(pyr);
  const double detail = std::accumulate(energies.begin() + 1, energies.end(), 0.0);
  EXPECT_NEAR(order.cumulativeError.back(), detail, 1e-9 * detail);
}

TEST(GreedyOracle, GreedyPredictedErrorEqualsMeasuredError) {
  const std::vector<Case> cases = {{{257}, 2}, {{300}, 4},       {{41, 35}, 2},
                                   {{45, 38}, 4}, {{17, 20, 15}, 2}, {{19, 17, 21}, 4}};
  for (const Case& c : cases) {
    SCOPED_TRACE(::testing::Message() << "rank " << c.dims.size() << " order " << c.order);
    const auto pyr = synthetic(c.dims, c.order);
    expectPredictedEqualsMeasured(pyr, greedyOrder(pyr));
  }
}

TEST(GreedyOracle, MagnitudePredictedErrorEqualsMeasuredError) {
  const auto pyr = synthetic({45, 38}, 4);
  expectPredictedEqualsMeasured(pyr, magnitudeOrder(pyr));
}

TEST(GreedyOracle, ExactZerosAreRejectedFirstAtNoCost) {
  auto pyr = synthetic({60, 50}, 4);
  // Zero a few coefficients of the finest level.
  auto& band = pyr.details.back()[2];
  for (std::size_t i = 0; i < band.size(); i += 7) band.data[i] = 0.0;
  const std::size_t zeros = (band.size() + 6) / 7;
  const auto order = greedyOrder(pyr);
  const wavelet::ChannelLayout layout(pyr.layout);
  const auto flat = layout.flatten(pyr);
  for (std::size_t t = 0; t < zeros; ++t) {
    EXPECT_EQ(flat[order.flat[t]], 0.0);
    EXPECT_EQ(order.cumulativeError[t], 0.0);
  }
  EXPECT_NE(flat[order.flat[zeros]], 0.0);
}

void expectGreedyAtMostMagnitude(const wavelet::Pyramid& pyr, const char* what) {
  SCOPED_TRACE(what);
  const auto greedy = greedyOrder(pyr);
  const auto magnitude = magnitudeOrder(pyr);
  ASSERT_EQ(greedy.size(), magnitude.size());
  const std::size_t total = pyr.layout.coefficientCount();
  for (double keep : {0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5}) {
    const std::size_t t = rejectionsForCount(greedy, std::size_t(keep * double(total)), total);
    ASSERT_GT(t, 0u);
    EXPECT_LE(greedy.cumulativeError[t - 1], magnitude.cumulativeError[t - 1] * (1.0 + 1e-12))
        << "keeping " << keep * 100 << " %";
  }
}

TEST(GreedyOracle, GreedyErrorIsAtMostMagnitudeErrorAtSameCount) {
  expectGreedyAtMostMagnitude(synthetic({400}, 4, 0.05), "1-D cubic");
  expectGreedyAtMostMagnitude(synthetic({120, 90}, 4, 0.05), "2-D cubic");
  expectGreedyAtMostMagnitude(synthetic({120, 90}, 2, 0.02), "2-D linear");
  expectGreedyAtMostMagnitude(synthetic({33, 30, 28}, 4, 0.05), "3-D cubic");
}

/// The cubic pyramid of a whole real file, samples normalised to [0, 1].
wavelet::Pyramid realPyramid(const std::string& path) {
  grid::Grid g = io::readGrid(path);
  grid::fillNoData(g);
  normaliseToUnit(g.values);
  grid::NdArray samples(g.dims);
  samples.data = std::move(g.values);
  return wavelet::forwardTransform(samples, wavelet::planTransform(samples.dims, 4));
}

TEST(GreedyOracle, GreedyErrorIsAtMostMagnitudeErrorOnRealDem) {
  const std::string path = splinewave::test::sampleDataPath("terrain/jacksboro_fault_dem.tif");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  expectGreedyAtMostMagnitude(realPyramid(path), "DEM");
}

TEST(GreedyOracle, GreedyErrorIsAtMostMagnitudeErrorOnMriCrop) {
  const std::string path = splinewave::test::sampleDataPath("volume/colin27_t1_1mm.nii.gz");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  grid::Grid g = io::readGrid(path);
  grid::fillNoData(g);
  // A 64³ crop through the middle of the head (the full volume is in tests/bench/oracle_bench).
  const std::vector<std::size_t> crop = {64, 64, 64};
  std::vector<std::size_t> lo(3);
  for (std::size_t a = 0; a < 3; ++a) lo[a] = (g.dims[a] - crop[a]) / 2;
  grid::NdArray samples(crop);
  for (std::size_t z = 0; z < crop[2]; ++z)
    for (std::size_t y = 0; y < crop[1]; ++y)
      for (std::size_t x = 0; x < crop[0]; ++x)
        samples.data[x + crop[0] * (y + crop[1] * z)] =
            g.values[(lo[0] + x) + g.dims[0] * ((lo[1] + y) + g.dims[1] * (lo[2] + z))];
  normaliseToUnit(samples.data);
  const auto plan = wavelet::planTransform(crop, 4);
  const auto pyr = wavelet::forwardTransform(samples, plan);
  expectGreedyAtMostMagnitude(pyr, "MRI crop");
}

TEST(GreedyOracle, GreedyErrorIsAtMostMagnitudeErrorOnFullMri) {
  // The whole 181×217×181 head, 7.7 M coefficients: greedy takes ~20–30 s here (one core).
  const std::string path = splinewave::test::sampleDataPath("volume/colin27_t1_1mm.nii.gz");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  expectGreedyAtMostMagnitude(realPyramid(path), "full MRI");
}

TEST(GreedyOracle, MagnitudeOrderSortsByWeightedMagnitude) {
  wavelet::TransformPlan plan;
  const auto pyr = synthetic({70, 52}, 4, 0.05, &plan);
  const wavelet::ChannelLayout layout(pyr.layout);
  const auto flat = layout.flatten(pyr);
  // ‖ψ_i‖² measured independently: energy of the pyramid holding only coefficient i = 1.
  auto normSq = [&](std::size_t i) {
    std::vector<double> unit(flat.size(), 0.0);
    unit[i] = 1.0;
    const auto e = wavelet::channelEnergies(layout.unflatten(unit));
    return std::accumulate(e.begin(), e.end(), 0.0);
  };
  Region region;
  region.center = {50.0, 20.0};
  region.semiAxes = {6.0, 4.0};
  region.falloff = 3.0;
  region.strength = 100.0;
  const Weights weights(pyr.layout, plan.finestIntervals(), {region});
  for (const Weights* w : {static_cast<const Weights*>(nullptr), &weights}) {
    SCOPED_TRACE(w ? "weighted" : "unweighted");
    const auto order = magnitudeOrder(pyr, w);
    ASSERT_EQ(order.size(), flat.size() - layout.channelBegin(1));
    std::vector<bool> seen(flat.size(), false);
    for (std::size_t i : order.flat) {
      ASSERT_GE(i, layout.channelBegin(1));
      ASSERT_FALSE(seen[i]);
      seen[i] = true;
    }
    double previous = -1.0;
    for (std::size_t t = 0; t < order.size(); t += 37) {
      const std::size_t i = order.flat[t];
      const double key = std::abs(flat[i]) * std::sqrt(normSq(i) * (w ? (*w)[i] : 1.0));
      EXPECT_GE(key, previous * (1.0 - 1e-12)) << "position " << t;
      previous = key;
    }
  }
}

TEST(GreedyOracle, NoneOrderRejectsNothing) {
  const auto pyr = synthetic({30, 20}, 4);
  const auto order = noneOrder(pyr);
  EXPECT_EQ(order.size(), 0u);
  EXPECT_EQ(rejectionsForError(order, 1.0), 0u);
}

TEST(GreedyOracle, GramColumnMatchesKroneckerEnergy) {
  // addGramColumn against the polarisation identity of channelEnergies: G_il = (E(e_i + e_l) − E(e_i) − E(e_l)) / 2.
  const auto pyr = synthetic({19, 17, 21}, 4);
  const wavelet::ChannelLayout layout(pyr.layout);
  const CoefficientBands bands(pyr.layout);
  const std::size_t n = layout.size();
  auto energy = [&](const std::vector<double>& v) {
    const auto e = wavelet::channelEnergies(layout.unflatten(v));
    return std::accumulate(e.begin(), e.end(), 0.0);
  };
  Lcg rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    const std::size_t i = bands.detailBegin() + std::size_t((rng.next() + 1.0) / 2.0 * double(n - bands.detailBegin() - 1));
    std::vector<double> h(n, 0.0);
    bands.addGramColumn(i, 1.0, h.data());
    std::vector<double> ei(n, 0.0);
    ei[i] = 1.0;
    const double eii = energy(ei);
    EXPECT_NEAR(h[i], eii, 1e-12 * eii);
    // Compare a handful of entries, including zeros outside the band.
    std::vector<std::size_t> idx(3);
    const std::size_t n0 = bands.bands()[bands.locate(i, idx.data())].dims[0];
    std::vector<std::size_t> others;
    for (const long off : {-2L, -1L, 1L, 3L, long(n0), -long(n0) + 1, long(2 * n0) + 2})
      if (long(i) + off >= long(bands.detailBegin()) && long(i) + off < long(n)) others.push_back(std::size_t(long(i) + off));
    for (int s = 0; s < 5; ++s)
      others.push_back(bands.detailBegin() + std::size_t((rng.next() + 1.0) / 2.0 * double(n - bands.detailBegin() - 1)));
    for (const std::size_t l : others) {
      std::vector<double> el(n, 0.0), both(n, 0.0);
      el[l] = 1.0;
      both[i] += 1.0;
      both[l] += 1.0;
      const double gil = l == i ? eii : (energy(both) - eii - energy(el)) / 2.0;
      EXPECT_NEAR(h[l], gil, 1e-10 * eii);
    }
  }
}

} // namespace
} // namespace splinewave::oracle
