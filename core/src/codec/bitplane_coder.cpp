// SPDX-License-Identifier: AGPL-3.0-or-later
// Embedded bit-plane coder of quantised wavelet coefficients (coder id 2): an alternative to the
// paper's §3.2 Huffman/run-length coder that codes the same band-weighted integers of eq. (8)
// bit-plane by bit-plane, so any prefix of a channel is a coarser quantisation of it. Set
// partitioning after SPECK (Pearlman, Islam, Nagaraj & Said, IEEE TCSVT 2004) with the
// sorting / refinement passes of SPIHT (Said & Pearlman, IEEE TCSVT 1996), decisions coded by the
// adaptive binary range coder (range_coder.hpp) under EBCOT-style neighbourhood contexts
// (Taubman, IEEE TIP 2000). Written from the papers; see bitplane_coder.hpp for the algorithm,
// the pass numbering and the embedding argument.
#include "splinewave/codec/bitplane_coder.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <string>

#include "splinewave/codec/coefficient_coder.hpp"
#include "splinewave/codec/range_coder.hpp"
#include "splinewave/error.hpp"

namespace splinewave::codec {

std::size_t bitplanePassCount(int topPlane) { return topPlane < 0 ? 0 : std::size_t(2 * topPlane + 1); }
int bitplanePassPlane(int topPlane, std::size_t pass) { return topPlane - int((pass + 1) / 2); }
bool bitplanePassIsRefinement(std::size_t pass) { return pass > 0 && pass % 2 == 0; }

namespace {

constexpr int kMaxDepth = 40; // a split halves every axis longer than 1: depth ≤ 32

/// A box of one band (coordinates within the band; ranks above 3 fold into axis 2).
struct Box {
  std::uint32_t x, y, z;
  std::uint32_t sx, sy, sz;
  std::uint32_t maxMag; ///< encoder only: max |v| over the box
  std::uint32_t band;
  std::uint64_t volume() const { return std::uint64_t(sx) * sy * sz; }
};

struct BandGeometry {
  std::size_t offset = 0;
  std::uint32_t d0 = 1, d1 = 1, d2 = 1;
};

/// A significant coefficient.
struct Significant {
  std::uint32_t index;  ///< within the channel
  std::uint32_t mag;    ///< known bits (planes ≥ lowest)
  std::uint8_t lowest;  ///< lowest plane known
  std::uint8_t sigPlane;
  std::uint8_t negative;
  std::uint32_t band;
};

struct BandModels {
  std::array<std::array<BitModel, 3>, 40> setSig{}; ///< by bit width of the box volume, significant neighbours
  std::array<BitModel, 4> coefSig{}; ///< by significant neighbours 0 / 1 / 2 / 3+
  std::array<BitModel, 3> sign{};    ///< by the previous neighbour along axis 0: none / + / −
  std::array<BitModel, 2> refine{};  ///< first refinement or later
};

struct EncoderIo {
  static constexpr bool kDecode = false;
  RangeEncoder coder;
  unsigned bit(BitModel& m, unsigned b) {
    coder.encodeBit(m, b);
    return b;
  }
  bool stopped() const { return false; }
};

struct DecoderIo {
  static constexpr bool kDecode = true;
  explicit DecoderIo(std::span<const std::uint8_t> bytes) : coder(bytes) {}
  RangeDecoder coder;
  bool stop = false;
  /// Decodes a decision unless the decoder already needed a byte past the segment (then every
  /// later decision would depend on missing bytes: stop).
  unsigned bit(BitModel& m, unsigned) {
    if (stop || coder.overrun() || coder.corrupt()) {
      stop = true;
      return 0;
    }
    return coder.decodeBit(m);
  }
  bool stopped() const { return stop; }
};

inline std::uint32_t magnitudeOf(std::int32_t v) { return v < 0 ? std::uint32_t(-std::int64_t(v)) : std::uint32_t(v); }
inline double sq(double x) { return x * x; }
/// Reconstruction of a coefficient with known bits \p mag down to plane \p lowest.
inline std::uint32_t reconstruct(std::uint32_t mag, int lowest) {
  return lowest >= 3 ? mag + 3u * (1u << (lowest - 3)) : lowest >= 1 ? mag | (1u << (lowest - 1)) : mag;
}

/// The coder state shared by encoder and decoder; Io supplies (or consumes) the decisions.
template <class Io> struct Speck {
  Io io;
  const std::int32_t* values = nullptr; ///< encoder only
  std::size_t count = 0;
  int top = -1;
  std::size_t pass = 0;
  std::vector<BandGeometry> bands;
  std::vector<BandModels> models;
  std::array<std::vector<Box>, kMaxDepth> lis;
  std::vector<Significant> lsp;
  std::vector<std::uint8_t> state; ///< 0 insignificant, 1 positive, 2 negative
  std::size_t lspBeforePlane = 0;
  double drop = 0; ///< encoder: distortion decrease of the current pass

  template <class... A>
  Speck(std::span<const BandShape> shapes, A&&... ioArgs) : io(std::forward<A>(ioArgs)...) {
    for (const auto& s : shapes) {
      BandGeometry g;
      g.offset = count;
      std::uint64_t n = 1;
      for (std::size_t a = 0; a < s.dims.size(); ++a) {
        const auto d = std::uint32_t(s.dims[a]);
        if (a == 0) g.d0 = d;
        else if (a == 1) g.d1 = d;
        else g.d2 *= d;
        n *= s.dims[a];
      }
      count += std::size_t(n);
      bands.push_back(g);
    }
    models.resize(bands.size());
    state.assign(count, 0);
  }

  std::uint32_t scanMax(const Box& b) const {
    const BandGeometry& g = bands[b.band];
    std::uint32_t m = 0;
    for (std::uint32_t z = b.z; z < b.z + b.sz; ++z)
      for (std::uint32_t y = b.y; y < b.y + b.sy; ++y) {
        const std::int32_t* row = values + g.offset + (std::size_t(z) * g.d1 + y) * g.d0;
        for (std::uint32_t x = b.x; x < b.x + b.sx; ++x) m = std::max(m, magnitudeOf(row[x]));
      }
    return m;
  }

  void start() {
    for (std::uint32_t i = 0; i < bands.size(); ++i) {
      const BandGeometry& g = bands[i];
      if (std::uint64_t(g.d0) * g.d1 * g.d2 == 0) continue;
      Box b{0, 0, 0, g.d0, g.d1, g.d2, 0, i};
      if (!Io::kDecode) b.maxMag = scanMax(b);
      lis[0].push_back(b);
    }
  }

  std::size_t flatIndex(const Box& b) const {
    const BandGeometry& g = bands[b.band];
    return g.offset + (std::size_t(b.z) * g.d1 + b.y) * g.d0 + b.x;
  }

  int neighbourClass(const Box& b, std::size_t idx) const {
    const BandGeometry& g = bands[b.band];
    int n = 0;
    if (b.x > 0) n += state[idx - 1] != 0;
    if (b.x + 1 < g.d0) n += state[idx + 1] != 0;
    if (b.y > 0) n += state[idx - g.d0] != 0;
    if (b.y + 1 < g.d1) n += state[idx + g.d0] != 0;
    const std::size_t plane = std::size_t(g.d0) * g.d1;
    if (b.z > 0) n += state[idx - plane] != 0;
    if (b.z + 1 < g.d2) n += state[idx + plane] != 0;
    return std::min(n, 3);
  }

  /// Significant coefficients just outside the box's first corner along each axis, before and
  /// after it (0 / 1 / 2+): busy surroundings make a significant box likelier.
  int boxNeighbourClass(const Box& b) const {
    const BandGeometry& g = bands[b.band];
    const std::size_t idx = flatIndex(b);
    const std::size_t plane = std::size_t(g.d0) * g.d1;
    int n = 0;
    if (b.x > 0) n += state[idx - 1] != 0;
    if (b.x + b.sx < g.d0) n += state[idx + b.sx] != 0;
    if (b.y > 0) n += state[idx - g.d0] != 0;
    if (b.y + b.sy < g.d1) n += state[idx + std::size_t(b.sy) * g.d0] != 0;
    if (b.z > 0) n += state[idx - plane] != 0;
    if (b.z + b.sz < g.d2) n += state[idx + std::size_t(b.sz) * plane] != 0;
    return std::min(n, 2);
  }

  /// Codes "max |v| over the box ≥ 2^n".
  unsigned codeSignificance(const Box& b, int n) {
    BandModels& m = models[b.band];
    const unsigned s = Io::kDecode ? 0u : unsigned((b.maxMag >> n) != 0);
    const std::uint64_t v = b.volume();
    if (v == 1) return io.bit(m.coefSig[std::size_t(neighbourClass(b, flatIndex(b)))], s);
    return io.bit(m.setSig[std::size_t(std::min<int>(int(std::bit_width(v)), 39))][std::size_t(boxNeighbourClass(b))], s);
  }

  /// A coefficient found significant at plane n: its sign, then the LSP.
  void newSignificant(const Box& b, int n) {
    const std::size_t idx = flatIndex(b);
    BandModels& m = models[b.band];
    const unsigned ctx = b.x > 0 ? state[idx - 1] : 0u;
    const unsigned negative = io.bit(m.sign[ctx], Io::kDecode ? 0u : unsigned(values[idx] < 0));
    if (io.stopped()) return;
    state[idx] = std::uint8_t(1 + negative);
    lsp.push_back({std::uint32_t(idx), 1u << n, std::uint8_t(n), std::uint8_t(n), std::uint8_t(negative), b.band});
    if (!Io::kDecode) {
      const double v = magnitudeOf(values[idx]);
      drop += sq(v) - sq(v - reconstruct(1u << n, n));
    }
  }

  /// A significant box at depth \p depth: a coefficient joins the LSP, a set is split.
  void processSignificant(const Box& b, int n, int depth) {
    if (b.volume() == 1) return newSignificant(b, n);
    std::array<Box, 8> children;
    int count8 = 0;
    const std::uint32_t hx = (b.sx + 1) / 2, hy = (b.sy + 1) / 2, hz = (b.sz + 1) / 2;
    for (int cz = 0; cz < (b.sz > 1 ? 2 : 1); ++cz)
      for (int cy = 0; cy < (b.sy > 1 ? 2 : 1); ++cy)
        for (int cx = 0; cx < (b.sx > 1 ? 2 : 1); ++cx) {
          Box c = b;
          if (b.sx > 1) c.x = b.x + (cx ? hx : 0), c.sx = cx ? b.sx - hx : hx;
          if (b.sy > 1) c.y = b.y + (cy ? hy : 0), c.sy = cy ? b.sy - hy : hy;
          if (b.sz > 1) c.z = b.z + (cz ? hz : 0), c.sz = cz ? b.sz - hz : hz;
          if (!Io::kDecode) c.maxMag = scanMax(c);
          children[std::size_t(count8++)] = c;
        }
    bool any = false;
    for (int k = 0; k < count8; ++k) {
      const Box& c = children[std::size_t(k)];
      const bool sig = (k == count8 - 1 && !any) ? true : codeSignificance(c, n) != 0;
      if (io.stopped()) return;
      if (sig) {
        any = true;
        processSignificant(c, n, depth + 1);
        if (io.stopped()) return;
      } else {
        lis[std::size_t(std::min(depth + 1, kMaxDepth - 1))].push_back(c);
      }
    }
  }

  void sortingPass(int n) {
    lspBeforePlane = lsp.size();
    for (int d = kMaxDepth - 1; d >= 0; --d) {
      std::vector<Box>& list = lis[std::size_t(d)];
      std::size_t kept = 0;
      const std::size_t size = list.size();
      for (std::size_t i = 0; i < size; ++i) {
        const Box b = list[i];
        const bool sig = codeSignificance(b, n) != 0;
        if (io.stopped()) return;
        if (!sig) {
          list[kept++] = b;
          continue;
        }
        processSignificant(b, n, d);
        if (io.stopped()) return;
      }
      list.resize(kept);
    }
  }

  void refinementPass(int n) {
    for (std::size_t i = 0; i < lspBeforePlane; ++i) {
      Significant& e = lsp[i];
      BandModels& m = models[e.band];
      const std::uint32_t mag = Io::kDecode ? 0u : magnitudeOf(values[e.index]);
      const unsigned b = io.bit(m.refine[e.sigPlane == n + 1 ? 0 : 1], (mag >> n) & 1u);
      if (io.stopped()) return;
      const std::uint32_t next = e.mag | (b << n);
      if (!Io::kDecode) drop += sq(double(mag) - reconstruct(e.mag, e.lowest)) - sq(double(mag) - reconstruct(next, n));
      e.mag = next;
      e.lowest = std::uint8_t(n);
    }
  }

  /// Codes pass number \p pass (see the header's numbering).
  void runPass() {
    drop = 0;
    const int plane = bitplanePassPlane(top, pass);
    if (bitplanePassIsRefinement(pass)) refinementPass(plane);
    else sortingPass(plane);
    ++pass;
  }
};

std::size_t countOfBands(std::span<const BandShape> bands, bool& tooMany) {
  std::size_t n = 0;
  tooMany = false;
  for (const auto& b : bands) {
    std::size_t c = 1;
    for (auto d : b.dims) {
      if (d != 0 && c > kMaxCoefficientCount / d) {
        tooMany = true;
        return 0;
      }
      c *= d;
    }
    n += c;
    if (n > kMaxCoefficientCount) {
      tooMany = true;
      return 0;
    }
  }
  return n;
}

} // namespace

struct BitplaneEncoder::Impl {
  std::vector<std::int32_t> values;
  Speck<EncoderIo> speck;
  double energy = 0;
  Impl(std::span<const std::int32_t> v, std::span<const BandShape> bands) : values(v.begin(), v.end()), speck(bands) {}
};

BitplaneEncoder::BitplaneEncoder(std::span<const std::int32_t> values, std::span<const BandShape> bands) {
  bool tooMany = false;
  const std::size_t n = countOfBands(bands, tooMany);
  if (tooMany || n != values.size())
    throw InvalidArgument("bit-plane coder: " + std::to_string(values.size()) + " values for bands of " + std::to_string(n));
  m_impl = std::make_unique<Impl>(values, bands);
  std::uint32_t maxMag = 0;
  for (std::int32_t v : m_impl->values) {
    if (v == std::numeric_limits<std::int32_t>::min()) throw InvalidArgument("bit-plane coder: value INT32_MIN");
    maxMag = std::max(maxMag, magnitudeOf(v));
    m_impl->energy += sq(double(v));
  }
  Speck<EncoderIo>& s = m_impl->speck;
  s.values = m_impl->values.data();
  s.top = int(std::bit_width(maxMag)) - 1;
  if (s.top >= 0) s.start();
}

BitplaneEncoder::~BitplaneEncoder() = default;
BitplaneEncoder::BitplaneEncoder(BitplaneEncoder&&) noexcept = default;
BitplaneEncoder& BitplaneEncoder::operator=(BitplaneEncoder&&) noexcept = default;

int BitplaneEncoder::topPlane() const { return m_impl->speck.top; }
std::size_t BitplaneEncoder::passesCoded() const { return m_impl->speck.pass; }
bool BitplaneEncoder::done() const { return m_impl->speck.pass >= bitplanePassCount(m_impl->speck.top); }
double BitplaneEncoder::energy() const { return m_impl->energy; }

BitplanePassInfo BitplaneEncoder::encodePass() {
  Speck<EncoderIo>& s = m_impl->speck;
  s.runPass();
  return {s.io.coder.decodableSize(), s.drop};
}

std::vector<std::uint8_t> BitplaneEncoder::finish() {
  if (m_impl->speck.top < 0) return {};
  return m_impl->speck.io.coder.finish();
}

std::vector<std::uint8_t> BitplaneEncoder::flushedCopy() const {
  if (m_impl->speck.top < 0) return {};
  RangeEncoder copy = m_impl->speck.io.coder;
  return copy.finish();
}

std::vector<std::uint8_t> encodeChannelBitplane(std::span<const std::int32_t> values, std::span<const BandShape> bands,
                                                BitplanePasses& passes) {
  BitplaneEncoder e(values, bands);
  passes = BitplanePasses{};
  passes.topPlane = e.topPlane();
  while (!e.done()) passes.ends.push_back(e.encodePass().end);
  return e.finish();
}

Status decodeChannelBitplane(std::span<const std::uint8_t> segment, std::span<const BandShape> bands,
                             const BitplanePasses& passes, std::vector<std::int32_t>& out) {
  out.clear();
  bool tooMany = false;
  const std::size_t n = countOfBands(bands, tooMany);
  if (tooMany) return Status::failure("bit-plane channel: more than 2^30 coefficients", 0);
  const int top = passes.topPlane;
  if (top < -1 || top > kBitplaneMaxPlane)
    return Status::failure("bit-plane channel: top plane " + std::to_string(top) + " outside −1…30", 0);
  const std::size_t total = bitplanePassCount(top);
  if (passes.ends.size() > total)
    return Status::failure("bit-plane channel: " + std::to_string(passes.ends.size()) + " pass ends for " +
                               std::to_string(total) + " passes",
                           0);
  for (std::size_t i = 0; i < passes.ends.size(); ++i)
    if (passes.ends[i] < 5 || (i > 0 && passes.ends[i] < passes.ends[i - 1]))
      return Status::failure("bit-plane channel: pass " + std::to_string(i) + " end " + std::to_string(passes.ends[i]) +
                                 " is below 5 or before the previous pass end",
                             0);
  if (top < 0 && !segment.empty()) return Status::failure("bit-plane channel: bytes in an all-zero channel", 0);
  // Passes complete within the bytes at hand; a longer prefix holds part of the next pass.
  std::size_t complete = 0;
  while (complete < passes.ends.size() && passes.ends[complete] <= segment.size()) ++complete;
  const std::uint64_t completeEnd = complete ? passes.ends[complete - 1] : 0;
  if (complete == total && segment.size() > completeEnd)
    return Status::failure("bit-plane channel: " + std::to_string(segment.size() - completeEnd) +
                               " bytes after the last pass",
                           completeEnd);
  out.assign(n, 0);
  if (top < 0 || segment.empty()) return Status::success();
  Speck<DecoderIo> s(bands, segment);
  s.top = top;
  s.start();
  for (std::size_t k = 0; k < complete; ++k) {
    s.runPass();
    const std::uint64_t at = s.io.coder.byteOffset();
    if (s.io.stopped() || at != passes.ends[k]) {
      out.clear();
      return Status::failure("bit-plane channel: pass " + std::to_string(k) + " ends at byte " + std::to_string(at) +
                                 ", the index says " + std::to_string(passes.ends[k]),
                             std::min<std::uint64_t>(at, segment.size()));
    }
  }
  if (complete < total && segment.size() > completeEnd) s.runPass(); // the partial pass, up to the last byte
  for (const Significant& e : s.lsp) {
    const auto r = std::int32_t(reconstruct(e.mag, e.lowest));
    out[e.index] = e.negative ? -r : r;
  }
  return Status::success();
}

} // namespace splinewave::codec
