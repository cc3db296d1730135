// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Inspection of a whole .swv stream (docs/swv-format.md): its header, and every section of the
/// channel index checked against its CRC-32 and entropy-decoded, with the quantised integers of
/// each channel on request. Safe on untrusted bytes: problems are reported with byte offsets,
/// never thrown. Used by `splinewave info`, `compress --dump-quantized` and the studio.
#include "splinewave/codec/status.hpp"
#include "splinewave/stream/swv_format.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace splinewave::stream {

/// One section (channel, mask, constraints) as found in the bytes.
struct SectionStatus {
  Section section;
  bool ok = true;
  std::string problem;             ///< with the byte offset, when not ok
};

struct ChannelStatus : SectionStatus {
  std::size_t coefficients = 0;    ///< the channel's coefficient count (from the layout)
  std::size_t nonzero = 0;         ///< decoded nonzero integers (when ok)
};

struct StreamInspection {
  StreamHeader header;
  std::uint64_t fileBytes = 0;
  std::size_t totalCoefficients = 0;
  std::vector<ChannelStatus> channels;
  SectionStatus mask, constraints;
  /// Every problem found (bad sections, trailing bytes), in stream order.
  std::vector<std::string> problems;
  std::vector<std::size_t> badChannels;
  bool valid() const { return problems.empty(); }
};

/// Inspects \p bytes. Returns a failed status (message, byte offset) when even the header cannot
/// be read — not a stream, truncated before or inside the header, a bad header field; otherwise
/// ok, with every later problem in \p out.problems. \p quantized, when given, receives the
/// decoded integers of every channel (Fig. 7 order; empty for a bad channel).
codec::Status inspectStream(std::span<const std::uint8_t> bytes, StreamInspection& out,
                            std::vector<std::vector<std::int32_t>>* quantized = nullptr);

/// "paper" / "context" / "bitplane"; "none" / "greedy" / "magnitude"; "0x1234abcd".
std::string coderName(Coder coder);
std::string oracleName(OracleKind oracle);
std::string hex32(std::uint32_t value);

} // namespace splinewave::stream
