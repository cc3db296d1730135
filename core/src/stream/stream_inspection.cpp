// SPDX-License-Identifier: AGPL-3.0-or-later
// Whole-stream inspection (docs/swv-format.md): header, CRC-32 of every section, entropy decode
// of every channel; hostile bytes give problems with offsets, never exceptions.
#include "splinewave/stream/stream_inspection.hpp"

#include "splinewave/codec/channel_coding.hpp"
#include "splinewave/codec/crc32.hpp"
#include "splinewave/codec/huffman_table.hpp"
#include "splinewave/wavelet/channel_layout.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <algorithm>
#include <cstdio>

namespace splinewave::stream {

namespace {

void checkSection(std::span<const std::uint8_t> bytes, SectionStatus& s, const std::string& name) {
  s.ok = true;
  const Section& sec = s.section;
  if (sec.length == 0) return; // empty: nothing to check (a cut shows on the sections before it)
  if (sec.offset + sec.length > bytes.size()) {
    s.ok = false;
    s.problem = name + ": truncated, needs bytes " + std::to_string(sec.offset) + "…" +
                std::to_string(sec.offset + sec.length) + ", the file ends at byte offset " + std::to_string(bytes.size());
    return;
  }
  const std::uint32_t crc = codec::crc32(bytes.subspan(std::size_t(sec.offset), std::size_t(sec.length)));
  if (crc != sec.crc) {
    s.ok = false;
    s.problem = name + ": CRC mismatch (stored " + hex32(sec.crc) + ", computed " + hex32(crc) + ") at byte offset " +
                std::to_string(sec.offset);
  }
}

} // namespace

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

std::string coderName(Coder c) {
  return c == Coder::Paper ? "paper" : c == Coder::Context ? "context" : c == Coder::Bitplane ? "bitplane" : "unknown";
}

std::string oracleName(OracleKind k) {
  switch (k) {
  case OracleKind::None: return "none";
  case OracleKind::Greedy: return "greedy";
  case OracleKind::Magnitude: return "magnitude";
  }
  return "unknown";
}

codec::Status inspectStream(std::span<const std::uint8_t> bytes, StreamInspection& out,
                            std::vector<std::vector<std::int32_t>>* quantized) {
  out = StreamInspection{};
  out.fileBytes = bytes.size();
  if (bytes.size() >= 4 && !std::equal(kMagic.begin(), kMagic.end(), bytes.begin()))
    return codec::Status::failure("not a .swv stream (bad magic)", 0);
  const std::uint32_t headerSize = peekHeaderSize(bytes);
  if (headerSize == 0)
    return codec::Status::failure("truncated: " + std::to_string(bytes.size()) + " bytes are too few for a .swv header",
                               bytes.size());
  if (bytes.size() < headerSize)
    return codec::Status::failure("truncated inside the header: the header has " + std::to_string(headerSize) +
                                   " bytes, the file ends",
                               bytes.size());
  StreamHeader& h = out.header;
  if (auto st = parseHeader(bytes, h); !st.ok) return codec::Status::failure("header: " + st.message, st.byteOffset);

  const wavelet::TransformPlan plan = wavelet::planTransform(h.activeDims(), h.order, h.levels);
  const wavelet::ChannelLayout layout(plan.layout);
  out.totalCoefficients = layout.size();
  codec::HuffmanTable table;
  if (h.coder == Coder::Paper) codec::parseTable(h.huffmanTable, table); // validated by parseHeader
  std::vector<std::int32_t> previous; // the context coder's parent channel
  bool previousOk = true;
  if (quantized) quantized->assign(h.channels.size(), {});
  for (std::size_t c = 0; c < h.channels.size(); ++c) {
    ChannelStatus cs;
    cs.section = h.channels[c];
    cs.coefficients = layout.channelEnd(c) - layout.channelBegin(c);
    checkSection(bytes, cs, "channel " + std::to_string(c));
    if (cs.ok && !previousOk && h.coder == Coder::Context) {
      cs.ok = false;
      cs.problem = "channel " + std::to_string(c) + ": not decodable, its parent channel " + std::to_string(c - 1) +
                   " is bad (byte offset " + std::to_string(cs.section.offset) + ")";
    } else if (cs.ok) {
      std::vector<std::int32_t> q;
      const auto seg = bytes.subspan(std::size_t(cs.section.offset), std::size_t(cs.section.length));
      const auto st = codec::decodeChannel(h.coder, table, seg, c, plan.layout, previous, q,
                                           c < h.passes.size() ? &h.passes[c] : nullptr);
      if (!st.ok) {
        cs.ok = false;
        cs.problem = "channel " + std::to_string(c) + ": " + st.message + " at byte offset " +
                     std::to_string(cs.section.offset + st.byteOffset);
      } else {
        cs.nonzero = std::size_t(std::count_if(q.begin(), q.end(), [](std::int32_t v) { return v != 0; }));
        if (quantized) (*quantized)[c] = q;
        previous = std::move(q);
      }
    }
    previousOk = cs.ok;
    if (!cs.ok) {
      out.problems.push_back(cs.problem);
      out.badChannels.push_back(c);
    }
    out.channels.push_back(std::move(cs));
  }
  out.mask.section = h.mask;
  checkSection(bytes, out.mask, "no-data mask");
  if (!out.mask.ok) out.problems.push_back(out.mask.problem);
  out.constraints.section = h.constraints;
  checkSection(bytes, out.constraints, "constraints");
  if (!out.constraints.ok) out.problems.push_back(out.constraints.problem);
  if (bytes.size() > h.streamSize())
    out.problems.push_back(std::to_string(bytes.size() - h.streamSize()) +
                           " trailing bytes after the stream end at byte offset " + std::to_string(h.streamSize()));
  return codec::Status::success();
}

} // namespace splinewave::stream
