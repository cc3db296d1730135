// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/codec/range_coder.hpp"

#include <gtest/gtest.h>

#include <random>

namespace splinewave::codec {
namespace {

TEST(CodecArithRangeCoder, RoundTripsSkewedBitsAndConsumesExactlyAllBytes) {
  std::mt19937_64 rng(1);
  for (double pOne : {0.0, 0.001, 0.1, 0.5, 0.9, 1.0}) {
    std::bernoulli_distribution draw(pOne);
    std::vector<unsigned> bits(20000);
    for (auto& b : bits) b = draw(rng) ? 1u : 0u;
    std::array<BitModel, 4> encModels{};
    RangeEncoder encoder;
    for (std::size_t i = 0; i < bits.size(); ++i) encoder.encodeBit(encModels[i % 4], bits[i]);
    const auto bytes = encoder.finish();
    EXPECT_EQ(bytes.front(), 0);
    std::array<BitModel, 4> decModels{};
    RangeDecoder decoder(bytes);
    for (std::size_t i = 0; i < bits.size(); ++i)
      ASSERT_EQ(decoder.decodeBit(decModels[i % 4]), bits[i]) << "p " << pOne << " i " << i;
    EXPECT_TRUE(decoder.finishedCleanly()) << "p " << pOne;
  }
}

TEST(CodecArithRangeCoder, AdaptiveModelCompressesSkewedData) {
  BitModel model;
  RangeEncoder encoder;
  for (int i = 0; i < 80000; ++i) encoder.encodeBit(model, i % 100 == 0 ? 1u : 0u);
  const auto bytes = encoder.finish();
  EXPECT_LT(bytes.size(), 2000u); // ~0.08 bits/bit entropy + adaptation cost vs 10000 raw bytes
}

TEST(CodecArithRangeCoder, DirectBitsAndBitTreesRoundTrip) {
  std::mt19937 rng(2); // 32-bit results
  std::vector<std::uint32_t> direct(3000), symbols(3000);
  RangeEncoder encoder;
  BitTreeModel<6> encTree;
  for (std::size_t i = 0; i < direct.size(); ++i) {
    direct[i] = static_cast<std::uint32_t>(rng());
    symbols[i] = static_cast<std::uint32_t>(rng() % 64);
    encoder.encodeDirectBits(direct[i], 32);
    encTree.encode(encoder, symbols[i]);
    encTree.encode(encoder, symbols[i] & 7u, 3);
  }
  const auto bytes = encoder.finish();
  RangeDecoder decoder(bytes);
  BitTreeModel<6> decTree;
  for (std::size_t i = 0; i < direct.size(); ++i) {
    ASSERT_EQ(decoder.decodeDirectBits(32), direct[i]);
    ASSERT_EQ(decTree.decode(decoder), symbols[i]);
    ASSERT_EQ(decTree.decode(decoder, 3), symbols[i] & 7u);
  }
  EXPECT_TRUE(decoder.finishedCleanly());
}

TEST(CodecArithRangeCoder, EmptyStreamIsFiveBytes) {
  RangeEncoder encoder;
  const auto bytes = encoder.finish();
  EXPECT_EQ(bytes, (std::vector<std::uint8_t>{0, 0, 0, 0, 0}));
  RangeDecoder decoder(bytes);
  EXPECT_TRUE(decoder.finishedCleanly());
}

TEST(CodecArithRangeCoder, DecoderFlagsShortAndCorruptInput) {
  const std::vector<std::uint8_t> shortInput{0, 1};
  RangeDecoder shortDecoder(shortInput);
  EXPECT_TRUE(shortDecoder.overrun());
  EXPECT_FALSE(shortDecoder.finishedCleanly());
  const std::vector<std::uint8_t> badFirst{7, 0, 0, 0, 0};
  EXPECT_TRUE(RangeDecoder(badFirst).corrupt());
  const std::vector<std::uint8_t> maxCode{0, 0xFF, 0xFF, 0xFF, 0xFF};
  EXPECT_TRUE(RangeDecoder(maxCode).corrupt());
  RangeDecoder empty{std::span<const std::uint8_t>{}};
  BitModel model;
  for (int i = 0; i < 1000; ++i) (void)empty.decodeBit(model); // keeps returning, never reads
  EXPECT_TRUE(empty.overrun());
}

} // namespace
} // namespace splinewave::codec
