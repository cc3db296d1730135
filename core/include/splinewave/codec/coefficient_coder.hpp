// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The entropy coder of paper §3.2 for quantized wavelet coefficients: nonzero values become
/// 2-tuples (bit count, value bits with the sign in the top bit), zeros become run-length symbols
/// (runs of 1..32), every channel ends with EOB; all symbols are Huffman coded with one table.
///
/// Bit layout of one channel segment (MSB first, zero padded to a byte boundary):
///   for each symbol: its Huffman code; for symbols 0-30 (bit count b = symbol + 1) followed by
///   the b value bits: |v| with its leading 1 replaced by the sign (1 = negative):
///   17 -> (5, 00001), -17 -> (5, 10001), 5 -> (3, 001), -5 -> (3, 101).
///   Zero runs of length r (1..32) are symbol 31 + r; runs longer than 32 are split into runs of
///   32 and a remainder. EOB (31) ends the segment.
/// Decision on trailing zeros: the encoder drops the zeros after the last nonzero value and
/// writes EOB right after it (the paper: EOB "allows the encoding of long sequences of zero
/// coefficients in the least significant positions"); the decoder fills zeros up to the known
/// count. The decoder also accepts explicit trailing runs followed by EOB (the paper's pseudocode
/// form). It rejects runs or values beyond the count, a missing EOB, nonzero padding bits and
/// bytes after the segment.
///
/// Streams use one table for all channels: accumulateHistogram() over every channel,
/// buildTable(), writeTable() into the header, then encodeChannel() per channel; each channel is
/// an independent byte-aligned segment decodable on its own with decodeChannel().
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "splinewave/codec/bit_reader.hpp"
#include "splinewave/codec/bit_writer.hpp"
#include "splinewave/codec/huffman_table.hpp"
#include "splinewave/codec/status.hpp"

namespace splinewave::codec {

/// Largest coefficient count a decoder accepts for one call (2^30 values, 4 GiB of output):
/// bounds what a hostile count can make it allocate. Callers validate counts against the
/// stream header's dims before that.
inline constexpr std::size_t kMaxCoefficientCount = std::size_t{1} << 30;

/// The paper's 2-tuple of a nonzero value (Make2Tupel).
struct TwoTuple {
  int bitCount = 0;        ///< b = number of bits of |v|, 1..31 (Huffman symbol b - 1)
  std::uint32_t bits = 0;  ///< |v| in b bits, top bit replaced by the sign (1 = negative)
};

/// The 2-tuple of \p value. Precondition: value != 0 and value != INT32_MIN (|v| < 2^31).
TwoTuple makeTwoTuple(std::int32_t value);

/// The value of 2-tuple (\p bitCount in 1..31, \p bits in its low bitCount bits); inverse of
/// makeTwoTuple.
std::int32_t valueFromTwoTuple(int bitCount, std::uint32_t bits);

/// Adds the symbols encodeSymbols() will emit for \p values (including the final EOB) to
/// \p histogram. Call once per channel with the same histogram to build one table for a stream.
/// Throws InvalidArgument if a value is INT32_MIN.
void accumulateHistogram(std::span<const std::int32_t> values, SymbolHistogram& histogram);

/// Appends the symbols of \p values (runs, 2-tuples, trailing zeros dropped, EOB) coded with
/// \p table to \p writer; does not align. Throws InvalidArgument if a value is INT32_MIN or a
/// needed symbol has no code in \p table (the table was not built from a histogram covering
/// \p values).
void encodeSymbols(const HuffmanTable& table, std::span<const std::int32_t> values,
                   BitWriter& writer);

/// Decodes symbols from \p reader until EOB into exactly \p count values in \p out (replacing its
/// content; zeros after the last coded value). Fails on an invalid code, a zero run or value past
/// \p count, a read past the end, or count > kMaxCoefficientCount; then out is empty and
/// byteOffset is the offset (relative to the reader's buffer) where decoding stopped. The reader
/// is left just after the EOB code on success.
Status decodeSymbols(const HuffmanTable& table, BitReader& reader, std::size_t count,
                     std::vector<std::int32_t>& out);

/// One channel as an independent byte-aligned segment: encodeSymbols() + zero padding.
/// Throws like encodeSymbols().
std::vector<std::uint8_t> encodeChannel(const HuffmanTable& table,
                                        std::span<const std::int32_t> values);

/// Decodes a segment written by encodeChannel() into \p count values. Fails like
/// decodeSymbols(), and also when padding bits after EOB are nonzero or bytes follow the
/// segment's last byte.
Status decodeChannel(const HuffmanTable& table, std::span<const std::uint8_t> segment,
                     std::size_t count, std::vector<std::int32_t>& out);

/// Self-contained single-channel form: serialized table (kTableBytes) followed by the channel
/// segment, table built from \p values. Throws InvalidArgument for INT32_MIN.
std::vector<std::uint8_t> encodeCoefficients(std::span<const std::int32_t> values);

/// Decodes encodeCoefficients() output into \p count values. Fails on an invalid or truncated
/// table and like decodeChannel() (offsets relative to \p bytes).
Status decodeCoefficients(std::span<const std::uint8_t> bytes, std::size_t count,
                          std::vector<std::int32_t>& out);

} // namespace splinewave::codec
