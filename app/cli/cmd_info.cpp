// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave info IN.swv [--json]`: the header of a .swv stream (paper Table 2 fields: dims,
// order, levels, quantBits, value and coefficient ranges, …), its channel index and sections,
// each checked against its CRC-32 and entropy-decoded. Exit 1 (after the report) if any section
// is bad, naming the channels by number and the byte offsets.
#include "cli_commands.hpp"
#include "json_report.hpp"

#include "splinewave/error.hpp"
#include "splinewave/app/source.hpp"
#include "splinewave/stream/component_bundle.hpp"
#include "splinewave/stream/stream_inspection.hpp"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <span>
#include <sstream>
#include <string>

namespace splinewave::cli {

namespace {

struct InfoOptions {
  std::string input;
  bool json = false;
};

/// A component bundle (a parametric surface's x, y, z streams): the directory and, per
/// component, its stream's dims, channels and whether every section checks.
void runBundleInfo(const InfoOptions& o, std::span<const std::uint8_t> bytes) {
  std::vector<stream::BundleComponent> parts;
  if (auto st = stream::readComponentBundle(bytes, parts); !st.ok)
    throw FileError(o.input, st.message + " (byte offset " + std::to_string(st.byteOffset) + ")");
  nlohmann::json components = nlohmann::json::array();
  std::ostringstream text;
  text << o.input << ": component bundle (" << parts.size() << " streams), " << bytes.size() << " bytes\n";
  std::vector<std::string> problems;
  for (const auto& p : parts) {
    stream::StreamInspection in;
    const auto st = stream::inspectStream(bytes.subspan(std::size_t(p.offset), std::size_t(p.length)), in);
    const bool ok = st.ok && in.valid();
    if (!st.ok) problems.push_back(p.name + ": " + st.message + " (byte offset " + std::to_string(p.offset + st.byteOffset) + ")");
    else
      for (const auto& problem : in.problems) problems.push_back(p.name + ": " + problem);
    std::vector<std::size_t> dims(in.header.originalDims.begin(), in.header.originalDims.end());
    components.push_back({{"name", p.name}, {"offset", p.offset}, {"length", p.length}, {"dims", dims},
                          {"channels", in.header.channels.size()}, {"order", in.header.order},
                          {"coder", stream::coderName(in.header.coder)}, {"valid", ok}});
    text << "  " << std::left << std::setw(4) << p.name << "offset " << std::setw(10) << p.offset << std::setw(10)
         << p.length << " bytes, dims " << dimsString(dims) << ", " << in.header.channels.size() << " channels, "
         << (ok ? "ok" : "damaged") << "\n";
  }
  if (o.json)
    printJson({{"file", o.input}, {"file_bytes", bytes.size()}, {"bundle", true}, {"components", components},
               {"valid", problems.empty()}, {"problems", problems}});
  else
    std::cout << text.str();
  if (!problems.empty()) throw FileError(o.input, problems.front());
}

void runInfo(const InfoOptions& o) {
  const std::vector<std::uint8_t> bytes = app::readStreamBytes(o.input); // a file or an http(s) URL
  if (stream::isComponentBundle(bytes)) return runBundleInfo(o, bytes);
  stream::StreamInspection in;
  if (auto st = stream::inspectStream(bytes, in); !st.ok)
    throw FileError(o.input, st.message + " (byte offset " + std::to_string(st.byteOffset) + ")");
  const stream::StreamHeader& h = in.header;
  auto sectionJson = [](const stream::SectionStatus& s) {
    nlohmann::json j = {{"offset", s.section.offset}, {"length", s.section.length}, {"crc", stream::hex32(s.section.crc)},
                        {"ok", s.ok}};
    if (!s.ok) j["error"] = s.problem;
    return j;
  };
  nlohmann::json channels = nlohmann::json::array();
  std::ostringstream text;
  text << "  channel  offset        length        crc         coefficients  nonzero       status\n";
  for (std::size_t c = 0; c < in.channels.size(); ++c) {
    const stream::ChannelStatus& cs = in.channels[c];
    nlohmann::json jc = sectionJson(cs);
    jc["index"] = c;
    jc["coefficients"] = cs.coefficients;
    if (cs.ok) jc["nonzero"] = cs.nonzero;
    text << "  " << std::left << std::setw(9) << c << std::setw(14) << cs.section.offset << std::setw(14)
         << cs.section.length << std::setw(12) << stream::hex32(cs.section.crc) << std::setw(14) << cs.coefficients
         << std::setw(14) << (cs.ok ? std::to_string(cs.nonzero) : "-") << (cs.ok ? "ok" : cs.problem) << "\n";    if (c < h.passes.size()) {
      // Bit-plane channels: where each pass ends (a client may stop at any of them).
      const codec::BitplanePasses& p = h.passes[c];
      jc["top_plane"] = p.topPlane;
      jc["pass_ends"] = p.ends;
      jc["partial_pass_bytes"] = cs.section.length - (p.ends.empty() ? 0 : p.ends.back());
      text << "           passes (top plane " << p.topPlane << ", " << p.ends.size() << " of "
           << codec::bitplanePassCount(p.topPlane) << " complete";
      if (cs.section.length > (p.ends.empty() ? 0 : p.ends.back())) text << " + part of the next";
      text << "), ends at bytes:";
      for (auto e : p.ends) text << " " << e;
      text << "\n";
    }
    channels.push_back(jc);
  }
  const int version = h.coder == stream::Coder::Bitplane ? stream::kBitplaneVersion : stream::kVersion;
  std::vector<std::size_t> dims(h.originalDims.begin(), h.originalDims.end());
  const char* coder = h.coder == stream::Coder::Paper     ? "paper (§3.2 Huffman 2-tuples + zero runs)"
                      : h.coder == stream::Coder::Context ? "context (context-modelling arithmetic coder)"
                      : h.coder == stream::Coder::Bitplane ? "bitplane (embedded SPECK-style bit-plane coder)"
                                                           : "unknown";
  if (o.json) {
    nlohmann::json j;
    j["file"] = o.input;
    j["file_bytes"] = bytes.size();
    j["stream_bytes"] = h.streamSize();
    j["header_bytes"] = h.headerSize;
    j["version"] = version;
    j["dims"] = dims;
    j["source_type"] = grid::valueTypeName(h.sourceType);
    j["order"] = h.order;
    j["degree"] = h.order - 1;
    j["levels"] = h.levels;
    j["quant_bits"] = h.quantBits;
    j["coder"] = stream::coderName(h.coder);
    j["oracle"] = stream::oracleName(h.oracle);
    j["coarse_intervals"] = h.coarseIntervals;
    j["value_range"] = {jsonNumber(h.valueMin), jsonNumber(h.valueMax)};
    j["coefficient_range"] = {jsonNumber(h.coeffMin), jsonNumber(h.coeffMax)};
    j["spacing"] = h.spacing;
    j["origin"] = h.origin;
    j["total_coefficients"] = in.totalCoefficients;
    const nlohmann::json meta = nlohmann::json::parse(h.metadataJson, nullptr, false);
    j["metadata"] = meta.is_discarded() ? nlohmann::json(h.metadataJson) : meta;
    j["mask"] = sectionJson(in.mask);
    j["channels"] = channels;
    j["constraints"] = sectionJson(in.constraints);
    j["valid"] = in.valid();
    j["problems"] = in.problems;
    j["bad_channels"] = in.badChannels;
    printJson(j);
  } else {
    std::ostringstream out;
    out << o.input << ": .swv version " << version << ", " << bytes.size() << " bytes (header + index "
        << h.headerSize << ")\n";
    out << "  dims " << dimsString(dims) << ", source type " << grid::valueTypeName(h.sourceType) << "\n";
    out << "  order " << h.order << " (degree " << h.order - 1 << "), " << h.levels << " levels, coarse intervals";
    for (auto n : h.coarseIntervals) out << " " << n;
    out << "\n  quantisation " << h.quantBits << " bits, coder " << coder << ", oracle " << stream::oracleName(h.oracle)
        << "\n";
    out << std::setprecision(10) << "  value range [" << h.valueMin << ", " << h.valueMax << "], coefficient range ["
        << h.coeffMin << ", " << h.coeffMax << "]\n";
    out << "  " << in.totalCoefficients << " coefficients in " << h.channels.size() << " channels\n";
    out << "  no-data mask: offset " << h.mask.offset << ", " << h.mask.length << " bytes, "
        << (in.mask.ok ? "ok" : in.mask.problem) << "\n";
    out << text.str();
    out << "  constraints: offset " << h.constraints.offset << ", " << h.constraints.length << " bytes, "
        << (in.constraints.ok ? "ok" : in.constraints.problem) << "\n";
    std::cout << out.str();
  }
  if (!in.valid()) {
    std::string msg = std::to_string(in.problems.size()) + " problem(s)";
    if (!in.badChannels.empty()) {
      msg += ", bad channel(s)";
      for (auto c : in.badChannels) msg += " " + std::to_string(c);
    }
    msg += ": ";
    for (std::size_t i = 0; i < in.problems.size(); ++i) {
      if (i) msg += "; ";
      msg += in.problems[i];
    }
    throw FileError(o.input, msg);
  }
}

Registrar registerInfo([](CLI::App& app) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Show and verify the header, channel index and sections of a .swv stream");
  cmd->add_option("input", o->input, "Input .swv stream (a file or an http(s):// URL)")->required();
  cmd->add_flag("--json", o->json, "Print one JSON object on stdout");
  cmd->callback([o] { runInfo(*o); });
});

} // namespace

} // namespace splinewave::cli
