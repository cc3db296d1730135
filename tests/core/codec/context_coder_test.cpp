// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/codec/context_coder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "splinewave/codec/coefficient_coder.hpp"
#include "splinewave/error.hpp"

namespace splinewave::codec {
namespace {

constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max();

std::size_t countOf(const std::vector<BandShape>& bands) {
  std::size_t n = 0;
  for (const auto& b : bands) {
    std::size_t c = 1;
    for (auto d : b.dims) c *= d;
    n += c;
  }
  return n;
}

/// One channel with its parent, for round trips.
struct Channel {
  std::vector<BandShape> bands;
  std::vector<std::int32_t> values;
};

/// A synthetic multiresolution stream: channel 0 a smooth coarse array with large values, detail
/// channels with Laplacian magnitudes decaying with level and significance clustered in space
/// (a smooth random activity field). \p n0 coarse intervals per axis, order 4.
std::vector<Channel> waveletLike(std::size_t rank, std::size_t n0, int levels, double scale, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const std::size_t k = 4;
  // Activity: a few random bumps over [0, 1]^rank.
  struct Bump {
    std::vector<double> c;
    double r, a;
  };
  std::vector<Bump> bumps;
  for (int t = 0; t < 12; ++t) {
    Bump b;
    for (std::size_t a = 0; a < rank; ++a) b.c.push_back(uni(rng));
    b.r = 0.03 + 0.15 * uni(rng);
    b.a = 0.2 + 3.0 * uni(rng);
    bumps.push_back(b);
  }
  auto activity = [&](const std::vector<double>& x) {
    double s = 0.05;
    for (const auto& b : bumps) {
      double d2 = 0;
      for (std::size_t a = 0; a < rank; ++a) d2 += (x[a] - b.c[a]) * (x[a] - b.c[a]);
      s += b.a * std::exp(-d2 / (b.r * b.r));
    }
    return s;
  };
  auto fill = [&](const std::vector<std::size_t>& dims, auto valueAt) {
    std::size_t n = 1;
    for (auto d : dims) n *= d;
    std::vector<std::int32_t> out(n);
    std::vector<std::size_t> idx(dims.size(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<double> x(dims.size());
      for (std::size_t a = 0; a < dims.size(); ++a) x[a] = (double(idx[a]) + 0.5) / double(dims[a]);
      out[i] = valueAt(x);
      for (std::size_t a = 0; a < dims.size(); ++a) {
        if (++idx[a] < dims[a]) break;
        idx[a] = 0;
      }
    }
    return out;
  };
  std::vector<Channel> channels;
  Channel coarse;
  coarse.bands.push_back({std::vector<std::size_t>(rank, n0 + k - 1)});
  coarse.values = fill(coarse.bands[0].dims, [&](const std::vector<double>& x) {
    double s = 0;
    for (std::size_t a = 0; a < rank; ++a) s += std::sin(3.0 * x[a] + double(a));
    return std::int32_t(std::lround(scale * 40.0 * (2.0 + s)));
  });
  channels.push_back(coarse);
  std::exponential_distribution<double> expo(1.0);
  for (int j = 0; j < levels; ++j) {
    Channel ch;
    const std::size_t nj = n0 << j;
    for (std::size_t band = 1; band < (std::size_t(1) << rank); ++band) {
      BandShape shape;
      for (std::size_t a = 0; a < rank; ++a) shape.dims.push_back((band >> a) & 1 ? nj : nj + k - 1);
      const double levelScale = scale * std::pow(0.35, double(j)) * (band == (std::size_t(1) << rank) - 1 ? 0.5 : 1.0);
      const auto v = fill(shape.dims, [&](const std::vector<double>& x) {
        const double b = levelScale * activity(x);
        const double m = std::floor(expo(rng) * b + 0.5 - 0.25); // deadzone quantiser
        if (m <= 0) return std::int32_t(0);
        return std::int32_t(rng() & 1 ? -m : m);
      });
      ch.values.insert(ch.values.end(), v.begin(), v.end());
      ch.bands.push_back(shape);
    }
    channels.push_back(ch);
  }
  return channels;
}

void expectRoundTrip(const Channel& ch, const Channel* parent) {
  static const std::vector<BandShape> noBands;
  static const std::vector<std::int32_t> noValues;
  const auto& pb = parent ? parent->bands : noBands;
  const auto& pv = parent ? parent->values : noValues;
  const auto bytes = encodeChannelContext(ch.values, ch.bands, pv, pb);
  std::vector<std::int32_t> out;
  const Status s = decodeChannelContext(bytes, ch.bands, pv, pb, out);
  ASSERT_TRUE(s.ok) << s.message << " at " << s.byteOffset;
  ASSERT_EQ(out, ch.values);
}

void expectStreamRoundTrip(const std::vector<Channel>& channels) {
  for (std::size_t c = 0; c < channels.size(); ++c) expectRoundTrip(channels[c], c ? &channels[c - 1] : nullptr);
}

Channel randomChannel(std::vector<BandShape> bands, double density, int bits, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution nonzero(density);
  Channel ch;
  ch.bands = std::move(bands);
  ch.values.assign(countOf(ch.bands), 0);
  for (auto& v : ch.values) {
    if (!nonzero(rng)) continue;
    const auto m = std::int32_t(1 + rng() % (std::uint64_t{1} << bits));
    v = rng() & 1 ? -m : m;
  }
  return ch;
}

std::size_t paperBytes(const std::vector<Channel>& channels) {
  SymbolHistogram h{};
  for (const auto& c : channels) accumulateHistogram(c.values, h);
  const HuffmanTable table = buildTable(h);
  std::size_t n = 0;
  for (const auto& c : channels) n += encodeChannel(table, c.values).size();
  return n;
}

std::size_t contextBytes(const std::vector<Channel>& channels) {
  std::size_t n = 0;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const std::vector<std::int32_t> noValues;
    const std::vector<BandShape> noBands;
    n += encodeChannelContext(channels[c].values, channels[c].bands, c ? channels[c - 1].values : noValues,
                              c ? channels[c - 1].bands : noBands)
             .size();
  }
  return n;
}

TEST(ContextCoder, RoundTripIsLosslessOnRandomSparseAndDense) {
  for (double density : {0.0, 0.01, 0.1, 0.5, 1.0})
    for (int bits : {1, 4, 12, 30}) {
      const Channel parent = randomChannel({{{9, 7}}, {{8, 7}}, {{9, 6}}}, 0.3, 3, 7);
      const Channel ch = randomChannel({{{17, 13}}, {{16, 13}}, {{17, 12}}}, density, bits, std::uint64_t(bits * 100 + density * 10));
      expectRoundTrip(ch, &parent);
      expectRoundTrip(ch, nullptr);
    }
}

TEST(ContextCoder, RoundTripIsLosslessAt1D2D3D) {
  for (std::size_t rank : {1u, 2u, 3u}) {
    const auto channels = waveletLike(rank, rank == 3 ? 2 : 4, rank == 3 ? 3 : 4, 20.0, 5 + rank);
    expectStreamRoundTrip(channels);
  }
}

TEST(ContextCoder, RoundTripIsLosslessAtExtremes) {
  Channel ch;
  ch.bands = {{{5, 4}}};
  ch.values = {kMax, -kMax, kMax, 0, -kMax, 1, -1, kMax, kMax, -kMax, 0, 0, 0, kMax, -kMax, 2, kMax, -kMax, 0, kMax};
  expectRoundTrip(ch, nullptr); // predictive: residuals up to 2^32 - 2
  expectRoundTrip(ch, &ch);
  Channel ramp;
  ramp.bands = {{{3, 3, 3}}};
  for (int i = 0; i < 27; ++i) ramp.values.push_back(i % 2 ? kMax - i : -kMax + i);
  expectRoundTrip(ramp, nullptr);
}

TEST(ContextCoder, RoundTripIsLosslessForAllZerosAndEmpty) {
  Channel zeros;
  zeros.bands = {{{100, 40}}, {{99, 40}}, {{100, 39}}};
  zeros.values.assign(countOf(zeros.bands), 0);
  expectRoundTrip(zeros, nullptr);
  expectRoundTrip(zeros, &zeros);
  const auto bytes = encodeChannelContext(zeros.values, zeros.bands, {}, {});
  EXPECT_LE(bytes.size(), 7u);
  Channel empty;
  empty.bands = {{{0, 5}}, {{3, 0}}};
  expectRoundTrip(empty, nullptr);
  Channel none;
  expectRoundTrip(none, nullptr);
}

TEST(ContextCoder, RoundTripIsLosslessWithMismatchedParentShapes) {
  // Parent band count differs from 1 and from the channel's: no parent context, still lossless.
  const Channel parent = randomChannel({{{4, 4}}, {{4, 4}}}, 0.5, 2, 1);
  const Channel ch = randomChannel({{{8, 8}}, {{8, 8}}, {{8, 8}}}, 0.2, 3, 2);
  expectRoundTrip(ch, &parent);
  // Parent of a different rank.
  const Channel flat = randomChannel({{{16}}}, 0.5, 2, 3);
  expectRoundTrip(ch, &flat);
}

TEST(ContextCoder, EncoderRejectsInt32MinAndCountMismatch) {
  const std::vector<BandShape> bands = {{{2, 2}}};
  const std::vector<std::int32_t> bad = {0, std::numeric_limits<std::int32_t>::min(), 0, 0};
  EXPECT_THROW(encodeChannelContext(bad, bands, {}, {}), InvalidArgument);
  const std::vector<std::int32_t> three = {0, 1, 2};
  EXPECT_THROW(encodeChannelContext(three, bands, {}, {}), InvalidArgument);
}

TEST(ContextCoder, RejectsTrailingBytesTruncationAndHugeShapes) {
  const auto channels = waveletLike(2, 4, 2, 10.0, 3);
  const auto& ch = channels[2];
  auto bytes = encodeChannelContext(ch.values, ch.bands, channels[1].values, channels[1].bands);
  std::vector<std::int32_t> out;
  auto extra = bytes;
  extra.push_back(0);
  Status s = decodeChannelContext(extra, ch.bands, channels[1].values, channels[1].bands, out);
  EXPECT_FALSE(s.ok);
  EXPECT_TRUE(out.empty());
  s = decodeChannelContext(std::span(bytes).first(bytes.size() - 1), ch.bands, channels[1].values, channels[1].bands, out);
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.byteOffset, bytes.size() - 1);
  const std::vector<BandShape> huge = {{{std::size_t(1) << 20, std::size_t(1) << 20}}};
  s = decodeChannelContext(bytes, huge, {}, {}, out);
  EXPECT_FALSE(s.ok);
  const std::vector<BandShape> overflow = {{{std::numeric_limits<std::size_t>::max(), 3}}};
  s = decodeChannelContext(bytes, overflow, {}, {}, out);
  EXPECT_FALSE(s.ok);
  s = decodeChannelContext({}, ch.bands, channels[1].values, channels[1].bands, out);
  EXPECT_FALSE(s.ok);
  // Parent values that do not match their shapes.
  s = decodeChannelContext(bytes, ch.bands, std::span(channels[1].values).first(3), channels[1].bands, out);
  EXPECT_FALSE(s.ok);
}

TEST(ContextCoder, EveryTruncationAndBitFlipIsSafe) {
  const auto channels = waveletLike(2, 3, 2, 6.0, 11);
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const auto& ch = channels[c];
    const std::vector<std::int32_t> noValues;
    const std::vector<BandShape> noBands;
    const auto& pv = c ? channels[c - 1].values : noValues;
    const auto& pb = c ? channels[c - 1].bands : noBands;
    const auto bytes = encodeChannelContext(ch.values, ch.bands, pv, pb);
    std::vector<std::int32_t> out;
    for (std::size_t len = 0; len < bytes.size(); ++len) {
      const Status s = decodeChannelContext(std::span(bytes).first(len), ch.bands, pv, pb, out);
      EXPECT_FALSE(s.ok) << "channel " << c << " truncated to " << len;
      EXPECT_LE(s.byteOffset, len);
    }
    std::size_t flips = 0, reported = 0;
    for (std::size_t i = 0; i < bytes.size(); ++i)
      for (int bit = 0; bit < 8; ++bit) {
        auto damaged = bytes;
        damaged[i] ^= std::uint8_t(1u << bit);
        const Status s = decodeChannelContext(damaged, ch.bands, pv, pb, out);
        ++flips;
        if (!s.ok) {
          ++reported;
          EXPECT_LE(s.byteOffset, damaged.size());
          EXPECT_TRUE(out.empty());
        } else {
          EXPECT_EQ(out.size(), ch.values.size());
        }
      }
    std::printf("channel %zu: %zu bytes, %zu of %zu bit flips reported\n", c, bytes.size(), reported, flips);
    EXPECT_GT(double(reported), 0.5 * double(flips));
  }
}

TEST(ContextCoder, SmallerThanThePaperCoderOnWaveletLikeData) {
  struct Case {
    std::size_t rank, n0;
    int levels;
    double scale;
  };
  for (const Case& cs : {Case{2, 8, 5, 4.0}, Case{2, 8, 5, 1.0}, Case{2, 8, 5, 16.0}, Case{3, 4, 3, 2.0}, Case{1, 256, 6, 4.0}}) {
    const auto channels = waveletLike(cs.rank, cs.n0, cs.levels, cs.scale, 99);
    expectStreamRoundTrip(channels);
    std::size_t count = 0, nonzero = 0;
    for (const auto& c : channels) {
      count += c.values.size();
      for (auto v : c.values) nonzero += v != 0;
    }
    const double paper = double(paperBytes(channels)), context = double(contextBytes(channels));
    std::printf("rank %zu scale %4.1f: %zu coefficients, %.1f%% nonzero, paper %.0f B (%.3f bits/coef), context %.0f B "
                "(%.3f bits/coef), ratio %.3f\n",
                cs.rank, cs.scale, count, 100.0 * double(nonzero) / double(count), paper, 8 * paper / double(count),
                context, 8 * context / double(count), context / paper);
    EXPECT_LT(context, 0.9 * paper);
  }
}

} // namespace
} // namespace splinewave::codec
