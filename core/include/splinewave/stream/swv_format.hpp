// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The .swv stream header and channel index (paper Table 2, "header for encode"; DESIGN.md
/// "Bitstream"). The byte-by-byte layout is documented in docs/swv-format.md and pinned by
/// golden-byte tests. Every multi-byte field is little-endian.
#include "splinewave/codec/bitplane_coder.hpp"
#include "splinewave/codec/coder_id.hpp"
#include "splinewave/codec/status.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/wavelet/pyramid.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace splinewave::stream {

inline constexpr std::array<std::uint8_t, 4> kMagic{'S', 'W', 'V', '1'};
/// Version 1: the paper's and the context coder's streams. Version 2 = version 1 plus the
/// bit-plane pass table after the constraints entry (coder 2 only); a writer uses the lowest
/// version that describes its stream, so paper / context streams keep their version-1 bytes.
inline constexpr std::uint16_t kVersion = 1;
inline constexpr std::uint16_t kBitplaneVersion = 2;
inline constexpr std::size_t kMaxRank = 8;      ///< axes of the original grid
inline constexpr std::size_t kMaxMetadataBytes = 1 << 20;
inline constexpr std::size_t kMaxConstraintBytes = std::size_t(1) << 30;

/// Entropy coder of the channels (codec/coder_id.hpp).
using Coder = codec::Coder;
/// The oracle that selected the coefficients (informational).
enum class OracleKind : std::uint8_t { None = 0, Greedy = 1, Magnitude = 2 };

/// A byte range of the stream with its CRC-32.
struct Section {
  std::uint64_t offset = 0; ///< from the first byte of the stream
  std::uint64_t length = 0;
  std::uint32_t crc = 0;    ///< CRC-32 (zlib) of the section's bytes
};

struct StreamHeader {
  std::vector<std::uint64_t> originalDims;  ///< R axes, as in the input grid (singletons kept)
  grid::ValueType sourceType = grid::ValueType::Float64;
  int order = 4;                            ///< B-spline order k (Table 2 "degree" = k − 1)
  int levels = 0;                           ///< M (Table 2 "iterationDepth")
  int quantBits = 12;                       ///< n of eq. (8) (Table 2 "quantBits")
  Coder coder = Coder::Paper;
  OracleKind oracle = OracleKind::Greedy;
  std::vector<std::uint32_t> coarseIntervals; ///< n_0 per active axis (dims > 1), D entries
  double valueMin = 0, valueMax = 1;        ///< normalisation x' = (x − min) / (max − min)
  double coeffMin = 0, coeffMax = 0;        ///< of the weighted coefficients (Table 2 min/maxValue)
  std::vector<double> bandWeights;          ///< Table 2 "weightArr": 1 + M(2^D − 1) entries
  std::vector<double> spacing, origin;      ///< R entries each
  std::string metadataJson;                 ///< georeference / NIfTI geometry / no-data value
  std::vector<std::uint8_t> huffmanTable;   ///< codec::kTableBytes (Table 2 "huffTable")
  Section mask;                             ///< no-data mask (zlib), length 0 if none
  std::vector<Section> channels;            ///< M + 1 channels, Fig. 7 order
  Section constraints;                      ///< §3.3 section, length 0 if none
  /// Coder::Bitplane only (version 2): per channel its top plane and the prefix length (from
  /// the channel's first byte) that decodes each complete pass; a client may stop at any pass.
  std::vector<codec::BitplanePasses> passes;
  std::uint32_t headerSize = 0;             ///< bytes of header + index (incl. header CRC)

  std::size_t activeRank() const { return coarseIntervals.size(); }
  /// The pyramid layout the header describes.
  wavelet::PyramidLayout layout() const;
  /// Active dims (original dims > 1).
  std::vector<std::size_t> activeDims() const;
  /// Total bytes of the stream (end of the last section).
  std::uint64_t streamSize() const;
};

/// Serialises \p h (its Section offsets must already be final; headerSize is computed).
std::vector<std::uint8_t> serializeHeader(StreamHeader& h);

/// Bytes needed before the header can be parsed: at least 10 (magic, version, headerSize);
/// returns the header size once those are present, or 0 if fewer than 10 bytes are given.
std::uint32_t peekHeaderSize(std::span<const std::uint8_t> prefix);

/// Parses and validates a header from \p bytes (which must hold at least headerSize bytes).
/// Reads versions 1 and 2. Rejects, before any allocation, wrong magic/version, coder 2 in a
/// version-1 stream, a pass table whose top plane is outside −1…30, with more ends than passes,
/// a pass end beyond its channel, rank > 8, a dims product > 2^34,
/// order outside 2…12, levels > 30, quantBits outside 2…31, unknown coder, inconsistent
/// coarse intervals, non-finite normalisation, an invalid Huffman table, sections that are not
/// contiguous in the order mask, channels, constraints, and a header CRC mismatch. The status
/// names the field and byte offset.
codec::Status parseHeader(std::span<const std::uint8_t> bytes, StreamHeader& h);

} // namespace splinewave::stream
