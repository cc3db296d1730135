// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/codec/double_coder.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

namespace splinewave::codec {
namespace {

std::vector<std::uint64_t> patterns(const std::vector<double>& values) {
  std::vector<std::uint64_t> out;
  for (double v : values) out.push_back(std::bit_cast<std::uint64_t>(v));
  return out;
}

void expectBitExactRoundTrip(const std::vector<double>& values) {
  const auto bytes = encodeDoubles(values);
  std::vector<double> decoded{1.0};
  const Status status = decodeDoubles(bytes, values.size(), decoded);
  ASSERT_TRUE(status.ok) << status.message << " at " << status.byteOffset;
  EXPECT_EQ(patterns(decoded), patterns(values));
}

std::vector<double> randomWalk(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step(0.0, 0.5);
  std::vector<double> values(n);
  double x = 1234.5;
  for (auto& v : values) v = x += step(rng);
  return values;
}

TEST(CodecDoubleCoder, GoldenBytesPinTheFormat) {
  const std::vector<double> values{1.0, 1.0, -2.5};
  const std::vector<std::uint8_t> expected{0x00, 0x05, 0xFE, 0xFC, 0x00, 0x00, 0x00, 0x00,
                                           0x00, 0x08, 0x4F, 0x7E, 0x24, 0x89, 0x80, 0x00,
                                           0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(encodeDoubles(values), expected);
  std::vector<double> decoded;
  ASSERT_TRUE(decodeDoubles(expected, 3, decoded).ok);
  EXPECT_EQ(decoded, values);
}

TEST(CodecDoubleCoder, RejectsNonzeroFirstByteAndTrailingBytes) {
  auto bytes = encodeDoubles(std::vector<double>{1.0, 2.0, 3.0});
  std::vector<double> decoded;
  auto trailing = bytes;
  trailing.push_back(0);
  Status status = decodeDoubles(trailing, 3, decoded);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("left"), std::string::npos);
  bytes[0] = 1;
  status = decodeDoubles(bytes, 3, decoded);
  EXPECT_FALSE(status.ok);
  EXPECT_EQ(status.byteOffset, 0u);
  EXPECT_FALSE(decodeDoubles(std::span(bytes).first(4), 0, decoded).ok);
}

TEST(CodecDoubleCoder, RandomWalksRoundTripBitExactly) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) expectBitExactRoundTrip(randomWalk(5000, seed));
}

TEST(CodecDoubleCoder, SpecialValuesRoundTripBitExactly) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  expectBitExactRoundTrip({0.0, -0.0, 0.0, -0.0, std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(), 1e-310, -2.5e-320, 1e308,
                           -1e308, std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::lowest(), kInf, -kInf,
                           std::numeric_limits<double>::min(), 1.0, 1.0, 1.0, -1.0});
}

TEST(CodecDoubleCoder, NanPayloadsArePreserved) {
  std::vector<double> values;
  for (std::uint64_t payload : {0x7FF8000000000000ull, 0x7FF0000000000001ull, 0xFFF8DEADBEEF0001ull,
                                0x7FFFFFFFFFFFFFFFull, 0xFFF0000000000123ull})
    values.push_back(std::bit_cast<double>(payload));
  expectBitExactRoundTrip(values);
}

TEST(CodecDoubleCoder, ConstantsAndSingleValuesRoundTripAndCompress) {
  expectBitExactRoundTrip({});
  expectBitExactRoundTrip({3.25});
  expectBitExactRoundTrip({-0.0});
  const std::vector<double> constant(10000, 42.125);
  expectBitExactRoundTrip(constant);
  EXPECT_LT(encodeDoubles(constant).size(), 64u); // vs 80000 raw bytes
}

TEST(CodecDoubleCoder, RandomBitPatternsRoundTrip) {
  std::mt19937_64 rng(77);
  std::vector<double> values(4000);
  for (auto& v : values) v = std::bit_cast<double>(rng());
  expectBitExactRoundTrip(values);
}

TEST(CodecDoubleCoder, GridCoordinatesCompressWell) {
  std::vector<double> values;
  for (int i = 0; i < 4000; ++i) values.push_back(100.0 + 0.5 * (i / 4));
  expectBitExactRoundTrip(values);
  EXPECT_LT(encodeDoubles(values).size(), values.size() * 8 / 4);
}

TEST(CodecDoubleCoder, RejectsWrongCountAndHugeCount) {
  const auto values = randomWalk(100, 9);
  const auto bytes = encodeDoubles(values);
  std::vector<double> decoded;
  EXPECT_FALSE(decodeDoubles(bytes, values.size() + 1, decoded).ok);
  EXPECT_TRUE(decoded.empty());
  EXPECT_FALSE(decodeDoubles(bytes, values.size() - 1, decoded).ok);
  EXPECT_FALSE(decodeDoubles(bytes, kMaxDoubleCount + 1, decoded).ok);
  // A count far beyond what 5 bytes can hold stops quickly at the overrun.
  const std::vector<std::uint8_t> tiny{0, 0x12, 0x34, 0x56, 0x78};
  EXPECT_FALSE(decodeDoubles(tiny, kMaxDoubleCount, decoded).ok);
}

TEST(CodecDoubleCoder, EveryTruncationFailsCleanly) {
  const auto values = randomWalk(300, 4);
  const auto bytes = encodeDoubles(values);
  std::vector<double> decoded;
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    const std::vector<std::uint8_t> prefix(bytes.begin(),
                                           bytes.begin() + static_cast<std::ptrdiff_t>(length));
    const Status status = decodeDoubles(prefix, values.size(), decoded);
    EXPECT_FALSE(status.ok) << "length " << length;
    EXPECT_LE(status.byteOffset, length);
  }
}

TEST(CodecDoubleCoder, SingleBitFlipsNeverCrashOrHang) {
  const auto values = randomWalk(120, 5);
  const auto bytes = encodeDoubles(values);
  std::vector<double> decoded;
  std::size_t detected = 0;
  auto flipped = bytes;
  for (std::size_t i = 0; i < bytes.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      flipped[i] ^= static_cast<std::uint8_t>(1u << bit);
      const Status status = decodeDoubles(flipped, values.size(), decoded);
      flipped[i] = bytes[i];
      if (status.ok) {
        EXPECT_EQ(decoded.size(), values.size());
      } else {
        ++detected;
        EXPECT_LE(status.byteOffset, flipped.size());
      }
    }
  // The end-of-stream checks catch most damage.
  EXPECT_GT(detected, bytes.size() * 8 / 2);
}

TEST(CodecDoubleCoder, RandomGarbageNeverCrashes) {
  std::mt19937_64 rng(8);
  std::vector<double> decoded;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> garbage(rng() % 80);
    for (auto& b : garbage) b = static_cast<std::uint8_t>(rng());
    if (!garbage.empty() && (trial & 1)) garbage[0] = 0;
    (void)decodeDoubles(garbage, rng() % 1000, decoded);
  }
}

} // namespace
} // namespace splinewave::codec
