// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/codec/coefficient_coder.hpp"

#include "core/codec/codec_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "splinewave/error.hpp"

namespace splinewave::codec {
namespace {

constexpr std::int32_t kMaxValue = std::numeric_limits<std::int32_t>::max();

void expectRoundTrip(const std::vector<std::int32_t>& values) {
  const auto bytes = encodeCoefficients(values);
  std::vector<std::int32_t> decoded{42};
  const Status status = decodeCoefficients(bytes, values.size(), decoded);
  ASSERT_TRUE(status.ok) << status.message << " at " << status.byteOffset;
  EXPECT_EQ(decoded, values);
}

/// A table where symbols 2, 4, EOB and 34 (run of 3) have the 2-bit codes 00, 01, 10, 11.
HuffmanTable paperExampleTable() {
  CodeLengths lengths{};
  lengths[2] = 2;
  lengths[4] = 2;
  lengths[kEobSymbol] = 2;
  lengths[34] = 2;
  HuffmanTable table;
  EXPECT_TRUE(HuffmanTable::fromLengths(lengths, table).ok);
  return table;
}

TEST(CodecCoefficientCoder, TwoTuplesMatchThePaperExamples) {
  EXPECT_EQ(makeTwoTuple(17).bitCount, 5);
  EXPECT_EQ(makeTwoTuple(17).bits, 0b00001u);
  EXPECT_EQ(makeTwoTuple(-17).bitCount, 5);
  EXPECT_EQ(makeTwoTuple(-17).bits, 0b10001u);
  EXPECT_EQ(makeTwoTuple(5).bitCount, 3);
  EXPECT_EQ(makeTwoTuple(5).bits, 0b001u);
  EXPECT_EQ(makeTwoTuple(-5).bitCount, 3);
  EXPECT_EQ(makeTwoTuple(-5).bits, 0b101u);
  EXPECT_EQ(makeTwoTuple(1).bitCount, 1);
  EXPECT_EQ(makeTwoTuple(1).bits, 0u);
  EXPECT_EQ(makeTwoTuple(-1).bits, 1u);
  EXPECT_EQ(makeTwoTuple(kMaxValue).bitCount, 31);
  EXPECT_EQ(makeTwoTuple(-kMaxValue).bits, 0x7FFFFFFFu);
  for (std::int32_t v : {1, -1, 2, -2, 3, 17, -17, 5, -5, 1 << 30, -(1 << 30), kMaxValue, -kMaxValue}) {
    const TwoTuple t = makeTwoTuple(v);
    EXPECT_EQ(valueFromTwoTuple(t.bitCount, t.bits), v);
  }
}

TEST(CodecCoefficientCoder, PaperExampleEncodesAsPrinted) {
  // 17, -17, run of 3 zeros, 5, -5, EOB (trailing zeros dropped):
  // 01 00001 | 01 10001 | 11 | 00 001 | 00 101 | 10 | 0000 padding
  const HuffmanTable table = paperExampleTable();
  const std::vector<std::int32_t> values{17, -17, 0, 0, 0, 5, -5, 0, 0};
  const auto bytes = encodeChannel(table, values);
  EXPECT_EQ(bytes, (std::vector<std::uint8_t>{0x42, 0xC7, 0x09, 0x60}));
  std::vector<std::int32_t> decoded;
  ASSERT_TRUE(decodeChannel(table, bytes, values.size(), decoded).ok);
  EXPECT_EQ(decoded, values);
}

TEST(CodecCoefficientCoder, SelfContainedStreamGoldenBytes) {
  // Histogram {2:2, 4:2, EOB:1, 34:1} gives four 2-bit codes: the paper example bytes again,
  // after the 40-byte table (symbols 2 and 4 have length 00010, symbols 31 and 34 too).
  const auto bytes = encodeCoefficients(std::vector<std::int32_t>{17, -17, 0, 0, 0, 5, -5});
  std::vector<std::uint8_t> expected(kTableBytes, 0);
  expected[1] = 0x04;
  expected[2] = 0x01;
  expected[19] = 0x02;
  expected[21] = 0x04;
  for (int b : {0x42, 0xC7, 0x09, 0x60}) expected.push_back(static_cast<std::uint8_t>(b));
  EXPECT_EQ(bytes, expected);
}

TEST(CodecCoefficientCoder, RejectsInvalidHuffmanCode) {
  CodeLengths lengths{};
  lengths[kEobSymbol] = 1; // only code 0 exists
  HuffmanTable table;
  ASSERT_TRUE(HuffmanTable::fromLengths(lengths, table).ok);
  const std::vector<std::uint8_t> bytes{0xFF};
  std::vector<std::int32_t> decoded;
  const Status status = decodeChannel(table, bytes, 10, decoded);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("invalid Huffman code"), std::string::npos);
  EXPECT_EQ(status.byteOffset, 0u);
}

TEST(CodecCoefficientCoder, ExplicitTrailingZeroRunBeforeEobIsAccepted) {
  // The paper's pseudocode form: the last zeros coded as a run, then EOB.
  const HuffmanTable table = paperExampleTable();
  BitWriter writer;
  writer.writeBits(0b01, 2);
  writer.writeBits(0b00001, 5); // 17
  writer.writeBits(0b11, 2);    // 3 zeros
  writer.writeBits(0b10, 2);    // EOB
  const auto bytes = writer.finish();
  std::vector<std::int32_t> decoded;
  ASSERT_TRUE(decodeChannel(table, bytes, 4, decoded).ok);
  EXPECT_EQ(decoded, (std::vector<std::int32_t>{17, 0, 0, 0}));
  // Same bytes with count 6: EOB fills the remaining two zeros.
  ASSERT_TRUE(decodeChannel(table, bytes, 6, decoded).ok);
  EXPECT_EQ(decoded, (std::vector<std::int32_t>{17, 0, 0, 0, 0, 0}));
}

TEST(CodecCoefficientCoder, HistogramCountsRunsTuplesAndEob) {
  SymbolHistogram histogram{};
  std::vector<std::int32_t> values(70, 0);
  values[0] = 17;
  values[65] = -5; // run of 64 = 32 + 32 before it
  values[66] = 1;
  accumulateHistogram(values, histogram);
  EXPECT_EQ(histogram[4], 1u);
  EXPECT_EQ(histogram[63], 2u);
  EXPECT_EQ(histogram[2], 1u);
  EXPECT_EQ(histogram[0], 1u);
  EXPECT_EQ(histogram[kEobSymbol], 1u);
  std::uint64_t total = 0;
  for (auto c : histogram) total += c;
  EXPECT_EQ(total, 6u); // trailing zeros are not coded
}

TEST(CodecCoefficientCoder, EmptyAndAllZeroInputsRoundTrip) {
  expectRoundTrip({});
  expectRoundTrip(std::vector<std::int32_t>(1, 0));
  expectRoundTrip(std::vector<std::int32_t>(100000, 0));
  const auto bytes = encodeCoefficients(std::vector<std::int32_t>(100000, 0));
  EXPECT_EQ(bytes.size(), kTableBytes + 1); // just EOB
}

TEST(CodecCoefficientCoder, RunsOfExactly32_33_64ZerosRoundTrip) {
  for (int run : {31, 32, 33, 63, 64, 65, 96}) {
    std::vector<std::int32_t> values(static_cast<std::size_t>(run) + 2, 0);
    values.front() = 3;
    values.back() = -9;
    expectRoundTrip(values);
    std::vector<std::int32_t> leading(static_cast<std::size_t>(run) + 1, 0);
    leading.back() = 1;
    expectRoundTrip(leading);
  }
}

TEST(CodecCoefficientCoder, ExtremeValuesRoundTrip) {
  expectRoundTrip({kMaxValue, -kMaxValue, 1, -1, 0, kMaxValue, 0, 0, -kMaxValue, 1 << 30,
                   -(1 << 30), (1 << 30) - 1});
}

TEST(CodecCoefficientCoder, RandomSparseAndDenseVectorsRoundTrip) {
  std::mt19937_64 rng(2024);
  for (double density : {0.0, 0.001, 0.05, 0.3, 0.9, 1.0}) {
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<std::int32_t> values(static_cast<std::size_t>(1 + rng() % 20000));
      std::bernoulli_distribution nonzero(density);
      for (auto& v : values) {
        if (!nonzero(rng)) continue;
        const int bits = 1 + static_cast<int>(rng() % 31);
        const std::int64_t magnitude =
            std::max<std::int64_t>(1, static_cast<std::int64_t>(rng() >> (64 - bits)));
        v = static_cast<std::int32_t>((rng() & 1) ? -magnitude : magnitude);
      }
      expectRoundTrip(values);
    }
  }
}

TEST(CodecCoefficientCoder, ChannelsShareOneTableAndDecodeIndependently) {
  std::mt19937_64 rng(5);
  std::vector<std::vector<std::int32_t>> channels(4);
  SymbolHistogram histogram{};
  for (std::size_t c = 0; c < channels.size(); ++c) {
    channels[c].resize(100u << c);
    for (auto& v : channels[c]) v = rng() % (c + 2) == 0 ? static_cast<std::int32_t>(rng() % 200) - 100 : 0;
    accumulateHistogram(channels[c], histogram);
  }
  const HuffmanTable table = buildTable(histogram);
  std::vector<std::vector<std::uint8_t>> segments;
  for (const auto& channel : channels) segments.push_back(encodeChannel(table, channel));
  // Decode out of order: each segment stands alone.
  for (std::size_t c = channels.size(); c-- > 0;) {
    std::vector<std::int32_t> decoded;
    ASSERT_TRUE(decodeChannel(table, segments[c], channels[c].size(), decoded).ok);
    EXPECT_EQ(decoded, channels[c]);
  }
}

TEST(CodecCoefficientCoder, SymbolLevelPiecesShareOneBitStream) {
  const std::vector<std::int32_t> a{0, 0, 7, -1, 0}, b{-300, 0, 0, 0, 0, 0, 2};
  SymbolHistogram histogram{};
  accumulateHistogram(a, histogram);
  accumulateHistogram(b, histogram);
  const HuffmanTable table = buildTable(histogram);
  BitWriter writer;
  writeTable(table, writer);
  encodeSymbols(table, a, writer); // not byte aligned in between
  encodeSymbols(table, b, writer);
  const auto bytes = writer.finish();
  BitReader reader(bytes);
  HuffmanTable parsed;
  ASSERT_TRUE(readTable(reader, parsed).ok);
  std::vector<std::int32_t> decoded;
  ASSERT_TRUE(decodeSymbols(parsed, reader, a.size(), decoded).ok);
  EXPECT_EQ(decoded, a);
  ASSERT_TRUE(decodeSymbols(parsed, reader, b.size(), decoded).ok);
  EXPECT_EQ(decoded, b);
  EXPECT_LT(reader.bitsRemaining(), 8u);
}

TEST(CodecCoefficientCoder, EncoderRejectsMinimumInt32AndUncodedSymbols) {
  const std::vector<std::int32_t> bad{1, std::numeric_limits<std::int32_t>::min()};
  EXPECT_THROW(encodeCoefficients(bad), InvalidArgument);
  const HuffmanTable table = paperExampleTable();
  const std::vector<std::int32_t> uncoded{2}; // needs symbol 1
  EXPECT_THROW(encodeChannel(table, uncoded), InvalidArgument);
}

TEST(CodecCoefficientCoder, RejectsMissingEobAndOverrunningCount) {
  const HuffmanTable table = paperExampleTable();
  const std::vector<std::int32_t> values{17, -17, 0, 0, 0, 5, -5};
  const auto bytes = encodeChannel(table, values);
  std::vector<std::int32_t> decoded;
  Status status = decodeChannel(table, bytes, 6, decoded); // one value too many
  EXPECT_FALSE(status.ok);
  EXPECT_TRUE(decoded.empty());
  status = decodeChannel(table, bytes, 3, decoded); // run of 3 overruns
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("overruns"), std::string::npos);
  EXPECT_EQ(status.byteOffset, 1u);
  status = decodeChannel(table, std::span(bytes).first(3), values.size(), decoded);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("truncated"), std::string::npos);
}

TEST(CodecCoefficientCoder, RejectsTrailingBytesAndNonzeroPadding) {
  const HuffmanTable table = paperExampleTable();
  const std::vector<std::int32_t> values{17, -17, 0, 0, 0, 5, -5};
  auto bytes = encodeChannel(table, values);
  std::vector<std::int32_t> decoded;
  auto padded = bytes;
  padded.push_back(0);
  EXPECT_FALSE(decodeChannel(table, padded, values.size(), decoded).ok);
  bytes.back() |= 0x01; // a padding bit
  const Status status = decodeChannel(table, bytes, values.size(), decoded);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("padding"), std::string::npos);
}

TEST(CodecCoefficientCoder, RejectsHugeCountWithoutAllocating) {
  const auto bytes = encodeCoefficients(std::vector<std::int32_t>{1});
  std::vector<std::int32_t> decoded;
  const Status status = decodeCoefficients(bytes, kMaxCoefficientCount + 1, decoded);
  EXPECT_FALSE(status.ok);
  EXPECT_EQ(status.byteOffset, kTableBytes);
}

TEST(CodecCoefficientCoder, RejectsInvalidTableInStream) {
  auto bytes = encodeCoefficients(std::vector<std::int32_t>{1, 2, 3});
  std::fill(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(kTableBytes), 0);
  std::vector<std::int32_t> decoded;
  EXPECT_FALSE(decodeCoefficients(bytes, 3, decoded).ok);
  EXPECT_FALSE(decodeCoefficients(std::span(bytes).first(10), 3, decoded).ok);
}

/// Builds a channel with every symbol kind, long codes included.
std::vector<std::int32_t> hostileTestChannel() {
  std::mt19937_64 rng(99);
  std::vector<std::int32_t> values(1200, 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (rng() % 3) continue;
    const int bits = 1 + static_cast<int>(rng() % 31);
    values[i] = static_cast<std::int32_t>(std::max<std::uint64_t>(1, rng() >> (64 - bits)));
    if (rng() & 1) values[i] = -values[i];
  }
  return values;
}

TEST(CodecCoefficientCoder, EveryTruncationFailsCleanly) {
  const auto values = hostileTestChannel();
  SymbolHistogram histogram{};
  accumulateHistogram(values, histogram);
  const HuffmanTable table = buildTable(histogram);
  const auto bytes = encodeChannel(table, values);
  std::vector<std::int32_t> decoded;
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    // A copy of exactly `length` bytes so ASan sees any read past it.
    const std::vector<std::uint8_t> prefix(bytes.begin(),
                                           bytes.begin() + static_cast<std::ptrdiff_t>(length));
    const Status status = decodeChannel(table, prefix, values.size(), decoded);
    EXPECT_FALSE(status.ok) << "length " << length;
    EXPECT_LE(status.byteOffset, length);
  }
}

TEST(CodecCoefficientCoder, SingleBitFlipsNeverCrash) {
  const auto values = hostileTestChannel();
  const auto bytes = encodeCoefficients(values);
  std::vector<std::int32_t> decoded;
  std::size_t failures = 0;
  auto flipped = bytes;
  for (std::size_t i = 0; i < bytes.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      flipped[i] ^= static_cast<std::uint8_t>(1u << bit);
      const Status status = decodeCoefficients(flipped, values.size(), decoded);
      flipped[i] = bytes[i];
      if (status.ok) {
        EXPECT_EQ(decoded.size(), values.size());
      } else {
        ++failures;
        EXPECT_LE(status.byteOffset, flipped.size());
        EXPECT_FALSE(status.message.empty());
      }
    }
  EXPECT_GT(failures, 0u);
}

TEST(CodecCoefficientCoder, RandomGarbageNeverCrashes) {
  std::mt19937_64 rng(3);
  const auto table = buildTable(SymbolHistogram{1, 1, 1, 1, 1, 1, 1, 1});
  std::vector<std::int32_t> decoded;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> garbage(rng() % 64);
    for (auto& b : garbage) b = static_cast<std::uint8_t>(rng());
    (void)decodeChannel(table, garbage, rng() % 500, decoded);
    (void)decodeCoefficients(garbage, rng() % 500, decoded);
  }
}

TEST(CodecCoefficientCoder, GarbageWithLongCodesNeverCrashes) {
  SymbolHistogram histogram = testing::fibonacciHistogram();
  std::reverse(histogram.begin(), histogram.end()); // codes of every length 1..20, runs longest
  const HuffmanTable table = buildTable(histogram);
  std::mt19937_64 rng(17);
  std::vector<std::int32_t> decoded;
  std::size_t ok = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> garbage(1 + rng() % 48);
    for (auto& byte : garbage) byte = static_cast<std::uint8_t>(rng() | rng()); // dense ones
    if (decodeChannel(table, garbage, rng() % 2000, decoded).ok) ++ok;
  }
  EXPECT_LT(ok, 3000u);
}

} // namespace
} // namespace splinewave::codec
