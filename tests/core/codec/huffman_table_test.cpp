// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/codec/huffman_table.hpp"

#include "core/codec/codec_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <queue>
#include <random>

namespace splinewave::codec {
namespace {

std::uint64_t kraftNumerator(const CodeLengths& lengths) {
  std::uint64_t sum = 0;
  for (auto len : lengths)
    if (len) sum += std::uint64_t{1} << (kMaxCodeLength - len);
  return sum;
}

std::uint64_t cost(const SymbolHistogram& histogram, const CodeLengths& lengths) {
  std::uint64_t total = 0;
  for (std::size_t s = 0; s < kSymbolCount; ++s) total += histogram[s] * lengths[s];
  return total;
}

/// Unlimited Huffman cost (sum of merged weights), the optimum the limited code must match when
/// no code would exceed the limit.
std::uint64_t huffmanCost(const SymbolHistogram& histogram) {
  std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<>> heap;
  for (auto count : histogram)
    if (count) heap.push(count);
  if (heap.size() == 1) return heap.top();
  std::uint64_t total = 0;
  while (heap.size() > 1) {
    const auto a = heap.top();
    heap.pop();
    const auto b = heap.top();
    heap.pop();
    total += a + b;
    heap.push(a + b);
  }
  return total;
}

void expectPrefixFree(const HuffmanTable& table) {
  for (int a = 0; a < kSymbolCount; ++a)
    for (int b = 0; b < kSymbolCount; ++b) {
      if (a == b || !table.hasCode(a) || !table.hasCode(b) || table.length(a) > table.length(b))
        continue;
      const auto prefix = table.code(b) >> (table.length(b) - table.length(a));
      EXPECT_NE(prefix, table.code(a)) << a << " is a prefix of " << b;
    }
}

TEST(CodecHuffmanTable, CanonicalCodesFollowLengthThenSymbolOrder) {
  CodeLengths lengths{};
  lengths[2] = 2;
  lengths[4] = 2;
  lengths[kEobSymbol] = 2;
  lengths[34] = 3;
  lengths[40] = 3;
  HuffmanTable table;
  ASSERT_TRUE(HuffmanTable::fromLengths(lengths, table).ok);
  EXPECT_EQ(table.code(2), 0b00u);
  EXPECT_EQ(table.code(4), 0b01u);
  EXPECT_EQ(table.code(kEobSymbol), 0b10u);
  EXPECT_EQ(table.code(34), 0b110u);
  EXPECT_EQ(table.code(40), 0b111u);
  EXPECT_FALSE(table.hasCode(0));
}

TEST(CodecHuffmanTable, BuiltTableSatisfiesKraftAndIsPrefixFree) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    SymbolHistogram histogram{};
    for (auto& count : histogram) count = rng() % 4 == 0 ? 0 : rng() % 100000;
    const HuffmanTable table = buildTable(histogram);
    EXPECT_LE(kraftNumerator(table.lengths()), std::uint64_t{1} << kMaxCodeLength);
    expectPrefixFree(table);
    for (int s = 0; s < kSymbolCount; ++s)
      EXPECT_EQ(table.hasCode(s), histogram[static_cast<std::size_t>(s)] != 0 || s == kEobSymbol);
  }
}

TEST(CodecHuffmanTable, BuiltTableIsAsShortAsUnlimitedHuffmanWhenWithinTheLimit) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    SymbolHistogram histogram{};
    for (auto& count : histogram) count = 1 + rng() % 1000;
    const HuffmanTable table = buildTable(histogram);
    EXPECT_EQ(cost(histogram, table.lengths()), huffmanCost(histogram));
  }
}

TEST(CodecHuffmanTable, FibonacciHistogramHoldsTheLengthLimit) {
  const SymbolHistogram histogram = testing::fibonacciHistogram();
  const HuffmanTable table = buildTable(histogram);
  int longest = 0;
  for (int s = 0; s < kSymbolCount; ++s) {
    EXPECT_TRUE(table.hasCode(s));
    longest = std::max(longest, table.length(s));
  }
  EXPECT_EQ(longest, kMaxCodeLength); // unlimited Huffman would need 63 bits
  EXPECT_EQ(kraftNumerator(table.lengths()), std::uint64_t{1} << kMaxCodeLength);
  expectPrefixFree(table);
}

TEST(CodecHuffmanTable, EmptyHistogramStillCodesEob) {
  const HuffmanTable table = buildTable(SymbolHistogram{});
  EXPECT_EQ(table.length(kEobSymbol), 1);
  for (int s = 0; s < kSymbolCount; ++s) {
    if (s != kEobSymbol) {
      EXPECT_FALSE(table.hasCode(s));
    }
  }
}

TEST(CodecHuffmanTable, SerializedTableIs40BytesAndRoundTrips) {
  SymbolHistogram histogram{};
  for (std::size_t s = 0; s < kSymbolCount; ++s) histogram[s] = s * s + 1;
  const HuffmanTable table = buildTable(histogram);
  const auto bytes = serializeTable(table);
  ASSERT_EQ(bytes.size(), kTableBytes);
  HuffmanTable parsed;
  ASSERT_TRUE(parseTable(bytes, parsed).ok);
  EXPECT_EQ(parsed.lengths(), table.lengths());
}

TEST(CodecHuffmanTable, SerializedLayoutIsFiveBitsPerSymbolMsbFirst) {
  CodeLengths lengths{};
  lengths[0] = 1;
  lengths[kEobSymbol] = 2;
  lengths[63] = 2;
  HuffmanTable table;
  ASSERT_TRUE(HuffmanTable::fromLengths(lengths, table).ok);
  const auto bytes = serializeTable(table);
  EXPECT_EQ(bytes[0], 0b00001000); // symbol 0: 00001, symbol 1: 000..
  // symbol 31 occupies bits 155..159 = low 5 bits of byte 19.
  EXPECT_EQ(bytes[19], 0b00000010);
  EXPECT_EQ(bytes[39], 0b00000010); // symbol 63: bits 315..319
}

TEST(CodecHuffmanTable, RejectsAllZeroLengths) {
  HuffmanTable table;
  const Status status = HuffmanTable::fromLengths(CodeLengths{}, table);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("zero"), std::string::npos);
}

TEST(CodecHuffmanTable, RejectsOversubscribedKraftSum) {
  CodeLengths lengths{};
  lengths[0] = 1;
  lengths[1] = 1;
  lengths[kEobSymbol] = 1;
  HuffmanTable table;
  const Status status = HuffmanTable::fromLengths(lengths, table);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.message.find("Kraft"), std::string::npos);
}

TEST(CodecHuffmanTable, RejectsLengthAboveLimit) {
  CodeLengths lengths{};
  lengths[kEobSymbol] = 1;
  lengths[5] = kMaxCodeLength + 1;
  HuffmanTable table;
  EXPECT_FALSE(HuffmanTable::fromLengths(lengths, table).ok);
}

TEST(CodecHuffmanTable, RejectsTableWithoutEob) {
  CodeLengths lengths{};
  lengths[0] = 1;
  lengths[1] = 1;
  HuffmanTable table;
  EXPECT_FALSE(HuffmanTable::fromLengths(lengths, table).ok);
}

TEST(CodecHuffmanTable, ParseRejectsTruncatedAndHostileBytes) {
  HuffmanTable table;
  std::vector<std::uint8_t> bytes(kTableBytes - 1, 0);
  Status status = parseTable(bytes, table);
  EXPECT_FALSE(status.ok);
  EXPECT_EQ(status.byteOffset, kTableBytes - 1);
  bytes.assign(kTableBytes, 0xFF); // every length 31 > 20
  EXPECT_FALSE(parseTable(bytes, table).ok);
  bytes.assign(kTableBytes, 0); // all zero
  EXPECT_FALSE(parseTable(bytes, table).ok);
}

TEST(CodecHuffmanTable, DecodesEverySymbolIncludingLongCodes) {
  const SymbolHistogram histogram = testing::fibonacciHistogram();
  const HuffmanTable table = buildTable(histogram);
  BitWriter writer;
  for (int s = 0; s < kSymbolCount; ++s) writer.writeBits(table.code(s), table.length(s));
  const auto bytes = writer.finish();
  BitReader reader(bytes);
  for (int s = 0; s < kSymbolCount; ++s) {
    reader.refill();
    ASSERT_EQ(table.decodeSymbol(reader), s);
  }
  EXPECT_FALSE(reader.error());
}

TEST(CodecHuffmanTable, IncompleteCodeRejectsUnusedPatterns) {
  CodeLengths lengths{};
  lengths[kEobSymbol] = 1; // code 0; pattern 1... is unused
  HuffmanTable table;
  ASSERT_TRUE(HuffmanTable::fromLengths(lengths, table).ok);
  const std::vector<std::uint8_t> bytes{0xFF, 0xFF, 0xFF};
  BitReader reader(bytes);
  reader.refill();
  EXPECT_EQ(table.decodeSymbol(reader), -1);
  const HuffmanTable empty;
  reader.refill();
  EXPECT_EQ(empty.decodeSymbol(reader), -1);
}

} // namespace
} // namespace splinewave::codec
