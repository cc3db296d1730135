// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/codec/bit_reader.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace splinewave::codec {
namespace {

TEST(CodecBitReader, ReadsMostSignificantBitFirst) {
  const std::vector<std::uint8_t> bytes{0b10100001, 0xAB, 0xCD};
  BitReader reader(bytes);
  EXPECT_EQ(reader.readBits(3), 0b101u);
  EXPECT_EQ(reader.readBits(5), 0b00001u);
  EXPECT_EQ(reader.bitPosition(), 8u);
  EXPECT_EQ(reader.readBits(16), 0xABCDu);
  EXPECT_EQ(reader.bitsRemaining(), 0u);
  EXPECT_FALSE(reader.error());
}

TEST(CodecBitReader, ReadingPastTheEndSetsErrorAndReturnsZero) {
  const std::vector<std::uint8_t> bytes{0xFF};
  BitReader reader(bytes);
  EXPECT_EQ(reader.readBits(4), 0xFu);
  EXPECT_EQ(reader.readBits(5), 0u); // only 4 bits left
  EXPECT_TRUE(reader.error());
  EXPECT_EQ(reader.readBits(1), 0u);
  EXPECT_EQ(reader.bitsRemaining(), 0u);
  EXPECT_EQ(reader.byteOffset(), 1u);
}

TEST(CodecBitReader, EmptyBufferFailsOnFirstRead) {
  BitReader reader(std::span<const std::uint8_t>{});
  EXPECT_EQ(reader.bitsRemaining(), 0u);
  EXPECT_EQ(reader.readBits(0), 0u);
  EXPECT_FALSE(reader.error());
  EXPECT_EQ(reader.readBit(), false);
  EXPECT_TRUE(reader.error());
}

TEST(CodecBitReader, PeekPadsWithZerosPastTheEnd) {
  const std::vector<std::uint8_t> bytes{0xC0};
  BitReader reader(bytes);
  reader.refill();
  EXPECT_EQ(reader.peek(12), 0xC00u);
  reader.consume(8);
  EXPECT_FALSE(reader.error());
  reader.consume(1);
  EXPECT_TRUE(reader.error());
}

TEST(CodecBitReader, ReadsAcrossTheFastAndByteWiseRefillPaths) {
  std::vector<std::uint8_t> bytes(37);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 37 + 11);
  for (int width = 1; width <= 32; ++width) {
    BitReader reader(bytes);
    std::uint64_t bit = 0;
    while (bit + static_cast<std::uint64_t>(width) <= bytes.size() * 8) {
      std::uint32_t expected = 0;
      for (int k = 0; k < width; ++k) {
        const std::uint64_t b = bit + static_cast<std::uint64_t>(k);
        expected = (expected << 1) | ((bytes[b / 8] >> (7 - b % 8)) & 1u);
      }
      ASSERT_EQ(reader.readBits(width), expected) << "width " << width << " bit " << bit;
      bit += static_cast<std::uint64_t>(width);
    }
    EXPECT_FALSE(reader.error());
    EXPECT_EQ(reader.bitsRemaining(), bytes.size() * 8 - bit);
  }
}

TEST(CodecBitReader, AlignToByteSkipsToNextByte) {
  const std::vector<std::uint8_t> bytes{0xFF, 0x5A};
  BitReader reader(bytes);
  reader.readBits(3);
  reader.alignToByte();
  EXPECT_EQ(reader.byteOffset(), 1u);
  EXPECT_EQ(reader.readBits(8), 0x5Au);
  EXPECT_FALSE(reader.error());
}

} // namespace
} // namespace splinewave::codec
