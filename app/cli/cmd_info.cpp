// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave info IN.swv [--json]`: the header of a .swv stream (paper Table 2 fields: dims,
// order, levels, quantBits, value and coefficient ranges, …), its channel index and sections,
// each checked against its CRC-32 and entropy-decoded. Exit 1 (after the report) if any section
// is bad, naming the channels by number and the byte offsets.
#include "cli_commands.hpp"
#include "json_report.hpp"

#include "splinewave/compress/channel_coding.hpp"
#include "splinewave/codec/crc32.hpp"
#include "splinewave/codec/huffman_table.hpp"
#include "splinewave/error.hpp"
#include "splinewave/net/remote_stream.hpp"
#include "splinewave/stream/swv_format.hpp"
#include "splinewave/wavelet/channel_layout.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

namespace splinewave::cli {

namespace {

struct InfoOptions {
  std::string input;
  bool json = false;
};

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

const char* oracleName(stream::OracleKind k) {
  switch (k) {
  case stream::OracleKind::None: return "none";
  case stream::OracleKind::Greedy: return "greedy";
  case stream::OracleKind::Magnitude: return "magnitude";
  }
  return "unknown";
}

struct SectionCheck {
  bool ok = true;
  std::string problem; ///< with the byte offset
};

SectionCheck checkSection(const std::vector<std::uint8_t>& bytes, const stream::Section& s, const std::string& name) {
  SectionCheck r;
  if (s.length == 0) return r; // empty: nothing to check (a cut before it shows on the sections it follows)
  if (s.offset + s.length > bytes.size()) {
    r.ok = false;
    r.problem = name + ": truncated, needs bytes " + std::to_string(s.offset) + "…" + std::to_string(s.offset + s.length) +
                ", the file ends at byte offset " + std::to_string(bytes.size());
    return r;
  }
  const std::uint32_t crc = codec::crc32(std::span(bytes).subspan(std::size_t(s.offset), std::size_t(s.length)));
  if (crc != s.crc) {
    r.ok = false;
    r.problem = name + ": CRC mismatch (stored " + hex32(s.crc) + ", computed " + hex32(crc) + ") at byte offset " +
                std::to_string(s.offset);
  }
  return r;
}

void runInfo(const InfoOptions& o) {
  const std::vector<std::uint8_t> bytes = net::isUrl(o.input) ? net::readStream(o.input, 0) : readFileBytes(o.input);
  const std::uint32_t headerSize = stream::peekHeaderSize(bytes);
  if (bytes.size() >= 4 && !std::equal(stream::kMagic.begin(), stream::kMagic.end(), bytes.begin()))
    throw FileError(o.input, "not a .swv stream (bad magic) (byte offset 0)");
  if (headerSize == 0)
    throw FileError(o.input, "truncated: " + std::to_string(bytes.size()) +
                                 " bytes are too few for a .swv header (byte offset " + std::to_string(bytes.size()) + ")");
  if (bytes.size() < headerSize)
    throw FileError(o.input, "truncated inside the header: the header has " + std::to_string(headerSize) +
                                 " bytes, the file ends at byte offset " + std::to_string(bytes.size()));
  stream::StreamHeader h;
  if (auto st = stream::parseHeader(bytes, h); !st.ok)
    throw FileError(o.input, "header: " + st.message + " (byte offset " + std::to_string(st.byteOffset) + ")");

  const wavelet::TransformPlan plan = wavelet::planTransform(h.activeDims(), h.order, h.levels);
  const wavelet::ChannelLayout layout(plan.layout);
  codec::HuffmanTable table;
  if (h.coder == stream::Coder::Paper) codec::parseTable(h.huffmanTable, table); // validated by parseHeader
  std::vector<std::int32_t> previous; // the context coder's parent channel
  bool previousOk = true;

  std::vector<std::string> problems;
  nlohmann::json channels = nlohmann::json::array();
  std::ostringstream text;
  text << "  channel  offset        length        crc         coefficients  nonzero       status\n";
  std::vector<std::size_t> badChannels;
  for (std::size_t c = 0; c < h.channels.size(); ++c) {
    const stream::Section& s = h.channels[c];
    const std::size_t count = layout.channelEnd(c) - layout.channelBegin(c);
    SectionCheck check = checkSection(bytes, s, "channel " + std::to_string(c));
    std::size_t nonzero = 0;
    if (check.ok && !previousOk && h.coder == stream::Coder::Context) {
      check.ok = false;
      check.problem = "channel " + std::to_string(c) + ": not decodable, its parent channel " + std::to_string(c - 1) +
                      " is bad (byte offset " + std::to_string(s.offset) + ")";
    } else if (check.ok) {
      std::vector<std::int32_t> q;
      const auto st = compress::decodeChannel(h.coder, table, std::span(bytes).subspan(std::size_t(s.offset), std::size_t(s.length)),
                                              c, plan.layout, previous, q);
      if (!st.ok) {
        check.ok = false;
        check.problem = "channel " + std::to_string(c) + ": " + st.message + " at byte offset " + std::to_string(s.offset + st.byteOffset);
      } else {
        nonzero = std::size_t(std::count_if(q.begin(), q.end(), [](std::int32_t v) { return v != 0; }));
        previous = std::move(q);
      }
    }
    previousOk = check.ok;
    if (!check.ok) {
      problems.push_back(check.problem);
      badChannels.push_back(c);
    }
    nlohmann::json jc = {{"index", c},           {"offset", s.offset},     {"length", s.length}, {"crc", hex32(s.crc)},
                         {"coefficients", count}, {"ok", check.ok}};
    if (check.ok) jc["nonzero"] = nonzero;
    else jc["error"] = check.problem;
    channels.push_back(jc);
    text << "  " << std::left << std::setw(9) << c << std::setw(14) << s.offset << std::setw(14) << s.length << std::setw(12)
         << hex32(s.crc) << std::setw(14) << count << std::setw(14) << (check.ok ? std::to_string(nonzero) : "-")
         << (check.ok ? "ok" : check.problem) << "\n";
  }
  auto section = [&](const stream::Section& s, const std::string& name) {
    const SectionCheck check = checkSection(bytes, s, name);
    if (!check.ok) problems.push_back(check.problem);
    nlohmann::json j = {{"offset", s.offset}, {"length", s.length}, {"crc", hex32(s.crc)}, {"ok", check.ok}};
    if (!check.ok) j["error"] = check.problem;
    return j;
  };
  const nlohmann::json mask = section(h.mask, "no-data mask");
  const nlohmann::json constraints = section(h.constraints, "constraints");
  if (bytes.size() > h.streamSize())
    problems.push_back(std::to_string(bytes.size() - h.streamSize()) + " trailing bytes after the stream end at byte offset " +
                       std::to_string(h.streamSize()));

  std::vector<std::size_t> dims(h.originalDims.begin(), h.originalDims.end());
  const char* coder = h.coder == stream::Coder::Paper     ? "paper (§3.2 Huffman 2-tuples + zero runs)"
                      : h.coder == stream::Coder::Context ? "context (context-modelling arithmetic coder)"
                                                          : "unknown";
  if (o.json) {
    nlohmann::json j;
    j["file"] = o.input;
    j["file_bytes"] = bytes.size();
    j["stream_bytes"] = h.streamSize();
    j["header_bytes"] = h.headerSize;
    j["version"] = stream::kVersion;
    j["dims"] = dims;
    j["source_type"] = grid::valueTypeName(h.sourceType);
    j["order"] = h.order;
    j["degree"] = h.order - 1;
    j["levels"] = h.levels;
    j["quant_bits"] = h.quantBits;
    j["coder"] = h.coder == stream::Coder::Paper ? "paper" : h.coder == stream::Coder::Context ? "context" : "unknown";
    j["oracle"] = oracleName(h.oracle);
    j["coarse_intervals"] = h.coarseIntervals;
    j["value_range"] = {jsonNumber(h.valueMin), jsonNumber(h.valueMax)};
    j["coefficient_range"] = {jsonNumber(h.coeffMin), jsonNumber(h.coeffMax)};
    j["spacing"] = h.spacing;
    j["origin"] = h.origin;
    j["total_coefficients"] = layout.size();
    const nlohmann::json meta = nlohmann::json::parse(h.metadataJson, nullptr, false);
    j["metadata"] = meta.is_discarded() ? nlohmann::json(h.metadataJson) : meta;
    j["mask"] = mask;
    j["channels"] = channels;
    j["constraints"] = constraints;
    j["valid"] = problems.empty();
    j["problems"] = problems;
    j["bad_channels"] = badChannels;
    printJson(j);
  } else {
    std::ostringstream out;
    out << o.input << ": .swv version " << stream::kVersion << ", " << bytes.size() << " bytes (header + index "
        << h.headerSize << ")\n";
    out << "  dims " << dimsString(dims) << ", source type " << grid::valueTypeName(h.sourceType) << "\n";
    out << "  order " << h.order << " (degree " << h.order - 1 << "), " << h.levels << " levels, coarse intervals";
    for (auto n : h.coarseIntervals) out << " " << n;
    out << "\n  quantisation " << h.quantBits << " bits, coder " << coder << ", oracle " << oracleName(h.oracle) << "\n";
    out << std::setprecision(10) << "  value range [" << h.valueMin << ", " << h.valueMax << "], coefficient range ["
        << h.coeffMin << ", " << h.coeffMax << "]\n";
    out << "  " << layout.size() << " coefficients in " << h.channels.size() << " channels\n";
    out << "  no-data mask: offset " << h.mask.offset << ", " << h.mask.length << " bytes, "
        << (mask["ok"].get<bool>() ? "ok" : mask["error"].get<std::string>()) << "\n";
    out << text.str();
    out << "  constraints: offset " << h.constraints.offset << ", " << h.constraints.length << " bytes, "
        << (constraints["ok"].get<bool>() ? "ok" : constraints["error"].get<std::string>()) << "\n";
    std::cout << out.str();
  }
  if (!problems.empty()) {
    std::string msg = std::to_string(problems.size()) + " problem(s)";
    if (!badChannels.empty()) {
      msg += ", bad channel(s)";
      for (auto c : badChannels) msg += " " + std::to_string(c);
    }
    msg += ": ";
    for (std::size_t i = 0; i < problems.size(); ++i) {
      if (i) msg += "; ";
      msg += problems[i];
    }
    throw FileError(o.input, msg);
  }
}

Registrar registerInfo([](CLI::App& app) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Show and verify the header, channel index and sections of a .swv stream");
  cmd->add_option("input", o->input, "Input .swv stream")->required();
  cmd->add_flag("--json", o->json, "Print one JSON object on stdout");
  cmd->callback([o] { runInfo(*o); });
});

} // namespace

} // namespace splinewave::cli
