// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/codec/bit_writer.hpp"

#include <gtest/gtest.h>

#include "splinewave/codec/bit_reader.hpp"

namespace splinewave::codec {
namespace {

TEST(CodecBitWriter, PacksMostSignificantBitFirst) {
  BitWriter writer;
  writer.writeBits(0b101, 3);
  writer.writeBits(0b00001, 5);
  writer.writeBits(0xABCD, 16);
  writer.writeBit(true);
  EXPECT_EQ(writer.bitCount(), 25u);
  const auto bytes = writer.finish();
  ASSERT_EQ(bytes.size(), 4u);
  EXPECT_EQ(bytes[0], 0b10100001);
  EXPECT_EQ(bytes[1], 0xAB);
  EXPECT_EQ(bytes[2], 0xCD);
  EXPECT_EQ(bytes[3], 0x80); // one bit then zero padding
}

TEST(CodecBitWriter, IgnoresBitsAboveCountAndWritesFullWords) {
  BitWriter writer;
  writer.writeBits(0xFFFFFFF0u, 4); // only 0000
  writer.writeBits(0xDEADBEEFu, 32);
  writer.writeBits(0, 0);
  const auto bytes = writer.finish();
  ASSERT_EQ(bytes.size(), 5u);
  EXPECT_EQ(bytes[0], 0x0D);
  EXPECT_EQ(bytes[1], 0xEA);
  EXPECT_EQ(bytes[2], 0xDB);
  EXPECT_EQ(bytes[3], 0xEE);
  EXPECT_EQ(bytes[4], 0xF0);
}

TEST(CodecBitWriter, AlignToBytePadsWithZeros) {
  BitWriter writer;
  writer.writeBits(1, 1);
  writer.alignToByte();
  EXPECT_EQ(writer.bitCount(), 8u);
  writer.alignToByte();
  EXPECT_EQ(writer.bitCount(), 8u);
  writer.writeBits(0xFF, 8);
  const auto bytes = writer.finish();
  ASSERT_EQ(bytes.size(), 2u);
  EXPECT_EQ(bytes[0], 0x80);
  EXPECT_EQ(bytes[1], 0xFF);
}

TEST(CodecBitWriter, FinishLeavesWriterEmptyAndReusable) {
  BitWriter writer;
  writer.writeBits(7, 3);
  EXPECT_EQ(writer.finish().size(), 1u);
  EXPECT_EQ(writer.bitCount(), 0u);
  EXPECT_TRUE(writer.finish().empty());
  writer.writeBits(0xAA, 8);
  EXPECT_EQ(writer.finish(), std::vector<std::uint8_t>{0xAA});
}

TEST(CodecBitWriter, RoundTripsRandomFieldsThroughReader) {
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::uint32_t>(state >> 32);
  };
  std::vector<std::pair<std::uint32_t, int>> fields;
  BitWriter writer;
  for (int i = 0; i < 5000; ++i) {
    const int count = static_cast<int>(next() % 33);
    const std::uint32_t value = count == 32 ? next() : next() & ((1u << count) - 1);
    fields.emplace_back(value, count);
    writer.writeBits(value, count);
  }
  const auto bytes = writer.finish();
  BitReader reader(bytes);
  for (const auto& [value, count] : fields) ASSERT_EQ(reader.readBits(count), value);
  EXPECT_FALSE(reader.error());
  EXPECT_LT(reader.bitsRemaining(), 8u);
}

} // namespace
} // namespace splinewave::codec
