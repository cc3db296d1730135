// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The 64-symbol Huffman table of paper §3.2 (header field huffTable integer[64], Table 2):
/// construction from a histogram (length-limited, package-merge), canonical codes, the compact
/// serialized form, validation of untrusted tables and table-driven decoding.
///
/// Symbols: 0-30 = bit count of a nonzero value minus 1, 31 = EOB, 32-63 = zero run of length
/// symbol - 31 (1..32).
///
/// Serialized form (kTableBytes = 40 bytes): the 64 code lengths in symbol order, 5 bits each,
/// MSB first (BitWriter order); 0 = symbol unused, 1..20 = code length. Codes are canonical
/// (DEFLATE order): sorted by (length, symbol), each code is the previous code + 1, shifted
/// left when the length grows, so the lengths alone define the codes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "splinewave/codec/bit_reader.hpp"
#include "splinewave/codec/bit_writer.hpp"
#include "splinewave/codec/status.hpp"

namespace splinewave::codec {

inline constexpr int kSymbolCount = 64;       ///< Huffman alphabet size (paper: 64 entries)
inline constexpr int kEobSymbol = 31;         ///< 'EOB' (end of bitstream)
inline constexpr int kFirstRunSymbol = 32;    ///< zero run of length 1; 63 = run of 32
inline constexpr int kMaxRunLength = 32;      ///< longest zero run one symbol codes
inline constexpr int kMaxCodeLength = 20;     ///< length limit of every code
inline constexpr int kTableLengthBits = 5;    ///< bits per stored code length
inline constexpr std::size_t kTableBytes = kSymbolCount * kTableLengthBits / 8; ///< 40

/// Occurrences of each symbol in the data a table is built for.
using SymbolHistogram = std::array<std::uint64_t, kSymbolCount>;
/// Code length of each symbol; 0 = no code.
using CodeLengths = std::array<std::uint8_t, kSymbolCount>;

/// A validated canonical prefix code over the 64 symbols plus its decoding tables. Invariants
/// (checked by fromLengths): every length <= kMaxCodeLength, Kraft sum <= 1, EOB has a code.
/// The code may be incomplete (Kraft sum < 1); unused bit patterns decode as errors.
class HuffmanTable {
public:
  /// An empty table: no symbol has a code, decodeSymbol() always fails.
  HuffmanTable() = default;

  /// Validates \p lengths and builds the canonical codes and decoding tables into \p out.
  /// Fails (out untouched) when a length exceeds kMaxCodeLength, the Kraft sum exceeds 1, all
  /// lengths are 0, or EOB has no code (every channel ends with EOB). byteOffset is 0.
  static Status fromLengths(const CodeLengths& lengths, HuffmanTable& out);

  /// All 64 code lengths (0 = no code).
  const CodeLengths& lengths() const { return m_lengths; }
  /// Code length of \p symbol (0..63), 0 when it has no code.
  int length(int symbol) const { return m_lengths[static_cast<std::size_t>(symbol)]; }
  /// Canonical code of \p symbol in its low length(symbol) bits.
  std::uint32_t code(int symbol) const { return m_codes[static_cast<std::size_t>(symbol)]; }
  /// True when \p symbol has a code.
  bool hasCode(int symbol) const { return length(symbol) != 0; }

  /// Decodes one symbol from \p reader, which must have been refill()ed so that at least
  /// kMaxCodeLength bits are in its window (or the buffer is near its end). Returns the symbol
  /// (0..63) or -1 when the next bits are no code of this table; on a read past the end the
  /// reader's error() is set (the returned symbol is then meaningless).
  int decodeSymbol(BitReader& reader) const {
    const std::uint32_t entry = m_fastLookup[reader.peek(kLookupBits)];
    if (entry != 0) {
      reader.consume(static_cast<int>(entry & 31u));
      return static_cast<int>(entry >> 5);
    }
    return decodeSlow(reader);
  }

  /// Bits of the direct lookup table (codes up to this length decode in one step).
  static constexpr int kLookupBits = 11;

private:
  int decodeSlow(BitReader& reader) const;

  CodeLengths m_lengths{};
  std::array<std::uint32_t, kSymbolCount> m_codes{};
  /// Per peeked kLookupBits bits: (symbol << 5) | length, or 0 for "longer code or invalid".
  std::vector<std::uint16_t> m_fastLookup = std::vector<std::uint16_t>(1u << kLookupBits, 0);
  /// Canonical decoding by length: codes of length l are m_firstCode[l] .. + m_countOfLength[l]
  /// - 1 and map to m_sortedSymbols[m_firstIndex[l] + (code - m_firstCode[l])].
  std::array<std::uint32_t, kMaxCodeLength + 1> m_firstCode{};
  std::array<std::uint32_t, kMaxCodeLength + 1> m_countOfLength{};
  std::array<std::uint32_t, kMaxCodeLength + 1> m_firstIndex{};
  std::array<std::uint8_t, kSymbolCount> m_sortedSymbols{};
};

/// Builds the optimal length-limited (<= kMaxCodeLength) prefix code for \p histogram by
/// package-merge, then canonical codes. EOB is always given a code (its count is taken as at
/// least 1) since every channel ends with it; symbols with count 0 get no code. A single
/// coded symbol gets length 1. Never fails.
HuffmanTable buildTable(const SymbolHistogram& histogram);

/// Appends the table's 64 code lengths, kTableLengthBits each (kTableBytes bytes when the
/// writer is byte aligned), to \p writer.
void writeTable(const HuffmanTable& table, BitWriter& writer);

/// Reads 64 code lengths written by writeTable() from \p reader and validates them
/// (HuffmanTable::fromLengths). Fails on truncation or an invalid table; byteOffset is the
/// reader's byte offset at the failure.
Status readTable(BitReader& reader, HuffmanTable& table);

/// Serializes \p table to exactly kTableBytes bytes (writeTable on a fresh writer).
std::vector<std::uint8_t> serializeTable(const HuffmanTable& table);

/// Parses kTableBytes bytes written by serializeTable(); fails if \p bytes is shorter than
/// kTableBytes or the table is invalid. Bytes after the first kTableBytes are ignored.
Status parseTable(std::span<const std::uint8_t> bytes, HuffmanTable& table);

} // namespace splinewave::codec
