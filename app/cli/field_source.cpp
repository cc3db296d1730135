// SPDX-License-Identifier: AGPL-3.0-or-later
#include "field_source.hpp"

#include "json_report.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/net/remote_stream.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/wavelet/grid_function.hpp"

#include <iostream>
#include <memory>

namespace splinewave::cli {

namespace {

bool isStreamPath(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".swv") == 0;
}

void checkChannels(const std::string& path, std::size_t channels, std::size_t available) {
  if (channels > available)
    throw InvalidArgument("--channels: " + std::to_string(channels) + " requested, " + path + " has " +
                          std::to_string(available));
}

} // namespace

FieldSource openFieldSource(const std::string& path, std::size_t channels) {
  FieldSource s;
  s.path = path;
  const bool remote = net::isUrl(path); // http(s)://: only the channels used are fetched
  if (remote || isStreamPath(path)) {
    auto decoder = std::make_shared<stream::StreamDecoder>();
    decoder->feed(remote ? net::readStream(path, channels) : readFileBytes(path));
    if (auto st = decoder->finish(); !st.ok) {
      // A cut or damaged stream still serves the channels that arrived intact when asked for
      // no more than those (the progressive promise, §3.2); otherwise it is an error.
      const bool prefixSuffices = channels > 0 && decoder->headerReady() && channels <= decoder->channelsDecoded();
      if (!prefixSuffices)
        throw FileError(path, st.message + " (byte offset " + std::to_string(st.byteOffset) + ")" +
                                  (decoder->headerReady() && decoder->channelsDecoded() > 0
                                       ? "; --channels " + std::to_string(decoder->channelsDecoded()) +
                                             " uses the complete ones"
                                       : ""));
      if (!remote)
        std::cerr << "splinewave: warning: " << path << ": " << st.message << "; using the first " << channels
                  << " channels, which are complete\n";
    }
    s.fromStream = true;
    s.stepsAvailable = decoder->header().channels.size();
    checkChannels(path, channels, s.stepsAvailable);
    s.stepsUsed = channels == 0 ? s.stepsAvailable : channels;
    s.samples = decoder->grid(s.stepsUsed);
    s.constraints = decoder->constraints();
    s.plan = decoder->plan();
    s.fieldAt = [decoder](std::size_t step) { return decoder->field(step + 1); };
    return s;
  }
  s.samples = io::readGrid(path);
  auto function = std::make_shared<wavelet::GridFunction>(s.samples);
  s.stepsAvailable = std::size_t(function->finestLevel()) + 1;
  checkChannels(path, channels, s.stepsAvailable);
  s.stepsUsed = channels == 0 ? s.stepsAvailable : channels;
  s.plan = function->plan();
  s.fieldAt = [function](std::size_t step) { return function->field(int(step)); };
  return s;
}

} // namespace splinewave::cli
