// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave decompress IN.swv -o OUT [--channels K] [--window X0:X1,Y0:Y1[,Z0:Z1]] [--max-side N] [--json]`:
// decodes a .swv stream (all channels, or the coarsest K — the progressive prefix of paper §3.2)
// back to samples on the original grid, with its georeference / NIfTI geometry and no-data cells,
// in the format of OUT's extension (.tif, .asc, .nii, .nii.gz, .raw), evaluated and written slab
// by slab. With --window and / or --max-side it writes the continuous B-spline on a lattice over
// the window (grid positions, 0-based samples) no finer than N points on its longest axis — what
// a view zoomed in on part of a large grid evaluates, at the cost of the lattice, not the grid.
#include "cli_commands.hpp"
#include "json_report.hpp"
#include "text_fields.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/app/decoded_output.hpp"
#include "splinewave/app/source.hpp"
#include "splinewave/grid/sub_lattice.hpp"
#include "splinewave/net/remote_stream.hpp"
#include "splinewave/stream/component_bundle.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace splinewave::cli {

namespace {

struct DecompressOptions {
  std::string input, output;
  std::size_t channels = 0;
  std::string window;      ///< "X0:X1,Y0:Y1[,Z0:Z1]" in grid samples; empty: the whole domain
  std::size_t maxSide = 0; ///< points on the lattice's longest axis; 0: at the samples
  bool json = false;
};

/// The lattice of --window / --max-side over a grid of \p dims (x first); throws InvalidArgument
/// naming the option.
grid::SubLattice requestedLattice(const DecompressOptions& o, const std::vector<std::size_t>& dims) {
  std::vector<double> lo(dims.size(), 0.0), hi(dims.size(), 0.0);
  for (std::size_t a = 0; a < dims.size(); ++a) hi[a] = double(dims[a] - 1);
  if (!o.window.empty()) {
    const std::vector<std::string> ranges = split(o.window, ',');
    std::size_t axes = 0; // the grid's axes of more than one sample, in order
    for (std::size_t n : dims) axes += n > 1;
    if (ranges.size() != axes)
      throw InvalidArgument("--window: " + std::to_string(ranges.size()) + " ranges for a grid with " +
                            std::to_string(axes) + " axes of more than one sample (X0:X1,Y0:Y1[,Z0:Z1])");
    std::size_t r = 0;
    for (std::size_t a = 0; a < dims.size(); ++a) {
      if (dims[a] < 2) continue;
      const std::string& range = ranges[r++];
      const std::size_t colon = range.find(':');
      std::size_t used0 = 0, used1 = 0;
      try {
        if (colon == std::string::npos) throw std::invalid_argument("no colon");
        lo[a] = std::stod(range.substr(0, colon), &used0);
        hi[a] = std::stod(range.substr(colon + 1), &used1);
      } catch (const std::exception&) {
        throw InvalidArgument("--window: \"" + range + "\" is not FIRST:LAST in samples");
      }
      if (used0 != colon || used1 != range.size() - colon - 1)
        throw InvalidArgument("--window: \"" + range + "\" is not FIRST:LAST in samples");
    }
  }
  std::size_t longest = 2;
  for (std::size_t n : dims) longest = std::max(longest, n);
  return grid::windowLattice(dims, lo, hi, o.maxSide == 0 ? longest : o.maxSide);
}

void report(const DecompressOptions& o, const std::vector<std::size_t>& dims, std::size_t used, std::size_t total, std::size_t bytes,
            const nlohmann::json& timings, const grid::SubLattice* lattice = nullptr) {
  if (o.json) {
    nlohmann::json j;
    if (lattice) j["lattice"] = {{"first", lattice->first}, {"step", lattice->step}}; // grid samples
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
    if (!o.window.empty() || o.maxSide != 0)
      throw InvalidArgument("--window / --max-side: " + o.input + " is a parametric surface (x, y, z streams); they take one grid's stream");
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
  std::vector<std::size_t> dims(decoder.header().originalDims.begin(), decoder.header().originalDims.end());
  app::DecodedOutputTimes times;
  std::optional<grid::SubLattice> lattice;
  if (o.window.empty() && o.maxSide == 0) {
    // Slab by slab straight into the file: the grid's values are never held whole.
    times = app::writeDecodedGrid(decoder, used, o.output);
  } else {
    lattice = requestedLattice(o, dims);
    times = app::writeDecodedView(decoder, used, *lattice, o.output);
    dims = lattice->dims;
  }
  clock.lap();
  timings["reconstruct"] = times.evaluateMs;
  timings["write"] = times.writeMs;
  report(o, dims, used, total, bytesRead, timings, lattice ? &*lattice : nullptr);
}

Registrar registerDecompress([](CLI::App& app) {
  auto o = std::make_shared<DecompressOptions>();
  CLI::App* cmd = app.add_subcommand("decompress", "Decode a .swv stream back to a grid");
  cmd->add_option("input", o->input, "Input .swv stream")->required();
  cmd->add_option("-o,--output", o->output, "Output grid (.tif, .asc, .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd or .raw), written atomically")
      ->required();
  cmd->add_option("--channels", o->channels, "Use only the first K channels (coarse to fine); default all")
      ->check(CLI::Range(std::size_t(1), std::size_t(64)));
  cmd->add_option("--window", o->window,
                  "Only this part of the grid: FIRST:LAST sample positions per axis of more than one sample, "
                  "x first (e.g. 1000:1400,200:500), written where it lies (georeference / NIfTI axes moved)");
  cmd->add_option("--max-side", o->maxSide,
                  "Evaluate the continuous B-spline on a lattice of at most N points along the window's (or "
                  "grid's) longest axis, the aspect ratio kept; default: at the samples")
      ->check(CLI::Range(std::size_t(2), std::size_t(1) << 20));
  cmd->add_flag("--json", o->json, "Print one JSON object with the report on stdout");
  cmd->callback([o] { runDecompress(*o); });
});

} // namespace

} // namespace splinewave::cli
