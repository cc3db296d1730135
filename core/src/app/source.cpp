// SPDX-License-Identifier: AGPL-3.0-or-later
// Opening the input of a reconstruction: a .swv stream through the progressive decoder (§3.2)
// or a grid through the lossless transform of wavelet::GridFunction.
#include "splinewave/app/source.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/app/parametric_streams.hpp"
#include "splinewave/net/remote_stream.hpp"
#include "splinewave/stream/component_bundle.hpp"
#include "splinewave/stream/swv_format.hpp"
#include "splinewave/util/file_bytes.hpp"
#include "splinewave/wavelet/grid_function.hpp"

#include <algorithm>

namespace splinewave::app {

namespace {

std::size_t stepsFor(const std::string& name, std::size_t channels, std::size_t available) {
  if (channels > available)
    throw InvalidSetting("channels", std::to_string(channels) + " channels requested, " + name + " has " +
                                         std::to_string(available));
  return channels == 0 ? available : channels;
}

} // namespace

void Source::readSamplesOnce(const stream::StreamDecoder::SlabSink& sink) const {
  if (ownDecoder && !*finalCache && !ownDecoder->channelsReleased()) {
    *finalCache = std::make_shared<const wavelet::BSplineField>(ownDecoder->takeSlabsAndField(stepsUsed, sink));
    return;
  }
  decoder->evaluateSlabs(stepsUsed, sink);
  finalField();
}

bool isStreamPath(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".swv") == 0;
}

Source streamSource(std::shared_ptr<const stream::StreamDecoder> decoder, std::size_t channels, std::string name,
                    bool prefixOnly, bool decodeSamples) {
  Source s;
  s.name = std::move(name);
  if (auto st = decoder->finish(); !st.ok) {
    // A cut or damaged stream still serves the channels that arrived intact when asked for no
    // more than those (the progressive promise, §3.2); otherwise it is an error.
    const bool prefixSuffices = channels > 0 && decoder->headerReady() && channels <= decoder->channelsDecoded();
    if (!prefixSuffices)
      throw FileError(s.name, st.message + " (byte offset " + std::to_string(st.byteOffset) + ")" +
                                  (decoder->headerReady() && decoder->channelsDecoded() > 0
                                       ? "; the first " + std::to_string(decoder->channelsDecoded()) +
                                             " channels are complete: ask for at most " +
                                             std::to_string(decoder->channelsDecoded()) + " channels"
                                       : ""));
    if (!prefixOnly)
      s.warnings.push_back(st.message + "; using the first " + std::to_string(channels) +
                         " channels, which are complete");
  }
  s.fromStream = true;
  s.stepsAvailable = decoder->header().channels.size();
  s.stepsUsed = stepsFor(s.name, channels, s.stepsAvailable);
  s.samples = decodeSamples ? decoder->grid(s.stepsUsed) : decoder->gridShape();
  s.samplesDecoded = decodeSamples;
  s.kind = classifyShape(s.samples);
  s.constraints = decoder->constraints();
  s.plan = decoder->plan();
  s.range = decoder->header().valueMax - decoder->header().valueMin;
  s.fieldAt = [decoder](std::size_t step) { return decoder->field(step + 1); };
  s.decoder = std::move(decoder);
  return s;
}

Source surfaceSource(std::span<const std::uint8_t> bytes, std::size_t channels, std::string name) {
  Source s;
  s.name = std::move(name);
  const ParametricStreams streams = surfaceFromBundle(bytes, s.name);
  s.fromStream = true;
  s.stepsAvailable = std::size_t(streams.channels);
  s.stepsUsed = stepsFor(s.name, channels, s.stepsAvailable);
  s.samples = decodeSurface(streams, int(s.stepsUsed)).surface;
  s.kind = classify(s.samples);
  // The transform plan is in the x stream's header: parse only that (the streams are decoded).
  const std::span<const std::uint8_t> x(*streams.coordinates[0]);
  stream::StreamDecoder header;
  header.feed(x.first(std::min<std::size_t>(x.size(), stream::peekHeaderSize(x))));
  s.plan = header.plan();
  s.fieldAt = [name = s.name](std::size_t) -> wavelet::BSplineField {
    throw InvalidArgument(name + ": a parametric surface is three coordinate functions x(u, v), y(u, v), z(u, v), "
                                 "not one field");
  };
  return s;
}

Source gridSource(grid::Grid grid, std::size_t channels, std::string name) {
  Source s;
  s.name = std::move(name);
  s.samples = std::move(grid);
  s.kind = classify(s.samples);
  auto function = std::make_shared<wavelet::GridFunction>(s.samples);
  s.stepsAvailable = std::size_t(function->finestLevel()) + 1;
  s.stepsUsed = stepsFor(s.name, channels, s.stepsAvailable);
  s.plan = function->plan();
  s.fieldAt = [function](std::size_t step) { return function->field(int(step)); };
  return s;
}

std::vector<std::uint8_t> readStreamBytes(const std::string& path, std::size_t channels) {
  return net::isUrl(path) ? net::readStream(path, channels) : util::readFileBytes(path);
}

Source openSource(const std::string& path, std::size_t channels) { return openSource(path, channels, true); }

Source openSource(const std::string& path, std::size_t channels, bool decodeSamples) {
  const bool remote = net::isUrl(path);
  if (remote || isStreamPath(path)) {
    // A URL is fetched only up to the channels used: the rest is missing by design, not damage.
    const std::vector<std::uint8_t> bytes = readStreamBytes(path, remote ? channels : 0);
    if (stream::isComponentBundle(bytes)) return surfaceSource(bytes, channels, path);
    auto decoder = std::make_shared<stream::StreamDecoder>();
    decoder->feed(bytes);
    Source s = streamSource(decoder, channels, path, remote, decodeSamples);
    s.ownDecoder = std::move(decoder);
    return s;
  }
  return gridSource(io::readGrid(path), channels, path);
}

} // namespace splinewave::app
