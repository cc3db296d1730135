// SPDX-License-Identifier: AGPL-3.0-or-later
// Context-modelling coder for quantised wavelet coefficients: an alternative to the paper's
// §3.2 Huffman/run-length coder (coder id 1). The modelling follows the embedded wavelet coders
// that beat JPEG-style coding of the same integers: significance from causal neighbours in the
// band and the parent one level coarser (Shapiro's zerotree parent-child dependency; context
// modelling as in X. Wu, "High-order context modeling and embedded conditional entropy coding of
// wavelet coefficients", DCC 1997, and EBCOT's run mode, D. Taubman, IEEE TIP 2000), binarised
// values (zero flag, sign, adaptive exponent, mantissa), and an adaptive binary range coder
// (range_coder.hpp). The coarse channel uses the LOCO-I median predictor (Weinberger, Seroussi,
// Sapiro, IEEE TIP 2000). See context_coder.hpp for the model and the segment layout.
#include "splinewave/codec/context_coder.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <memory>
#include <string>

#include "splinewave/codec/coefficient_coder.hpp"
#include "splinewave/codec/range_coder.hpp"
#include "splinewave/error.hpp"

namespace splinewave::codec {
namespace {

constexpr std::int32_t kMaxMagnitude = std::numeric_limits<std::int32_t>::max();
constexpr int kZeroClasses = 12;
constexpr int kParentClasses = 7; // 0 no parent, 1: p = 0, then p relative to the parent band's mean
constexpr int kMagClasses = 18;
constexpr int kExponents = 34;    // bit widths 0..33 of |residual| - 1 (coarse residuals < 2^33)
constexpr int kDetailMaxExponent = 31;
constexpr int kResidualMaxExponent = 33;
constexpr std::size_t kRun = kContextRunLength;
static_assert(kRun == 16, "run positions are coded with 4 bits");

/// An adaptive bit probability with a learning rate that starts fast (1/2, 1/3, …, the running
/// frequency) and settles at 1/kAdaptLimit: few-sample contexts learn quickly, busy ones stay
/// precise. 16-bit state; each decision is coded with its 11-bit rounding through BitModel.
struct AdaptiveBit {
  std::uint16_t p0 = 0x8000; ///< probability of 0, in 2^-16
  std::uint16_t n = 0;       ///< decisions seen, saturating at kAdaptLimit - 2
};
constexpr int kAdaptLimit = 128;
constexpr std::array<std::uint32_t, kAdaptLimit> kReciprocal = [] {
  std::array<std::uint32_t, kAdaptLimit> r{};
  for (int i = 0; i < kAdaptLimit; ++i) r[std::size_t(i)] = std::uint32_t(65536 / (i + 2));
  return r;
}();
inline BitModel codingModel(const AdaptiveBit& a) {
  BitModel m;
  m.probability = std::uint16_t(std::clamp<int>((a.p0 + 16) >> 5, 1, int(BitModel::kOne) - 1));
  return m;
}
inline void adapt(AdaptiveBit& a, unsigned bit) {
  const std::int32_t target = bit ? 0 : 65535;
  a.p0 = std::uint16_t(a.p0 + std::int32_t(((target - std::int32_t(a.p0)) * std::int64_t(kReciprocal[a.n])) >> 16));
  if (a.n < kAdaptLimit - 2) ++a.n;
}

/// Bit tree over 4-bit symbols with AdaptiveBit nodes.
struct Tree4 {
  std::array<AdaptiveBit, 16> node{};
};

/// The adaptive models of one band; reset for every band of every channel.
struct BandModels {
  AdaptiveBit bandZero;
  std::array<AdaptiveBit, kZeroClasses> zero{};       ///< by neighbourhood class (n > 0)
  std::array<AdaptiveBit, kParentClasses> zeroQuiet{}; ///< n = 0: by parent class
  std::array<AdaptiveBit, 9> sign{};
  std::array<std::array<AdaptiveBit, kExponents>, kMagClasses> exponent{};
  std::array<std::array<AdaptiveBit, 3>, kExponents> mantissa{};
  std::array<AdaptiveBit, 4> run{};
  std::array<Tree4, 2> runPosition{};
};

/// Encoder side of the shared coding routine: codes the given decisions.
struct EncoderIo {
  static constexpr bool kDecode = false;
  RangeEncoder coder;
  unsigned bit(AdaptiveBit& model, unsigned b) {
    BitModel m = codingModel(model);
    coder.encodeBit(m, b);
    adapt(model, b);
    return b;
  }
  std::uint32_t direct(std::uint32_t value, int count) {
    coder.encodeDirectBits(value, count);
    return value;
  }
  std::uint32_t tree(Tree4& model, std::uint32_t symbol) {
    std::uint32_t node = 1;
    for (int i = 3; i >= 0; --i) node = (node << 1) | bit(model.node[node], (symbol >> i) & 1u);
    return symbol;
  }
  bool broken() const { return false; }
  void fail(const char*) {}
};

/// Decoder side: ignores the encoder's decision arguments and returns decoded ones.
struct DecoderIo {
  static constexpr bool kDecode = true;
  explicit DecoderIo(std::span<const std::uint8_t> bytes) : coder(bytes) {}
  RangeDecoder coder;
  const char* error = nullptr;
  std::uint64_t errorOffset = 0;
  unsigned bit(AdaptiveBit& model, unsigned) {
    BitModel m = codingModel(model);
    const unsigned b = coder.decodeBit(m);
    adapt(model, b);
    return b;
  }
  std::uint32_t direct(std::uint32_t, int count) { return coder.decodeDirectBits(count); }
  std::uint32_t tree(Tree4& model, std::uint32_t) {
    std::uint32_t node = 1;
    for (int i = 0; i < 4; ++i) node = (node << 1) | bit(model.node[node], 0);
    return node - 16;
  }
  bool broken() const { return error != nullptr || coder.overrun(); }
  void fail(const char* what) {
    if (!error) {
      error = what;
      errorOffset = coder.byteOffset();
    }
  }
};

inline std::uint64_t magnitude(std::int64_t v) { return std::uint64_t(v < 0 ? -v : v); }
inline unsigned signClass(std::int32_t v) { return v > 0 ? 1u : v < 0 ? 2u : 0u; }

/// Neighbourhood-activity classes for the zero flag: fine for small sums, logarithmic above.
constexpr std::array<std::uint8_t, 64> kZeroClassTable = [] {
  std::array<std::uint8_t, 64> t{};
  for (std::size_t n = 0; n < 64; ++n)
    t[n] = std::uint8_t(n < 4 ? n : n < 6 ? 4 : n < 8 ? 5 : n < 11 ? 6 : n < 15 ? 7 : n < 22 ? 8 : n < 32 ? 9 : n < 48 ? 10 : 11);
  return t;
}();
inline int zeroClass(std::uint64_t n) { return n < 64 ? kZeroClassTable[n] : kZeroClasses - 1; }
inline int parentClass(bool has, std::uint64_t p, std::uint64_t mean4) {
  if (!has) return 0;
  if (p == 0) return 1;
  const std::uint64_t p4 = 4 * p; // mean4 = 4 x mean |parent|, at least 1
  return p4 < mean4 / 2 ? 2 : p4 < mean4 ? 3 : p4 < 2 * mean4 ? 4 : p4 < 4 * mean4 ? 5 : 6;
}
inline int magClass(std::uint64_t n) { return std::min(kMagClasses - 1, int(std::bit_width(n))); }

/// Codes a nonzero \p value (sign, exponent, mantissa); returns the (decoded) value, or 0 when
/// the decoded exponent exceeds \p maxExponent's range (then io.fail was called).
template <class Io>
std::int64_t codeNonzero(Io& io, BandModels& m, int magCtx, unsigned signCtx, std::int64_t value, int maxExponent) {
  const std::uint64_t mag = Io::kDecode ? 0 : magnitude(value) - 1;
  const int width = Io::kDecode ? 0 : int(std::bit_width(mag));
  const unsigned negative = io.bit(m.sign[signCtx], value < 0 ? 1u : 0u);
  auto& em = m.exponent[std::size_t(magCtx)];
  int e = 0;
  while (e < maxExponent && io.bit(em[std::size_t(e)], width > e ? 1u : 0u)) ++e;
  std::uint64_t r = 0;
  if (e > 0) {
    r = 1;
    int below = e - 1;
    auto& mm = m.mantissa[std::size_t(e)];
    if (below > 0) {
      const unsigned b1 = io.bit(mm[0], unsigned(mag >> (below - 1)) & 1u);
      r = (r << 1) | b1;
      --below;
      if (below > 0) {
        const unsigned b2 = io.bit(mm[1 + b1], unsigned(mag >> (below - 1)) & 1u);
        r = (r << 1) | b2;
        --below;
      }
    }
    if (below > 0) {
      const auto low = std::uint32_t(mag & ((std::uint64_t{1} << below) - 1));
      r = (r << below) | io.direct(low, below);
    }
  }
  const auto result = std::int64_t(r + 1);
  return negative ? -result : result;
}

/// Band geometry and its parent band (may be absent).
struct BandView {
  std::size_t count = 0;
  std::array<std::size_t, 3> d{1, 1, 1}; ///< dims of axes 0..2 (1 when absent)
  std::size_t rank = 1;
  std::vector<std::size_t> dims;
  const std::int32_t* parent = nullptr;
  std::vector<std::size_t> parentDims;
  std::vector<std::size_t> parentStride;
  std::vector<std::size_t> parentShift; ///< parent index = (i + shift) / 2, clamped
  std::uint64_t parentMean4 = 1;        ///< 4 x mean |parent value| (at least 1)
};

/// The LOCO-I median predictor on the plane of axes 0/1 at flat index i (x, y within the band).
inline std::int64_t med2d(const std::int32_t* v, std::size_t i, std::size_t x, std::size_t y, std::size_t s1) {
  if (x > 0 && y > 0) {
    const std::int64_t w = v[i - 1], n = v[i - s1], nw = v[i - s1 - 1];
    const std::int64_t lo = std::min(w, n), hi = std::max(w, n);
    return nw >= hi ? lo : nw <= lo ? hi : w + n - nw;
  }
  if (x > 0) return v[i - 1];
  if (y > 0) return v[i - s1];
  return 0;
}

/// Codes one band. \p v holds the band's values (encoder: input; decoder: output, zeroed);
/// \p ctx the values whose magnitudes/signs form the contexts (v itself, or the residuals of the
/// predictive coarse channel). Returns false on a decoding failure (io.fail called).
template <class Io>
bool codeBand(Io& io, BandModels& m, std::int32_t* v, std::int32_t* ctx, const BandView& b, bool predictive) {
  const std::size_t d0 = b.d[0];
  const std::size_t s1 = d0, s2 = d0 * b.d[1];
  const std::size_t rows = b.count / d0;
  const bool hasParent = b.parent != nullptr;
  const bool runs = !predictive;
  const int maxExponent = predictive ? kResidualMaxExponent : kDetailMaxExponent;
  std::vector<std::size_t> idx(b.rank, 0); // multi-index of the row start (idx[0] = 0)
  const std::size_t pd0 = hasParent ? b.parentDims[0] : 1;
  const std::size_t ps0 = hasParent ? b.parentShift[0] : 0;

  auto codeOne = [&](std::size_t i, std::size_t x, std::size_t y, std::size_t z, const std::int32_t* prow,
                     bool knownNonzero) -> bool {
    // Neighbourhood activity from causal neighbours of the same band.
    std::uint64_t n = 0;
    if (x > 0) n += 2 * magnitude(ctx[i - 1]);
    if (x > 1) n += magnitude(ctx[i - 2]);
    if (y > 0) {
      n += 2 * magnitude(ctx[i - s1]);
      if (x > 0) n += magnitude(ctx[i - s1 - 1]);
      if (x + 1 < d0) n += magnitude(ctx[i - s1 + 1]);
      if (y > 1) n += magnitude(ctx[i - 2 * s1]);
    }
    if (z > 0) n += 2 * magnitude(ctx[i - s2]);
    const std::uint64_t p = hasParent ? magnitude(prow[std::min((x + ps0) / 2, pd0 - 1)]) : 0;
    const unsigned sctx = 3 * (x > 0 ? signClass(ctx[i - 1]) : 0u) + (y > 0 ? signClass(ctx[i - s1]) : 0u);

    std::int64_t pred = 0;
    if (predictive) {
      pred = med2d(v, i, x, y, s1);
      if (z > 0) {
        const std::int64_t u = v[i - s2];
        std::int64_t lo = u, hi = u;
        if (x > 0) lo = std::min<std::int64_t>(lo, v[i - 1]), hi = std::max<std::int64_t>(hi, v[i - 1]);
        if (y > 0) lo = std::min<std::int64_t>(lo, v[i - s1]), hi = std::max<std::int64_t>(hi, v[i - s1]);
        pred = std::clamp(pred + u - med2d(v, i - s2, x, y, s1), lo, hi);
      }
    }
    const std::int64_t symbol = Io::kDecode ? 0 : std::int64_t(v[i]) - pred;
    std::int64_t decoded = 0;
    bool nonzero = knownNonzero;
    if (!nonzero)
      nonzero = io.bit(n == 0 ? m.zeroQuiet[std::size_t(parentClass(hasParent, p, b.parentMean4))]
                              : m.zero[std::size_t(zeroClass(n))],
                       symbol != 0 ? 1u : 0u);
    if (nonzero) decoded = codeNonzero(io, m, magClass(n), sctx, symbol, maxExponent);
    if constexpr (Io::kDecode) {
      const std::int64_t value = pred + decoded;
      if (value > kMaxMagnitude || value < -std::int64_t(kMaxMagnitude)) {
        io.fail("coded value outside (-2^31, 2^31)");
        return false;
      }
      v[i] = std::int32_t(value);
    }
    if (predictive) ctx[i] = std::int32_t(std::clamp<std::int64_t>(decoded, -kMaxMagnitude, kMaxMagnitude));
    return true;
  };

  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t base = r * d0;
    const std::size_t y = b.rank > 1 ? idx[1] : 0;
    const std::size_t z = b.rank > 2 ? idx[2] : 0;
    const std::int32_t* prow = nullptr;
    if (hasParent) {
      std::size_t off = 0;
      for (std::size_t a = 1; a < b.rank; ++a) off += std::min((idx[a] + b.parentShift[a]) / 2, b.parentDims[a] - 1) * b.parentStride[a];
      prow = b.parent + off;
    }
    unsigned leftZero = 0;
    std::size_t x = 0;
    while (x < d0) {
      const std::size_t i = base + x;
      if (runs && x % kRun == 0) {
        const std::size_t x1 = std::min(x + kRun, d0);
        bool quiet = x == 0 || v[i - 1] == 0;
        if (quiet && y > 0)
          for (std::size_t k = (x > 0 ? x - 1 : 0), e = std::min(x1 + 1, d0); k < e && quiet; ++k) quiet = v[base - s1 + k] == 0;
        if (quiet && z > 0)
          for (std::size_t k = x; k < x1 && quiet; ++k) quiet = v[base - s2 + k] == 0;
        if (quiet) {
          std::size_t first = x1;
          if (!Io::kDecode)
            for (std::size_t k = x; k < x1; ++k)
              if (v[base + k] != 0) {
                first = k;
                break;
              }
          const unsigned any = io.bit(m.run[leftZero + 2 * (hasParent ? 1u : 0u)], first < x1 ? 1u : 0u);
          if (!any) {
            leftZero = 1;
            x = x1;
            continue;
          }
          leftZero = 0;
          const std::size_t pos = io.tree(m.runPosition[hasParent ? 1 : 0], std::uint32_t(first - x));
          if (pos >= x1 - x) {
            io.fail("run position past the end of its block");
            return false;
          }
          x += pos;
          if (!codeOne(base + x, x, y, z, prow, true)) return false;
          ++x;
          while (x < x1) {
            if (!codeOne(base + x, x, y, z, prow, false)) return false;
            ++x;
          }
          continue;
        }
        leftZero = 0;
      }
      if (!codeOne(i, x, y, z, prow, false)) return false;
      ++x;
    }
    if (io.broken()) return false;
    for (std::size_t a = 1; a < b.rank; ++a) {
      if (++idx[a] < b.dims[a]) break;
      idx[a] = 0;
    }
  }
  return true;
}

/// Number of values of \p dims, or SIZE_MAX when the product exceeds kMaxCoefficientCount.
std::size_t bandCount(const std::vector<std::size_t>& dims) {
  std::size_t n = 1;
  for (const std::size_t d : dims) {
    if (d == 0) return 0;
    if (d > kMaxCoefficientCount || n > kMaxCoefficientCount / d) return std::numeric_limits<std::size_t>::max();
    n *= d;
  }
  return n;
}

std::size_t totalCount(std::span<const BandShape> bands) {
  std::size_t total = 0;
  for (const auto& b : bands) {
    const std::size_t n = bandCount(b.dims);
    if (n > kMaxCoefficientCount || total + n > kMaxCoefficientCount) return std::numeric_limits<std::size_t>::max();
    total += n;
  }
  return total;
}

/// Band views of the channel with their parents (see the header for the parent rule).
std::vector<BandView> makeViews(std::span<const BandShape> bands, std::span<const std::int32_t> parentValues,
                                std::span<const BandShape> parentBands) {
  std::vector<std::size_t> parentBegin;
  std::size_t off = 0;
  for (const auto& pb : parentBands) {
    parentBegin.push_back(off);
    off += bandCount(pb.dims);
  }
  std::vector<BandView> views(bands.size());
  for (std::size_t k = 0; k < bands.size(); ++k) {
    BandView& w = views[k];
    w.dims = bands[k].dims.empty() ? std::vector<std::size_t>{1} : bands[k].dims;
    w.rank = w.dims.size();
    w.count = bandCount(w.dims);
    for (std::size_t a = 0; a < std::min<std::size_t>(3, w.rank); ++a) w.d[a] = w.dims[a];
    std::size_t pk = parentBands.size();
    if (parentBands.size() == bands.size()) pk = k;
    else if (parentBands.size() == 1) pk = 0;
    if (pk < parentBands.size()) {
      std::vector<std::size_t> pd = parentBands[pk].dims.empty() ? std::vector<std::size_t>{1} : parentBands[pk].dims;
      const std::size_t pn = bandCount(pd);
      if (pd.size() == w.rank && pn > 0 && pn != std::numeric_limits<std::size_t>::max() &&
          parentBegin[pk] + pn <= parentValues.size()) {
        w.parent = parentValues.data() + parentBegin[pk];
        w.parentDims = pd;
        w.parentStride.assign(w.rank, 1);
        for (std::size_t a = 1; a < w.rank; ++a) w.parentStride[a] = w.parentStride[a - 1] * pd[a - 1];
        std::uint64_t sum = 0;
        for (std::size_t t = 0; t < pn; ++t) sum += magnitude(w.parent[t]);
        w.parentMean4 = std::max<std::uint64_t>(1, 4 * sum / pn);
        w.parentShift.assign(w.rank, 0);
        for (std::size_t a = 0; a < w.rank; ++a) {
          const auto excess = std::int64_t(2 * pd[a]) - std::int64_t(w.dims[a]);
          if (excess > 0 && excess <= 8) w.parentShift[a] = std::size_t(excess + 1) / 2;
        }
      }
    }
  }
  return views;
}

template <class Io>
bool codeChannel(Io& io, std::int32_t* values, std::span<const BandView> views, bool predictive) {
  auto models = std::make_unique<BandModels>();
  std::vector<std::int32_t> residuals;
  std::size_t offset = 0;
  for (const BandView& view : views) {
    if (view.count == 0) continue;
    *models = BandModels{};
    std::int32_t* v = values + offset;
    offset += view.count;
    unsigned allZero = 0;
    if (!Io::kDecode) allZero = std::all_of(v, v + view.count, [](std::int32_t x) { return x == 0; }) ? 1u : 0u;
    if (io.bit(models->bandZero, allZero)) continue;
    std::int32_t* ctx = v;
    if (predictive) {
      residuals.assign(view.count, 0);
      ctx = residuals.data();
    }
    if (!codeBand(io, *models, v, ctx, view, predictive)) return false;
  }
  return true;
}

} // namespace

std::vector<std::uint8_t> encodeChannelContext(std::span<const std::int32_t> values, std::span<const BandShape> bands,
                                               std::span<const std::int32_t> parentValues,
                                               std::span<const BandShape> parentBands) {
  if (totalCount(bands) != values.size())
    throw InvalidArgument("context coder: " + std::to_string(values.size()) + " values do not match the band shapes");
  if (totalCount(parentBands) != parentValues.size())
    throw InvalidArgument("context coder: parent values do not match the parent band shapes");
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i] == std::numeric_limits<std::int32_t>::min())
      throw InvalidArgument("context coder: value " + std::to_string(i) + " is -2^31; |v| must be < 2^31");
  const auto views = makeViews(bands, parentValues, parentBands);
  std::vector<std::int32_t> work(values.begin(), values.end());
  EncoderIo io;
  codeChannel(io, work.data(), views, parentBands.empty());
  return io.coder.finish();
}

Status decodeChannelContext(std::span<const std::uint8_t> segment, std::span<const BandShape> bands,
                            std::span<const std::int32_t> parentValues, std::span<const BandShape> parentBands,
                            std::vector<std::int32_t>& out) {
  out.clear();
  const std::size_t count = totalCount(bands);
  if (count > kMaxCoefficientCount)
    return Status::failure("context coder: band shapes describe more than 2^30 values", 0);
  if (totalCount(parentBands) != parentValues.size())
    return Status::failure("context coder: parent values do not match the parent band shapes", 0);
  const auto views = makeViews(bands, parentValues, parentBands);
  std::vector<std::int32_t> values(count, 0);
  DecoderIo io(segment);
  if (io.coder.corrupt()) return Status::failure("context coder: segment does not start a range code", 0);
  const bool ok = codeChannel(io, values.data(), views, parentBands.empty());
  if (io.coder.overrun()) return Status::failure("context coder: segment ends early", segment.size());
  if (!ok) return Status::failure(std::string("context coder: ") + io.error, io.errorOffset);
  if (io.coder.byteOffset() != segment.size())
    return Status::failure("context coder: bytes after the end of the code", io.coder.byteOffset());
  if (!io.coder.finishedCleanly())
    return Status::failure("context coder: the code does not end as a valid segment does", io.coder.byteOffset());
  out = std::move(values);
  return Status::success();
}

} // namespace splinewave::codec
