// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave decompress IN.swv -o OUT [--channels K] [--json]`: decodes a .swv stream (all
// channels, or the coarsest K — the progressive prefix of paper §3.2) back to samples on the
// original grid, with its georeference / NIfTI geometry and no-data cells, in the format of
// OUT's extension (.tif, .asc, .nii, .nii.gz, .raw), evaluated and written slab by slab.
#include "cli_commands.hpp"
#include "json_report.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/app/decoded_output.hpp"
#include "splinewave/app/source.hpp"
#include "splinewave/net/remote_stream.hpp"
#include "splinewave/stream/component_bundle.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <iostream>
#include <memory>
#include <string>

namespace splinewave::cli {

namespace {

struct DecompressOptions {
  std::string input, output;
  std::size_t channels = 0;
  bool json = false;
};

void report(const DecompressOptions& o, const std::vector<std::size_t>& dims, std::size_t used, std::size_t total, std::size_t bytes,
            const nlohmann::json& timings) {
  if (o.json) {
    nlohmann::json j;
    j["input"] = o.input;
    j["output"] = o.output;
    j["dims"] = dims;
    j["channels_used"] = used;
    j["channels_total"] = total;
    j["bytes_read"] = bytes;
    j["timings_ms"] = timings;
    printJson(j);
    return;
  }
  std::cout << o.input << " -> " << o.output << ": " << dimsString(dims) << ", " << used << " of " << total
            << " channels, " << bytes << " bytes read\n";
}

void runDecompress(const DecompressOptions& o) {
  Stopwatch clock;
  nlohmann::json timings = nlohmann::json::object();
  const bool remote = net::isUrl(o.input); // http(s)://: only the channels used are fetched
  std::vector<std::uint8_t> bytes = app::readStreamBytes(o.input, o.channels);
  const std::size_t bytesRead = bytes.size();
  timings["read"] = clock.lap();
  if (stream::isComponentBundle(bytes)) { // a parametric surface's x, y, z streams
    const app::Source surface = app::surfaceSource(bytes, o.channels, o.input);
    timings["decode"] = clock.lap();
    io::writeGrid(surface.samples, o.output);
    timings["write"] = clock.lap();
    report(o, surface.samples.dims, surface.stepsUsed, surface.stepsAvailable, bytes.size(), timings);
    return;
  }

  stream::StreamDecoder decoder;
  decoder.feed(bytes);
  std::vector<std::uint8_t>().swap(bytes); // the decoder holds its own copy
  if (auto st = decoder.finish(); !st.ok && !(remote && o.channels > 0 && decoder.channelsDecoded() >= o.channels))
    throw FileError(o.input, st.message + " (byte offset " + std::to_string(st.byteOffset) + ")");
  timings["decode"] = clock.lap();
  const std::size_t total = decoder.header().channels.size();
  if (o.channels > total)
    throw InvalidArgument("--channels: " + std::to_string(o.channels) + " requested, " + o.input + " has " +
                          std::to_string(total) + " channels");
  const std::size_t used = o.channels == 0 ? total : o.channels;
  // Slab by slab straight into the file: the grid's values are never held whole.
  const app::DecodedOutputTimes times = app::writeDecodedGrid(decoder, used, o.output);
  clock.lap();
  timings["reconstruct"] = times.evaluateMs;
  timings["write"] = times.writeMs;
  const std::vector<std::size_t> dims(decoder.header().originalDims.begin(), decoder.header().originalDims.end());
  report(o, dims, used, total, bytesRead, timings);
}

Registrar registerDecompress([](CLI::App& app) {
  auto o = std::make_shared<DecompressOptions>();
  CLI::App* cmd = app.add_subcommand("decompress", "Decode a .swv stream back to a grid");
  cmd->add_option("input", o->input, "Input .swv stream")->required();
  cmd->add_option("-o,--output", o->output, "Output grid (.tif, .asc, .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd or .raw), written atomically")
      ->required();
  cmd->add_option("--channels", o->channels, "Use only the first K channels (coarse to fine); default all")
      ->check(CLI::Range(std::size_t(1), std::size_t(64)));
  cmd->add_flag("--json", o->json, "Print one JSON object with the report on stdout");
  cmd->callback([o] { runDecompress(*o); });
});

} // namespace

} // namespace splinewave::cli
