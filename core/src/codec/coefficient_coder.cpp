// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §3.2 "Coding and Bit Allocation": 2-tuples (bit count, value with the sign in the top
// bit), zero run lengths up to 2^5 = 32, EOB, Huffman symbols 0-30 / 31 / 32-63, and the
// pseudocode loop (WriteBits(hufflen[j+31], huffcode[j+31]) for a run of j zeros,
// WriteBits(hufflen[first-1], huffcode[first-1]); WriteBits(first, second) for a nonzero,
// WriteBits(hufflen[31], huffcode[31]) at the end). See coefficient_coder.hpp for the layout and
// the trailing-zero decision.
#include "splinewave/codec/coefficient_coder.hpp"

#include <bit>
#include <cassert>
#include <limits>
#include <string>

#include "splinewave/error.hpp"

namespace splinewave::codec {
namespace {

constexpr std::int32_t kInvalidValue = std::numeric_limits<std::int32_t>::min();

void rejectInvalidValue(std::size_t index) {
  throw InvalidArgument("coefficient coder: value " + std::to_string(index) +
                        " is -2^31; quantized coefficients must satisfy |v| < 2^31");
}

/// Index one past the last nonzero value (0 if all are zero).
std::size_t codedLength(std::span<const std::int32_t> values) {
  std::size_t end = values.size();
  while (end > 0 && values[end - 1] == 0) --end;
  return end;
}

/// Calls onRun(runLength) / onValue(index) in symbol order for values[0, end).
template <class OnRun, class OnValue>
void forEachSymbol(std::span<const std::int32_t> values, std::size_t end, OnRun onRun,
                   OnValue onValue) {
  std::size_t i = 0;
  while (i < end) {
    if (values[i] == 0) {
      int run = 0;
      while (i < end && run < kMaxRunLength && values[i] == 0) {
        ++i;
        ++run;
      }
      onRun(run);
    } else {
      if (values[i] == kInvalidValue) rejectInvalidValue(i);
      onValue(i);
      ++i;
    }
  }
}

Status fail(std::vector<std::int32_t>& out, std::string what, std::uint64_t offset) {
  out.clear();
  return Status::failure(std::move(what), offset);
}

} // namespace

TwoTuple makeTwoTuple(std::int32_t value) {
  assert(value != 0 && value != kInvalidValue);
  const std::uint32_t magnitude =
      value < 0 ? static_cast<std::uint32_t>(-static_cast<std::int64_t>(value))
                : static_cast<std::uint32_t>(value);
  const int bitCount = static_cast<int>(std::bit_width(magnitude));
  const std::uint32_t top = std::uint32_t{1} << (bitCount - 1);
  return TwoTuple{bitCount, value < 0 ? magnitude : (magnitude & ~top)};
}

std::int32_t valueFromTwoTuple(int bitCount, std::uint32_t bits) {
  assert(bitCount >= 1 && bitCount <= 31);
  const std::uint32_t top = std::uint32_t{1} << (bitCount - 1);
  const auto magnitude = static_cast<std::int32_t>(bits | top);
  return (bits & top) ? -magnitude : magnitude;
}

void accumulateHistogram(std::span<const std::int32_t> values, SymbolHistogram& histogram) {
  forEachSymbol(
      values, codedLength(values), [&](int run) { ++histogram[static_cast<std::size_t>(31 + run)]; },
      [&](std::size_t i) {
        ++histogram[static_cast<std::size_t>(makeTwoTuple(values[i]).bitCount - 1)];
      });
  ++histogram[kEobSymbol];
}

void encodeSymbols(const HuffmanTable& table, std::span<const std::int32_t> values,
                   BitWriter& writer) {
  auto writeSymbol = [&](int symbol) {
    if (!table.hasCode(symbol))
      throw InvalidArgument("coefficient coder: symbol " + std::to_string(symbol) +
                            " has no code in the Huffman table");
    writer.writeBits(table.code(symbol), table.length(symbol));
  };
  forEachSymbol(
      values, codedLength(values), [&](int run) { writeSymbol(31 + run); },
      [&](std::size_t i) {
        const TwoTuple tuple = makeTwoTuple(values[i]);
        writeSymbol(tuple.bitCount - 1);
        writer.writeBits(tuple.bits, tuple.bitCount);
      });
  writeSymbol(kEobSymbol);
}

Status decodeSymbols(const HuffmanTable& table, BitReader& reader, std::size_t count,
                     std::vector<std::int32_t>& out) {
  out.clear();
  if (count > kMaxCoefficientCount)
    return fail(out,
                "coefficient count " + std::to_string(count) + " exceeds the decoder limit of " +
                    std::to_string(kMaxCoefficientCount),
                reader.byteOffset());
  out.assign(count, 0);
  std::int32_t* const data = out.data();
  std::size_t i = 0;
  for (;;) {
    reader.refill(); // >= 57 bits: one code (<= 20) plus value bits (<= 31)
    const std::uint64_t symbolOffset = reader.byteOffset();
    const int symbol = table.decodeSymbol(reader);
    if (reader.error())
      return fail(out, "coefficient channel truncated (no EOB)", symbolOffset);
    if (symbol < 0) return fail(out, "invalid Huffman code", symbolOffset);
    if (symbol >= kFirstRunSymbol) {
      const auto run = static_cast<std::size_t>(symbol - kEobSymbol);
      if (run > count - i)
        return fail(out,
                    "zero run of " + std::to_string(run) + " overruns the coefficient count " +
                        std::to_string(count) + " at index " + std::to_string(i),
                    symbolOffset);
      i += run;
    } else if (symbol == kEobSymbol) {
      return Status::success();
    } else {
      if (i == count)
        return fail(out,
                    "more coefficients than the count " + std::to_string(count) + " before EOB",
                    symbolOffset);
      const int bitCount = symbol + 1;
      const std::uint32_t bits = reader.peek(bitCount);
      reader.consume(bitCount);
      if (reader.error())
        return fail(out, "coefficient channel truncated inside a value", symbolOffset);
      data[i++] = valueFromTwoTuple(bitCount, bits);
    }
  }
}

std::vector<std::uint8_t> encodeChannel(const HuffmanTable& table,
                                        std::span<const std::int32_t> values) {
  BitWriter writer;
  encodeSymbols(table, values, writer);
  return writer.finish();
}

Status decodeChannel(const HuffmanTable& table, std::span<const std::uint8_t> segment,
                     std::size_t count, std::vector<std::int32_t>& out) {
  BitReader reader(segment);
  Status status = decodeSymbols(table, reader, count, out);
  if (!status.ok) return status;
  const std::uint64_t remaining = reader.bitsRemaining();
  if (remaining >= 8)
    return fail(out,
                std::to_string(remaining / 8) + " unexpected byte(s) after the channel's EOB",
                reader.byteOffset() + (remaining % 8 ? 1 : 0));
  if (remaining > 0) {
    reader.refill();
    if (reader.peek(static_cast<int>(remaining)) != 0)
      return fail(out, "nonzero padding bits after the channel's EOB", reader.byteOffset());
  }
  return Status::success();
}

std::vector<std::uint8_t> encodeCoefficients(std::span<const std::int32_t> values) {
  SymbolHistogram histogram{};
  accumulateHistogram(values, histogram);
  const HuffmanTable table = buildTable(histogram);
  std::vector<std::uint8_t> bytes = serializeTable(table);
  const std::vector<std::uint8_t> channel = encodeChannel(table, values);
  bytes.insert(bytes.end(), channel.begin(), channel.end());
  return bytes;
}

Status decodeCoefficients(std::span<const std::uint8_t> bytes, std::size_t count,
                          std::vector<std::int32_t>& out) {
  HuffmanTable table;
  Status status = parseTable(bytes, table);
  if (!status.ok) {
    out.clear();
    return status;
  }
  status = decodeChannel(table, bytes.subspan(kTableBytes), count, out);
  if (!status.ok) status.byteOffset += kTableBytes;
  return status;
}

} // namespace splinewave::codec
