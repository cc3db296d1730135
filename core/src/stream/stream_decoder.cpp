// SPDX-License-Identifier: AGPL-3.0-or-later
// Progressive channel-by-channel decoding of .swv streams (paper §3.2 progression, §4.2).
#include "splinewave/stream/stream_decoder.hpp"

#include "splinewave/codec/coefficient_coder.hpp"
#include "splinewave/codec/channel_coding.hpp"
#include "splinewave/codec/compact_channel.hpp"
#include "splinewave/codec/crc32.hpp"
#include "splinewave/codec/huffman_table.hpp"
#include "splinewave/codec/quantizer.hpp"
#include "splinewave/error.hpp"
#include "splinewave/stream/grid_metadata.hpp"
#include "splinewave/util/allocator_tuning.hpp"

#include <zlib.h>

#include <cassert>

namespace splinewave::stream {

struct StreamDecoder::State {
  std::vector<std::uint8_t> bytes;           ///< the stream so far (released once it is all decoded)
  std::uint64_t received = 0;                ///< bytes fed, trailing ones included
  codec::Status status;
  bool headerReady = false;
  StreamHeader header;
  wavelet::TransformPlan plan;
  std::unique_ptr<wavelet::ChannelLayout> layout;
  codec::HuffmanTable table;
  std::vector<double> weights;
  double step = 0.0;                          ///< dequantisation step (weighted units)
  std::vector<codec::CompactChannel> stored;  ///< quantised values of the decoded channels
  bool channelsReleased = false;              ///< releaseChannels() dropped them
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

  /// Dequantises band \p band (0: the coarse array) of level \p level into \p dst at offset \p lo.
  void dequantizeBand(int level, std::size_t band, grid::NdArray& dst, const std::vector<std::size_t>& lo) const;
  /// The pyramid of the first \p channels channels (finer ones zero); detail arrays of levels
  /// ≥ \p allocated are left empty (reconstruct() below that level never reads them).
  wavelet::Pyramid pyramidOf(std::size_t channels, int allocated) const;
  /// Scaling coefficients (normalised units) of level channels − 1.
  grid::NdArray levelCoefficients(std::size_t channels) const;
  /// The field of the first \p channels channels in normalised units.
  wavelet::BSplineField unitField(std::size_t channels) const;
  /// The samples of \p unit (unitField(channels)) in data units, slabs of about \p slabSamples.
  void slabsOf(const wavelet::BSplineField& unit, const SlabSink& sink, std::size_t slabSamples) const;
  /// \p unit in data units (denormalised): B-splines form a partition of unity, so affine maps
  /// of the function are affine maps of its coefficients.
  void denormalise(wavelet::BSplineField& unit) const;
};

void StreamDecoder::State::dequantizeBand(int level, std::size_t band, grid::NdArray& dst,
                                          const std::vector<std::size_t>& lo) const {
  const wavelet::PyramidLayout& pl = plan.layout;
  const std::size_t channel = band == 0 ? 0 : std::size_t(level) + 1;
  const std::vector<std::size_t> dims = band == 0 ? pl.scalingDims(0) : pl.bandDims(level, band);
  const std::size_t begin = (band == 0 ? 0 : layout->bandBegin(level, band)) - layout->channelBegin(channel);
  const double weight = weights[band == 0 ? 0 : 1 + std::size_t(level) * pl.bandCount() + band - 1];
  // Runs along axis 0: the band is stored axis 0 fastest, like dst.
  const std::size_t runs = grid::NdArray::count(dims) / dims[0], rank = dims.size();
  std::vector<std::size_t> idx(rank, 0);
  for (std::size_t r = 0; r < runs; ++r) {
    std::size_t off = 0;
    for (std::size_t a = rank; a-- > 0;) off = off * dst.dims[a] + lo[a] + idx[a];
    stored[channel].dequantize(begin + r * dims[0], dims[0], step, weight, dst.data.data() + off);
    for (std::size_t a = 1; a < rank && ++idx[a] == dims[a]; ++a) idx[a] = 0;
  }
}

wavelet::Pyramid StreamDecoder::State::pyramidOf(std::size_t channels, int allocated) const {
  const wavelet::PyramidLayout& pl = plan.layout;
  const std::vector<std::size_t> origin(pl.rank(), 0);
  wavelet::Pyramid pyr;
  pyr.layout = pl;
  pyr.coarse = grid::NdArray(pl.scalingDims(0));
  if (channels > 0) dequantizeBand(0, 0, pyr.coarse, origin);
  pyr.details.resize(std::size_t(pl.levels));
  for (int j = 0; j < allocated; ++j)
    for (std::size_t b = 1; b <= pl.bandCount(); ++b) {
      grid::NdArray band(pl.bandDims(j, b));
      if (std::size_t(j) + 1 < channels) dequantizeBand(j, b, band, origin);
      pyr.details[std::size_t(j)].push_back(std::move(band));
    }
  return pyr;
}

grid::NdArray StreamDecoder::State::levelCoefficients(std::size_t channels) const {
  const wavelet::PyramidLayout& pl = plan.layout;
  const int s = int(channels) - 1;
  if (s == 0) return pyramidOf(1, 0).coarse;
  // c_{s−1} from the coarser channels, then the last step in place on the Mallat array, which
  // receives the level's details straight from the compact channel: one array of the level's
  // size (reconstruct() would also hold the pyramid and a second array).
  // c_{s−1} is synthesised in the prefix of the big array's storage (reserved: untouched pages
  // cost nothing) and then spread to its Mallat positions in place, so it never coexists with a
  // copy of itself.
  grid::NdArray mallat;
  {
    const wavelet::Pyramid coarser = pyramidOf(channels - 1, s - 1);
    mallat.data.reserve(grid::NdArray::count(pl.scalingDims(s)));
    if (s == 1) {
      mallat.dims = coarser.coarse.dims;
      mallat.data.assign(coarser.coarse.data.begin(), coarser.coarse.data.end());
    } else {
      // reconstruct(coarser, s − 1), its last step done here.
      grid::NdArray cur = wavelet::reconstruct(coarser, s - 2);
      mallat.dims = pl.scalingDims(s - 1);
      mallat.data.assign(grid::NdArray::count(mallat.dims), 0.0);
      wavelet::insertBlock(mallat, cur, std::vector<std::size_t>(pl.rank(), 0));
      cur = grid::NdArray();
      std::vector<std::size_t> at(pl.rank());
      for (std::size_t b = 1; b <= pl.bandCount(); ++b) {
        for (std::size_t a = 0; a < pl.rank(); ++a) at[a] = (b >> a) & 1 ? pl.scalingDims(s - 2)[a] : 0;
        wavelet::insertBlock(mallat, coarser.details[std::size_t(s) - 2][b - 1], at);
      }
      wavelet::synthesizeInPlace(mallat, pl, s - 2);
    }
  }
  wavelet::embedInPlace(mallat, pl.scalingDims(s));
  std::vector<std::size_t> lo(pl.rank());
  const std::vector<std::size_t> coarseDims = pl.scalingDims(s - 1);
  for (std::size_t b = 1; b <= pl.bandCount(); ++b) {
    for (std::size_t a = 0; a < pl.rank(); ++a) lo[a] = (b >> a) & 1 ? coarseDims[a] : 0;
    dequantizeBand(s - 1, b, mallat, lo);
  }
  wavelet::synthesizeInPlace(mallat, pl, s - 1);
  return mallat;
}

wavelet::BSplineField StreamDecoder::State::unitField(std::size_t channels) const {
  std::vector<std::size_t> n(plan.layout.rank());
  for (std::size_t a = 0; a < n.size(); ++a) n[a] = plan.layout.intervals(a, int(channels) - 1);
  return wavelet::BSplineField(plan.layout.order, n, levelCoefficients(channels), plan.finestIntervals());
}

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
    step = codec::dequantizationStep(header.quantBits, header.coeffMin, header.coeffMax);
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
    stored.emplace_back(q);
    previousChannel = std::move(q);
    ++channelsDecoded;
  }
  // The last channel's values are context for no further channel. They are the largest array
  // of the decoding (4 bytes a coefficient of the finest channel, a hole in the heap below its
  // compact copy): its pages go back to the system.
  if (channelsDecoded == header.channels.size() && previousChannel.capacity() > 0) {
    std::vector<std::int32_t>().swap(previousChannel);
    util::releaseFreedMemory();
  }
  if (channelsDecoded == header.channels.size() && !constraintsDone && has(header.constraints)) {
    if (!checkCrc(header.constraints, "constraints")) return;
    if (header.constraints.length > 0)
      if (auto st = constraint::decodeConstraints(view(header.constraints), constraints); !st.ok) {
        fail("constraints: " + st.message, header.constraints.offset + st.byteOffset);
        return;
      }
    constraintsDone = true;
    // Every section is decoded: the bytes are never read again.
    std::vector<std::uint8_t>().swap(bytes);
  }
}

StreamDecoder::StreamDecoder() : m_state(std::make_unique<State>()) {}
StreamDecoder::~StreamDecoder() = default;

bool StreamDecoder::feed(std::span<const std::uint8_t> chunk) {
  if (!m_state->status.ok) return false;
  m_state->received += chunk.size();
  // Trailing bytes (finish() reports them), or bytes for channels already released.
  if (m_state->constraintsDone || m_state->channelsReleased) return true;
  m_state->bytes.insert(m_state->bytes.end(), chunk.begin(), chunk.end());
  m_state->process();
  return m_state->status.ok;
}

bool StreamDecoder::headerReady() const { return m_state->headerReady; }
const StreamHeader& StreamDecoder::header() const { return m_state->header; }
std::size_t StreamDecoder::channelsDecoded() const { return m_state->channelsDecoded; }
bool StreamDecoder::complete() const { return m_state->constraintsDone; }
std::uint64_t StreamDecoder::bytesReceived() const { return m_state->received; }
const codec::Status& StreamDecoder::status() const { return m_state->status; }
const wavelet::TransformPlan& StreamDecoder::plan() const { return m_state->plan; }
const std::vector<constraint::Polyline>& StreamDecoder::constraints() const { return m_state->constraints; }
const std::vector<std::uint8_t>& StreamDecoder::noDataMask() const { return m_state->mask; }
bool StreamDecoder::channelsReleased() const { return m_state->channelsReleased; }

void StreamDecoder::releaseChannels() {
  State& s = *m_state;
  if (s.channelsReleased) return;
  std::vector<codec::CompactChannel>().swap(s.stored);
  std::vector<std::int32_t>().swap(s.previousChannel);
  std::vector<std::uint8_t>().swap(s.bytes);
  s.channelsReleased = true;
  util::releaseFreedMemory();
}

codec::Status StreamDecoder::finish() const {
  const State& s = *m_state;
  if (!s.status.ok) return s.status;
  const std::uint64_t got = s.received;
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
  assert(s.headerReady && channels <= s.channelsDecoded && (channels == 0 || !s.channelsReleased));
  return s.pyramidOf(channels, s.plan.layout.levels);
}

namespace {
double valueRange(const StreamHeader& h) { return h.valueMax > h.valueMin ? h.valueMax - h.valueMin : 1.0; }
} // namespace

void StreamDecoder::State::denormalise(wavelet::BSplineField& unit) const {
  unit.mapValues(header.valueMin, valueRange(header));
}

wavelet::BSplineField StreamDecoder::field(std::size_t channels) const {
  const State& s = *m_state;
  assert(channels >= 1 && channels <= s.channelsDecoded && !s.channelsReleased);
  wavelet::BSplineField f = s.unitField(channels);
  s.denormalise(f);
  return f;
}

grid::Grid StreamDecoder::gridShape() const {
  const State& s = *m_state;
  grid::Grid g;
  g.dims.assign(s.header.originalDims.begin(), s.header.originalDims.end());
  g.spacing = s.header.spacing;
  g.origin = s.header.origin;
  g.sourceType = s.header.sourceType;
  applyMetadataJson(s.header.metadataJson, g);
  g.noData = s.mask;
  return g;
}

void StreamDecoder::evaluateSlabs(std::size_t channels, const SlabSink& sink) const {
  // Slabs of about 1/16 of the samples (at least 8 planes: each slab re-reads the k − 1 planes
  // of coefficients it shares with the next).
  evaluateSlabs(channels, sink, grid::NdArray::count(m_state->plan.sampleDims) / 16);
}

void StreamDecoder::evaluateSlabs(std::size_t channels, const SlabSink& sink, std::size_t slabSamples) const {
  const State& s = *m_state;
  assert(channels >= 1 && channels <= s.channelsDecoded && !s.channelsReleased);
  s.slabsOf(s.unitField(channels), sink, slabSamples);
}

wavelet::BSplineField StreamDecoder::takeSlabsAndField(std::size_t channels, const SlabSink& sink) {
  State& s = *m_state;
  assert(channels >= 1 && channels <= s.channelsDecoded && !s.channelsReleased);
  wavelet::BSplineField f = s.unitField(channels);
  releaseChannels(); // synthesised: the slabs read only the level's coefficients
  s.slabsOf(f, sink, grid::NdArray::count(s.plan.sampleDims) / 16);
  s.denormalise(f);
  return f;
}

void StreamDecoder::State::slabsOf(const wavelet::BSplineField& unit, const SlabSink& sink, std::size_t slabSamples) const {
  const std::vector<std::size_t>& dims = plan.sampleDims;
  std::vector<std::vector<double>> coords(dims.size());
  for (std::size_t a = 0; a < dims.size(); ++a) {
    coords[a].resize(dims[a]);
    for (std::size_t i = 0; i < dims[a]; ++i) coords[a][i] = double(i);
  }
  const std::size_t rows = dims.back(), plane = grid::NdArray::count(dims) / rows;
  const std::size_t perSlab = std::min(rows, std::max<std::size_t>(8, slabSamples / plane));
  const double range = valueRange(header);
  std::vector<double> values, spare;
  for (std::size_t z0 = 0; z0 < rows; z0 += perSlab) {
    const std::size_t z1 = std::min(rows, z0 + perSlab);
    unit.evaluateLatticeSlab(coords, z0, z1, values, spare);
    for (double& x : values) x = header.valueMin + range * x;
    sink(z0 * plane, values);
  }
}

grid::Grid StreamDecoder::grid(std::size_t channels) const {
  grid::Grid g = gridShape();
  g.values.resize(g.size());
  evaluateSlabs(channels, [&](std::size_t first, std::span<const double> v) { std::copy(v.begin(), v.end(), g.values.begin() + std::ptrdiff_t(first)); });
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
