// SPDX-License-Identifier: AGPL-3.0-or-later
// Coefficients flagged as unsampled change no sample; the others (near the border) do.
#include "splinewave/compress/unsampled_coefficients.hpp"
#include "splinewave/wavelet/channel_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace splinewave::compress {
namespace {

grid::NdArray evaluate(const std::vector<double>& flat, const wavelet::TransformPlan& plan) {
  const wavelet::ChannelLayout layout(plan.layout);
  return wavelet::inverseTransform(layout.unflatten(flat), plan, plan.layout.levels);
}

void expectUnsampledInvisible(const std::vector<std::size_t>& dims, int order, int levels) {
  const wavelet::TransformPlan plan = wavelet::planTransform(dims, order, levels);
  const wavelet::ChannelLayout layout(plan.layout);
  const std::vector<std::uint8_t> flags = unsampledCoefficients(plan);
  ASSERT_EQ(flags.size(), layout.size());
  std::size_t flagged = 0;
  for (auto f : flags) flagged += f;
  ASSERT_GT(flagged, 0u) << "the size must need padding for this test";

  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> flat(layout.size());
  for (auto& v : flat) v = noise(rng);
  const grid::NdArray before = evaluate(flat, plan);

  // Changing every flagged coefficient at once changes no sample (to rounding).
  std::vector<double> changed = flat;
  for (std::size_t i = 0; i < flat.size(); ++i)
    if (flags[i]) changed[i] += 1000.0 * noise(rng);
  const grid::NdArray after = evaluate(changed, plan);
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    worst = std::max(worst, std::abs(after.data[i] - before.data[i]));
    scale = std::max(scale, std::abs(before.data[i]));
  }
  EXPECT_LE(worst, 1e-9 * scale * 1000.0) << "flagged coefficients changed a sample";

  // zeroUnsampledCoefficients zeroes exactly the flagged ones.
  std::vector<double> zeroed = flat;
  EXPECT_EQ(zeroUnsampledCoefficients(zeroed, plan), flagged);
  for (std::size_t i = 0; i < flat.size(); ++i) EXPECT_EQ(zeroed[i], flags[i] ? 0.0 : flat[i]);

  // The classification is tight: every unflagged coefficient is seen by some sample.
  std::size_t seen = 0, unflagged = 0;
  for (std::size_t i = 0; i < flat.size(); ++i) {
    if (flags[i]) continue;
    ++unflagged;
    std::vector<double> one(flat.size(), 0.0);
    one[i] = 1.0;
    const grid::NdArray v = evaluate(one, plan);
    double m = 0;
    for (double x : v.data) m = std::max(m, std::abs(x));
    seen += m > 1e-12;
  }
  EXPECT_EQ(seen, unflagged);
}

// Sizes and levels that pad: 35 → 65 samples at M = 5; 23 × 19 → 25 × 25 at M = 3; 11 × 10 × 13
// → 13³ at M = 2.
TEST(UnsampledCoefficients, ChangeNoSampleIn1D) { expectUnsampledInvisible({35}, 4, 5); }
TEST(UnsampledCoefficients, ChangeNoSampleIn2D) { expectUnsampledInvisible({23, 19}, 4, 3); }
TEST(UnsampledCoefficients, ChangeNoSampleIn2DLinear) { expectUnsampledInvisible({23, 19}, 2, 3); }
TEST(UnsampledCoefficients, ChangeNoSampleIn2DQuintic) { expectUnsampledInvisible({23, 19}, 6, 2); }
TEST(UnsampledCoefficients, ChangeNoSampleIn3D) { expectUnsampledInvisible({11, 10, 13}, 4, 2); }

TEST(UnsampledCoefficients, NoneWithoutPadding) {
  // 33 = 2^5 + 1 samples: no padding, no unsampled coefficient.
  const wavelet::TransformPlan plan = wavelet::planTransform({33}, 4, 3);
  for (auto f : unsampledCoefficients(plan)) EXPECT_EQ(f, 0);
}

} // namespace
} // namespace splinewave::compress
