// SPDX-License-Identifier: AGPL-3.0-or-later
// Parametric surfaces as three coordinate streams.
#include "splinewave/app/parametric_streams.hpp"

#include "splinewave/app/dataset_kind.hpp"

#include "splinewave/error.hpp"
#include "splinewave/stream/component_bundle.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::app {

std::uint64_t ParametricStreams::totalBytes() const {
  std::uint64_t n = 0;
  for (const auto& s : coordinates) n += s ? s->size() : 0;
  return n;
}

grid::Grid coordinateGrid(const grid::Grid& g, std::size_t c) {
  const std::size_t plane = g.dims[0] * g.dims[1];
  grid::Grid out = grid::Grid::filled({g.dims[0], g.dims[1]});
  std::copy_n(g.values.begin() + std::ptrdiff_t(c * plane), plane, out.values.begin());
  if (g.spacing.size() >= 2) out.spacing = {g.spacing[0], g.spacing[1]};
  if (g.origin.size() >= 2) out.origin = {g.origin[0], g.origin[1]};
  return out;
}

ParametricStreams compressSurface(const grid::Grid& surface, const compress::CompressSettings& settings) {
  if (classify(surface) != DatasetKind::ParametricSurface) throw InvalidArgument("not a parametric surface (dims nu × nv × 3, components x, y, z)");
  compress::CompressSettings s = settings;
  s.constraints.clear(); // polylines are drawn on terrain, not on (u, v)
  ParametricStreams out;
  out.channels = -1;
  const auto [low, high] = surface.valueRange();
  for (std::size_t c = 0; c < 3; ++c) {
    const grid::Grid coordinate = coordinateGrid(surface, c);
    compress::CompressSettings sc = s;
    // A PSNR target is over the whole surface (its range R): with each coordinate's mean square
    // error at most R² 10^(−P/10), so is their mean. On a coordinate of range r that is the
    // PSNR P − 20 log10(R / r).
    const auto [cl, ch] = coordinate.valueRange();
    if (s.target == compress::TargetKind::Psnr && ch > cl && high > low)
      sc.targetValue = s.targetValue - 20.0 * std::log10((high - low) / (ch - cl));
    out.coordinates[c] = std::make_shared<const std::vector<std::uint8_t>>(
        compress::compressGrid(coordinate, sc, &out.reports[c]));
    const int n = int(out.reports[c].channels.size());
    out.channels = out.channels < 0 ? n : std::min(out.channels, n);
  }
  return out;
}

DecodedSurface decodeSurface(const ParametricStreams& streams, int channels) {
  DecodedSurface out;
  out.channels = std::clamp(channels, 1, std::max(1, streams.channels));
  for (std::size_t c = 0; c < 3; ++c) {
    stream::StreamDecoder decoder;
    if (!streams.coordinates[c] || !decoder.feed(*streams.coordinates[c]) || !decoder.complete())
      throw Error("coordinate stream " + std::string(1, "xyz"[c]) + " does not decode: " + decoder.finish().message);
    const grid::Grid g = decoder.grid(std::size_t(out.channels));
    if (c == 0) {
      out.surface = grid::Grid::filled({g.dims[0], g.dims[1], 3});
      out.surface.components = {"x", "y", "z"};
    }
    const std::size_t plane = g.dims[0] * g.dims[1];
    if (g.values.size() != plane || out.surface.dims[0] != g.dims[0] || out.surface.dims[1] != g.dims[1])
      throw Error("coordinate streams of different sizes");
    std::copy(g.values.begin(), g.values.end(), out.surface.values.begin() + std::ptrdiff_t(c * plane));
    const stream::Section& s = decoder.header().channels[std::size_t(out.channels - 1)];
    out.bytes += s.offset + s.length;
  }
  return out;
}

compress::CompressReport combinedReport(const ParametricStreams& streams, const grid::Grid& original,
                                        const grid::Grid& decoded) {
  compress::CompressReport report = streams.reports[0];
  report.dims = original.dims;
  report.originalBytes = report.compressedBytes = 0;
  report.keptCoefficients = report.totalCoefficients = 0;
  report.channels.assign(std::size_t(std::max(streams.channels, 0)), {});
  for (const compress::CompressReport& r : streams.reports) {
    report.originalBytes += r.originalBytes;
    report.compressedBytes += r.compressedBytes;
    report.keptCoefficients += r.keptCoefficients;
    report.totalCoefficients += r.totalCoefficients;
    for (std::size_t c = 0; c < report.channels.size(); ++c) {
      report.channels[c].bytes += r.channels[c].bytes;
      report.channels[c].coefficients += r.channels[c].coefficients;
      report.channels[c].nonzero += r.channels[c].nonzero;
    }
  }
  const compress::ErrorStats error = compress::compareGrids(original, decoded);
  report.psnrDb = error.psnrDb;
  report.rmse = error.rmse;
  report.maxAbsError = error.maxAbsError;
  report.ratio = report.compressedBytes ? double(report.originalBytes) / double(report.compressedBytes) : 0;
  report.bitsPerValue = 8.0 * double(report.compressedBytes) / double(std::max<std::size_t>(1, original.values.size()));
  return report;
}

CompressedSurface compressSurfaceReported(const grid::Grid& surface, const compress::CompressSettings& settings) {
  CompressedSurface out;
  out.streams = compressSurface(surface, settings);
  out.decoded = decodeSurface(out.streams, out.streams.channels);
  out.report = combinedReport(out.streams, surface, out.decoded.surface);
  return out;
}

std::vector<std::uint8_t> bundleSurface(const ParametricStreams& streams) {
  std::vector<std::span<const std::uint8_t>> parts;
  for (const auto& c : streams.coordinates) {
    if (!c) throw InvalidArgument("bundleSurface: a coordinate stream is missing");
    parts.emplace_back(*c);
  }
  return stream::writeComponentBundle({"x", "y", "z"}, parts);
}

ParametricStreams surfaceFromBundle(std::span<const std::uint8_t> bytes, const std::string& name) {
  std::vector<stream::BundleComponent> parts;
  if (auto st = stream::readComponentBundle(bytes, parts); !st.ok)
    throw FileError(name, st.message + " (byte offset " + std::to_string(st.byteOffset) + ")");
  if (parts.size() != 3 || parts[0].name != "x" || parts[1].name != "y" || parts[2].name != "z")
    throw FileError(name, "a component bundle of " + std::to_string(parts.size()) +
                              " components; a parametric surface has the components x, y, z");
  ParametricStreams out;
  out.channels = -1;
  for (std::size_t c = 0; c < 3; ++c) {
    const auto part = bytes.subspan(std::size_t(parts[c].offset), std::size_t(parts[c].length));
    stream::StreamDecoder decoder;
    decoder.feed(part);
    if (auto st = decoder.finish(); !st.ok)
      throw FileError(name, "component " + parts[c].name + ": " + st.message + " (byte offset " +
                                std::to_string(parts[c].offset + st.byteOffset) + ")");
    const int n = int(decoder.channelsDecoded());
    out.channels = out.channels < 0 ? n : std::min(out.channels, n);
    out.coordinates[c] = std::make_shared<const std::vector<std::uint8_t>>(part.begin(), part.end());
  }
  return out;
}

} // namespace splinewave::app
