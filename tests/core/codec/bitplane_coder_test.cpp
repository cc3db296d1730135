// SPDX-License-Identifier: AGPL-3.0-or-later
// The embedded bit-plane coder: lossless round trips, every pass and every byte prefix a coarser
// quantisation, the encoder's distortion account, golden bytes, and one reject per failure mode.
#include "splinewave/codec/bitplane_coder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "splinewave/codec/channel_coding.hpp"
#include "splinewave/error.hpp"

namespace splinewave::codec {
namespace {

std::size_t countOf(const std::vector<BandShape>& bands) {
  std::size_t n = 0;
  for (const auto& b : bands) {
    std::size_t c = 1;
    for (auto d : b.dims) c *= d;
    n += c;
  }
  return n;
}

/// Laplacian-like integers, sparse where |x| is large, clustered along axis 0.
std::vector<std::int32_t> waveletLike(std::size_t n, double scale, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::exponential_distribution<double> mag(1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<std::int32_t> v(n);
  double activity = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 7 == 0) activity = uni(rng) < 0.3 ? 4.0 : 0.3;
    const double m = uni(rng) < 0.5 ? 0.0 : mag(rng) * scale * activity;
    v[i] = std::int32_t(std::lround(uni(rng) < 0.5 ? m : -m));
  }
  return v;
}

double squaredError(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  return e;
}

/// The passes of \p passes whose ends are at most \p length.
BitplanePasses passesWithin(const BitplanePasses& passes, std::size_t length) {
  BitplanePasses p = passes;
  while (!p.ends.empty() && p.ends.back() > length) p.ends.pop_back();
  return p;
}

const std::vector<std::vector<BandShape>> kShapes = {
    {{{37}}},                                    // 1-D
    {{{17, 9}}, {{16, 9}}, {{17, 10}}},          // a 2-D level
    {{{9, 7, 5}}, {{8, 7, 5}}, {{9, 6, 5}}, {{8, 6, 5}}, {{9, 7, 4}}, {{8, 7, 4}}, {{9, 6, 4}}}, // 3-D
};

TEST(BitplaneCoder, RoundTripIsLossless) {
  for (std::size_t s = 0; s < kShapes.size(); ++s)
    for (double scale : {0.4, 3.0, 200.0, 1e6}) {
      const auto values = waveletLike(countOf(kShapes[s]), scale, 7 + s);
      BitplanePasses passes;
      const auto seg = encodeChannelBitplane(values, kShapes[s], passes);
      EXPECT_EQ(passes.ends.size(), bitplanePassCount(passes.topPlane));
      EXPECT_EQ(passes.ends.empty() ? 0u : passes.ends.back(), seg.size());
      std::vector<std::int32_t> out;
      ASSERT_TRUE(decodeChannelBitplane(seg, kShapes[s], passes, out).ok) << s << " " << scale;
      EXPECT_EQ(out, values) << s << " " << scale;
    }
}

TEST(BitplaneCoder, ExtremeMagnitudesRoundTrip) {
  const std::vector<BandShape> bands = {{{5, 3}}};
  std::vector<std::int32_t> values(15, 0);
  values[0] = std::numeric_limits<std::int32_t>::max();
  values[7] = -std::numeric_limits<std::int32_t>::max();
  values[14] = 1;
  BitplanePasses passes;
  const auto seg = encodeChannelBitplane(values, bands, passes);
  EXPECT_EQ(passes.topPlane, 30);
  std::vector<std::int32_t> out;
  ASSERT_TRUE(decodeChannelBitplane(seg, bands, passes, out).ok);
  EXPECT_EQ(out, values);
  values[3] = std::numeric_limits<std::int32_t>::min();
  EXPECT_THROW(encodeChannelBitplane(values, bands, passes), InvalidArgument);
}

TEST(BitplaneCoder, AllZeroChannelIsAnEmptySegment) {
  const std::vector<BandShape> bands = {{{6, 6}}};
  BitplanePasses passes;
  const auto seg = encodeChannelBitplane(std::vector<std::int32_t>(36, 0), bands, passes);
  EXPECT_TRUE(seg.empty());
  EXPECT_EQ(passes.topPlane, -1);
  std::vector<std::int32_t> out;
  ASSERT_TRUE(decodeChannelBitplane(seg, bands, passes, out).ok);
  EXPECT_EQ(out, std::vector<std::int32_t>(36, 0));
}

TEST(BitplaneCoder, EveryPassEndDecodesTheQuantisationOfItsPlane) {
  const auto& bands = kShapes[1];
  const auto values = waveletLike(countOf(bands), 50.0, 3);
  BitplanePasses passes;
  const auto seg = encodeChannelBitplane(values, bands, passes);
  double previous = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < passes.ends.size(); ++k) {
    const std::span<const std::uint8_t> prefix(seg.data(), passes.ends[k]);
    std::vector<std::int32_t> out;
    ASSERT_TRUE(decodeChannelBitplane(prefix, bands, passesWithin(passes, prefix.size()), out).ok) << k;
    const double e = squaredError(values, out);
    EXPECT_LE(e, previous) << "pass " << k;
    previous = e;
    const int plane = bitplanePassPlane(passes.topPlane, k);
    if (k == 0 || bitplanePassIsRefinement(k)) {
      // Every plane ≥ n known: the error of each coefficient is below 2^n.
      for (std::size_t i = 0; i < values.size(); ++i)
        EXPECT_LT(std::abs(double(values[i]) - out[i]), std::ldexp(1.0, plane)) << "pass " << k << " at " << i;
    }
  }
  EXPECT_EQ(previous, 0.0);
}

TEST(BitplaneCoder, AnyBytePrefixDecodesToACoarserQuantisation) {
  const auto& bands = kShapes[2];
  const auto values = waveletLike(countOf(bands), 20.0, 5);
  BitplanePasses passes;
  const auto seg = encodeChannelBitplane(values, bands, passes);
  for (std::size_t len = 0; len <= seg.size(); ++len) {
    std::vector<std::int32_t> out;
    // A client holding a prefix knows the passes from the index; the truncated segment keeps the
    // complete ones and part of the next.
    const auto st = decodeChannelBitplane(std::span(seg.data(), len), bands, passesWithin(passes, len), out);
    ASSERT_TRUE(st.ok) << len << ": " << st.message;
    ASSERT_EQ(out.size(), values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      // The same sign or zero, never further than the coefficient's own magnitude + its interval.
      EXPECT_TRUE(out[i] == 0 || (out[i] > 0) == (values[i] > 0)) << len << " at " << i;
      EXPECT_LE(std::abs(double(out[i])), 1.5 * std::abs(double(values[i])) + 1) << len << " at " << i;
    }
    if (len == seg.size()) {
      EXPECT_EQ(out, values);
    }
  }
}

TEST(BitplaneCoder, DistortionAccountMatchesTheDecodedError) {
  const auto& bands = kShapes[1];
  const auto values = waveletLike(countOf(bands), 80.0, 11);
  BitplaneEncoder e(values, bands);
  double distortion = e.energy();
  std::vector<std::uint64_t> ends;
  std::vector<double> expected;
  while (!e.done()) {
    const BitplanePassInfo info = e.encodePass();
    distortion -= info.distortionDrop;
    ends.push_back(info.end);
    expected.push_back(distortion);
    const auto copy = e.flushedCopy();
    EXPECT_EQ(copy.size(), info.end); // a flush now is exactly the recorded end
  }
  const auto seg = e.finish();
  BitplanePasses passes{e.topPlane(), ends};
  for (std::size_t k = 0; k < ends.size(); ++k) {
    std::vector<std::int32_t> out;
    ASSERT_TRUE(decodeChannelBitplane(std::span(seg.data(), ends[k]), bands, passesWithin(passes, ends[k]), out).ok);
    EXPECT_NEAR(squaredError(values, out), expected[k], 1e-6 * (1 + expected[k])) << k;
  }
}

TEST(BitplaneCoder, GoldenBytes) {
  const std::vector<BandShape> bands = {{{4, 2}}, {{3, 2}}};
  const std::vector<std::int32_t> values = {5, -3, 0, 0, 1, 0, 0, -9, 2, 0, 0, 0, 0, 4};
  BitplanePasses passes;
  const auto seg = encodeChannelBitplane(values, bands, passes);
  const std::vector<std::uint8_t> golden = {0x00, 0x85, 0x3d, 0x9b, 0x59, 0x7b, 0x5a, 0xa0, 0xe7, 0x14};
  EXPECT_EQ(seg, golden);
  EXPECT_EQ(passes.topPlane, 3);
  EXPECT_EQ(passes.ends, (std::vector<std::uint64_t>{5, 7, 7, 8, 9, 10, 10}));
}

TEST(BitplaneCoder, CorruptBytesNeverCrashOrHang) {
  const auto& bands = kShapes[1];
  const auto values = waveletLike(countOf(bands), 30.0, 13);
  BitplanePasses passes;
  const auto seg = encodeChannelBitplane(values, bands, passes);
  std::mt19937 rng(1);
  for (int t = 0; t < 300; ++t) {
    auto bad = seg;
    for (int f = 0; f < 1 + t % 4; ++f) bad[rng() % bad.size()] ^= std::uint8_t(1u << (rng() % 8));
    std::vector<std::int32_t> out;
    const auto st = decodeChannelBitplane(bad, bands, passes, out);
    if (!st.ok) {
      EXPECT_TRUE(out.empty());
      EXPECT_LE(st.byteOffset, bad.size());
    }
  }
}

// One reject per failure mode.
struct BitplaneReject : ::testing::Test {
  std::vector<BandShape> bands = {{{8, 8}}};
  std::vector<std::int32_t> values = waveletLike(64, 10.0, 17);
  BitplanePasses passes;
  std::vector<std::uint8_t> seg;
  std::vector<std::int32_t> out;
  void SetUp() override { seg = encodeChannelBitplane(values, bands, passes); }
  Status decode() { return decodeChannelBitplane(seg, bands, passes, out); }
};

TEST_F(BitplaneReject, RejectsATopPlaneOutOfRange) {
  passes.topPlane = 31;
  EXPECT_FALSE(decode().ok);
  passes.topPlane = -2;
  EXPECT_FALSE(decode().ok);
}

TEST_F(BitplaneReject, RejectsMoreEndsThanPasses) {
  passes.ends.push_back(passes.ends.back());
  EXPECT_FALSE(decode().ok);
}

TEST_F(BitplaneReject, RejectsDecreasingEnds) {
  std::size_t k = 0;
  while (k + 1 < passes.ends.size() && passes.ends[k] == passes.ends[k + 1]) ++k;
  ASSERT_LT(k + 1, passes.ends.size());
  std::swap(passes.ends[k], passes.ends[k + 1]);
  EXPECT_FALSE(decode().ok);
}

TEST_F(BitplaneReject, RejectsBytesAfterTheLastPass) {
  seg.push_back(0);
  const auto st = decode();
  EXPECT_FALSE(st.ok);
  EXPECT_EQ(st.byteOffset, seg.size() - 1);
}

TEST_F(BitplaneReject, RejectsAPassThatDoesNotEndAtItsRecordedEnd) {
  passes.ends[0] += 1;
  const auto st = decode();
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("pass 0"), std::string::npos) << st.message;
  EXPECT_TRUE(out.empty());
}

TEST_F(BitplaneReject, RejectsBytesInAnAllZeroChannel) {
  passes.topPlane = -1;
  passes.ends.clear();
  EXPECT_FALSE(decode().ok);
}

TEST_F(BitplaneReject, RejectsAChannelWithoutItsPassIndex) {
  wavelet::PyramidLayout layout;
  layout.order = 2;
  layout.levels = 0;
  layout.coarseIntervals = {7, 7};
  HuffmanTable table;
  EXPECT_FALSE(decodeChannel(Coder::Bitplane, table, seg, 0, layout, {}, out, nullptr).ok);
  EXPECT_TRUE(decodeChannel(Coder::Bitplane, table, seg, 0, layout, {}, out, &passes).ok);
  EXPECT_EQ(out, values);
}

} // namespace
} // namespace splinewave::codec
