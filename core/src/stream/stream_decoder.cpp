// SPDX-License-Identifier: AGPL-3.0-or-later
// Progressive channel-by-channel decoding of .swv streams (paper §3.2 progression, §4.2).
#include "splinewave/stream/stream_decoder.hpp"

#include "splinewave/codec/coefficient_coder.hpp"
#include "splinewave/codec/channel_coding.hpp"
#include "splinewave/codec/crc32.hpp"
#include "splinewave/codec/huffman_table.hpp"
#include "splinewave/codec/quantizer.hpp"
#include "splinewave/error.hpp"
#include "splinewave/stream/grid_metadata.hpp"

#include <zlib.h>

#include <cassert>

namespace splinewave::stream {

struct StreamDecoder::State {
  std::vector<std::uint8_t> bytes;
  codec::Status status;
  bool headerReady = false;
  StreamHeader header;
  wavelet::TransformPlan plan;
  std::unique_ptr<wavelet::ChannelLayout> layout;
  codec::HuffmanTable table;
  std::vector<double> weights;
  std::vector<std::uint32_t> bandOf;
  std::vector<double> flat;           ///< dequantised coefficients of decoded channels
  std::size_t channelsDecoded = 0;
  std::vector<std::int32_t> previousChannel; ///< quantised values of the last decoded channel
  bool maskDone = false, constraintsDone = false;
  std::vector<std::uint8_t> mask;
  std::vector<constraint::Polyline> constraints;

  void fail(const std::string& what, std::uint64_t offset) {
    if (status.ok) status = codec::Status::failure(what, offset);
  }
  bool has(const Section& s) const { return bytes.size() >= s.offset + s.length; }
  std::span<const std::uint8_t> view(const Section& s) const {
    return std::span<const std::uint8_t>(bytes).subspan(std::size_t(s.offset), std::size_t(s.length));
  }
  bool checkCrc(const Section& s, const std::string& name) {
    const std::uint32_t actual = codec::crc32(view(s));
    if (actual != s.crc) {
      fail(name + ": CRC mismatch (stored " + std::to_string(s.crc) + ", computed " + std::to_string(actual) + ")", s.offset);
      return false;
    }
    return true;
  }
  void process();
};

void StreamDecoder::State::process() {
  if (!status.ok) return;
  if (!headerReady) {
    const std::uint32_t size = peekHeaderSize(bytes);
    if (size == 0 || bytes.size() < size) {
      // Reject a bad magic early rather than waiting for a header that never comes.
      if (bytes.size() >= 4 && !std::equal(kMagic.begin(), kMagic.end(), bytes.begin())) fail("not a .swv stream (bad magic)", 0);
      return;
    }
    if (auto st = parseHeader(bytes, header); !st.ok) {
      status = st;
      return;
    }
    plan = wavelet::planTransform(header.activeDims(), header.order, header.levels);
    layout = std::make_unique<wavelet::ChannelLayout>(plan.layout);
    codec::parseTable(header.huffmanTable, table);
    weights = header.bandWeights;
    bandOf = codec::bandOfCoefficient(*layout);
    flat.assign(layout->size(), 0.0);
    headerReady = true;
  }
  if (!maskDone && has(header.mask)) {
    if (!checkCrc(header.mask, "no-data mask")) return;
    if (header.mask.length > 0) {
      const std::size_t n = grid::NdArray::count(std::vector<std::size_t>(header.originalDims.begin(), header.originalDims.end()));
      std::vector<std::uint8_t> packed((n + 7) / 8);
      uLongf len = uLongf(packed.size());
      const auto src = view(header.mask);
      if (uncompress(packed.data(), &len, src.data(), uLong(src.size())) != Z_OK || len != packed.size()) {
        fail("no-data mask: corrupt zlib data", header.mask.offset);
        return;
      }
      mask.resize(n);
      for (std::size_t i = 0; i < n; ++i) mask[i] = (packed[i / 8] >> (i % 8)) & 1;
    }
    maskDone = true;
  }
  if (!maskDone) return;
  while (channelsDecoded < header.channels.size() && has(header.channels[channelsDecoded])) {
    const std::size_t c = channelsDecoded;
    const Section& s = header.channels[c];
    if (!checkCrc(s, "channel " + std::to_string(c))) return;
    std::vector<std::int32_t> q;
    if (auto st = codec::decodeChannel(header.coder, table, view(s), c, plan.layout, previousChannel, q,
                                         c < header.passes.size() ? &header.passes[c] : nullptr);
        !st.ok) {
      fail("channel " + std::to_string(c) + ": " + st.message, s.offset + st.byteOffset);
      return;
    }
    codec::dequantizeChannel(q, c, *layout, weights, bandOf, header.quantBits, header.coeffMin, header.coeffMax, flat);
    previousChannel = std::move(q);
    ++channelsDecoded;
  }
  // The last channel's values are context for no further channel.
  if (channelsDecoded == header.channels.size()) std::vector<std::int32_t>().swap(previousChannel);
  if (channelsDecoded == header.channels.size() && !constraintsDone && has(header.constraints)) {
    if (!checkCrc(header.constraints, "constraints")) return;
    if (header.constraints.length > 0)
      if (auto st = constraint::decodeConstraints(view(header.constraints), constraints); !st.ok) {
        fail("constraints: " + st.message, header.constraints.offset + st.byteOffset);
        return;
      }
    constraintsDone = true;
  }
}

StreamDecoder::StreamDecoder() : m_state(std::make_unique<State>()) {}
StreamDecoder::~StreamDecoder() = default;

bool StreamDecoder::feed(std::span<const std::uint8_t> chunk) {
  if (!m_state->status.ok) return false;
  m_state->bytes.insert(m_state->bytes.end(), chunk.begin(), chunk.end());
  m_state->process();
  return m_state->status.ok;
}

bool StreamDecoder::headerReady() const { return m_state->headerReady; }
const StreamHeader& StreamDecoder::header() const { return m_state->header; }
std::size_t StreamDecoder::channelsDecoded() const { return m_state->channelsDecoded; }
bool StreamDecoder::complete() const { return m_state->constraintsDone; }
std::uint64_t StreamDecoder::bytesReceived() const { return m_state->bytes.size(); }
const codec::Status& StreamDecoder::status() const { return m_state->status; }
const wavelet::TransformPlan& StreamDecoder::plan() const { return m_state->plan; }
const std::vector<constraint::Polyline>& StreamDecoder::constraints() const { return m_state->constraints; }
const std::vector<std::uint8_t>& StreamDecoder::noDataMask() const { return m_state->mask; }

codec::Status StreamDecoder::finish() const {
  const State& s = *m_state;
  if (!s.status.ok) return s.status;
  const std::uint64_t got = s.bytes.size();
  if (!s.headerReady) return codec::Status::failure("stream ends at byte " + std::to_string(got) + " inside the header", got);
  if (!s.maskDone) return codec::Status::failure("stream ends at byte " + std::to_string(got) + " inside the no-data mask", got);
  if (s.channelsDecoded < s.header.channels.size())
    return codec::Status::failure("stream ends at byte " + std::to_string(got) + " inside channel " +
                                      std::to_string(s.channelsDecoded) + " (" + std::to_string(s.channelsDecoded) + " of " +
                                      std::to_string(s.header.channels.size()) + " channels complete)",
                                  got);
  if (!s.constraintsDone) return codec::Status::failure("stream ends at byte " + std::to_string(got) + " inside the constraints", got);
  if (got > s.header.streamSize())
    return codec::Status::failure("trailing bytes after the stream end", s.header.streamSize());
  return codec::Status::success();
}

wavelet::Pyramid StreamDecoder::pyramid(std::size_t channels) const {
  const State& s = *m_state;
  assert(s.headerReady && channels <= s.channelsDecoded);
  const std::size_t used = channels < s.layout->channelCount() ? s.layout->channelBegin(channels) : s.flat.size();
  return s.layout->unflatten(s.flat, used); // no copy of the coefficient vector
}

wavelet::BSplineField StreamDecoder::field(std::size_t channels) const {
  const State& s = *m_state;
  assert(channels >= 1);
  const wavelet::BSplineField unit = wavelet::fieldAtLevel(pyramid(channels), s.plan, int(channels) - 1);
  // Denormalise the coefficients (B-splines form a partition of unity, so affine maps of the
  // function are affine maps of its coefficients).
  grid::NdArray c = unit.coefficients();
  const double range = s.header.valueMax > s.header.valueMin ? s.header.valueMax - s.header.valueMin : 1.0;
  for (double& x : c.data) x = s.header.valueMin + range * x;
  std::vector<std::size_t> n(unit.rank());
  for (std::size_t a = 0; a < n.size(); ++a) n[a] = unit.intervals(a);
  return wavelet::BSplineField(unit.order(), n, std::move(c), s.plan.finestIntervals());
}

grid::Grid StreamDecoder::grid(std::size_t channels) const {
  const State& s = *m_state;
  assert(channels >= 1 && channels <= s.channelsDecoded);
  // The pyramid is freed once the field is synthesised, before the samples are evaluated.
  const wavelet::BSplineField field = [&] { return wavelet::fieldAtLevel(pyramid(channels), s.plan, int(channels) - 1); }();
  grid::NdArray rec = wavelet::evaluateAtSamples(field, s.plan);
  grid::Grid g;
  g.dims.assign(s.header.originalDims.begin(), s.header.originalDims.end());
  const double range = s.header.valueMax > s.header.valueMin ? s.header.valueMax - s.header.valueMin : 1.0;
  for (double& x : rec.data) x = s.header.valueMin + range * x; // in place: one copy of the samples
  g.values = std::move(rec.data);
  g.spacing = s.header.spacing;
  g.origin = s.header.origin;
  g.sourceType = s.header.sourceType;
  applyMetadataJson(s.header.metadataJson, g);
  g.noData = s.mask;
  return g;
}

grid::Grid decodeGrid(std::span<const std::uint8_t> bytes, const std::string& name, std::size_t channels) {
  StreamDecoder d;
  d.feed(bytes);
  if (auto st = d.finish(); !st.ok) throw FileError(name, st.message + " (byte offset " + std::to_string(st.byteOffset) + ")");
  if (channels == 0) channels = d.header().channels.size();
  if (channels > d.header().channels.size())
    throw InvalidSetting("channels", "the stream has " + std::to_string(d.header().channels.size()) + " channels");
  return d.grid(channels);
}

} // namespace splinewave::stream
