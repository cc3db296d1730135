// SPDX-License-Identifier: AGPL-3.0-or-later
// The compression pipeline of Fig. 6 (paper §3.1–3.3): normalise, transform, oracles, Fig. 7
// ordering, eq. (8) quantisation, §3.2 entropy coding, §3.3 constraints, .swv assembly, and the
// searches that meet a target PSNR or rate.
#include "splinewave/compress/compressor.hpp"

#include "splinewave/codec/coefficient_coder.hpp"
#include "splinewave/codec/channel_coding.hpp"
#include "splinewave/codec/crc32.hpp"
#include "splinewave/codec/quantizer.hpp"
#include "splinewave/compress/embedded_truncation.hpp"
#include "splinewave/compress/unsampled_coefficients.hpp"
#include "splinewave/error.hpp"
#include "splinewave/grid/compact_samples.hpp"
#include "splinewave/grid/fill_no_data.hpp"
#include "splinewave/oracle/greedy_oracle.hpp"
#include "splinewave/stream/grid_metadata.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/stream/swv_format.hpp"
#include "splinewave/util/allocator_tuning.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <utility>

namespace splinewave::compress {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

/// Everything that does not depend on the rejection count or the quantisation bits.
struct Prepared {
  std::vector<std::size_t> activeDims;
  wavelet::TransformPlan plan;
  std::unique_ptr<wavelet::ChannelLayout> layout;
  /// Fig. 7 coefficients (normalised units); quantizeWith() zeroes a rejection prefix in place
  /// and restores it (no copy of the vector per candidate).
  mutable std::vector<double> flat;
  /// Instead of flat / pyramid when every coefficient is kept and nothing else reads them: the
  /// transform in one Mallat array, quantised from there.
  std::optional<wavelet::MallatPyramid> mallat;
  std::vector<double> weights;  ///< per band
  std::vector<std::uint32_t> bandOf;
  oracle::RejectionOrder order;
  wavelet::Pyramid pyramid;     ///< the transform (constraint values come from its finest field)
};

std::vector<std::uint8_t> compressMask(const std::vector<std::uint8_t>& mask) {
  if (mask.empty()) return {};
  std::vector<std::uint8_t> bits((mask.size() + 7) / 8, 0);
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) bits[i / 8] |= std::uint8_t(1u << (i % 8));
  uLongf len = compressBound(uLong(bits.size()));
  std::vector<std::uint8_t> out(len);
  if (compress2(out.data(), &len, bits.data(), uLong(bits.size()), 9) != Z_OK) throw Error("zlib failed on the no-data mask");
  out.resize(len);
  return out;
}

/// The quantised channels for a rejection prefix and a bit count.
codec::QuantizedChannels quantizeWith(const Prepared& p, std::size_t rejections, int bits, double rangeScale = 1.0) {
  if (p.mallat) return codec::quantize(*p.mallat, *p.layout, p.weights, bits, rangeScale); // every coefficient kept
  std::vector<double> saved(rejections);
  for (std::size_t t = 0; t < rejections; ++t) saved[t] = std::exchange(p.flat[p.order.flat[t]], 0.0);
  codec::QuantizedChannels q = codec::quantize(p.flat, *p.layout, p.weights, bits, rangeScale);
  for (std::size_t t = 0; t < rejections; ++t) p.flat[p.order.flat[t]] = saved[t];
  return q;
}

/// Bit-plane streams meet rate and PSNR targets by truncating one embedded coding (no oracle,
/// no count search): embedded_truncation.hpp.
bool embeddedTarget(const CompressSettings& s) {
  return s.coder == stream::Coder::Bitplane && (s.target == TargetKind::Bpp || s.target == TargetKind::Psnr);
}
/// Whether the oracle's order decides the kept coefficients (a target, and not a bit-plane cut).
bool oracleChooses(const CompressSettings& s) { return s.target != TargetKind::All && !embeddedTarget(s); }
/// Quantisation bits of an embedded coding: fine enough that truncation, not the step, decides.
constexpr int kEmbeddedBits = 24;

/// The error sums of compareGrids(), fed sample by sample in linear order.
struct ErrorSum {
  double sum = 0, maxAbs = 0;
  std::size_t n = 0;
  /// Adds decoded samples [first, first + decoded.size()) against \p original (valid ones only),
  /// each decoded value passed through \p written.
  template <class Written>
  void add(const grid::CompactSamples& original, const std::vector<std::uint8_t>& noData, std::size_t first,
           std::span<const double> decoded, Written written) {
    original.visit([&](auto values) {
      for (std::size_t k = 0; k < decoded.size(); ++k) {
        const std::size_t i = first + k;
        if (!noData.empty() && noData[i]) continue;
        const double e = written(decoded[k]) - double(values[i]);
        sum += e * e;
        maxAbs = std::max(maxAbs, std::abs(e));
        ++n;
      }
    });
  }
  ErrorStats stats(double range) const {
    ErrorStats s;
    s.range = range;
    s.maxAbsError = maxAbs;
    s.rmse = n ? std::sqrt(sum / double(n)) : 0.0;
    s.psnrDb = s.rmse > 0 ? 20.0 * std::log10((s.range > 0 ? s.range : 1.0) / s.rmse) : std::numeric_limits<double>::infinity();
    return s;
  }
};

/// compareGrids' loop with each decoded value passed through \p written.
template <class Written>
ErrorStats compare(const grid::Grid& original, const grid::Grid& decoded, Written written) {
  const auto [lo, hi] = original.valueRange();
  ErrorSum e;
  e.add(grid::CompactSamples(original.values), original.noData, 0, decoded.values, written);
  return e.stats(hi - lo);
}

} // namespace

ErrorStats compareGrids(const grid::Grid& original, const grid::Grid& decoded) {
  return compare(original, decoded, [](double v) { return v; });
}

ErrorStats compareWritten(const grid::Grid& original, const grid::Grid& decoded) {
  return compare(original, decoded, [&original](double v) { return original.outputValue(v); });
}

namespace {

/// Normalisation (§3.2), wavelet transform (§2.1) with \p levels (−1: default) and the oracle
/// (§2.2–2.3) of \p work (no-data already filled) — everything that does not depend on the
/// rejection count or the quantisation bits.
Prepared prepare(const grid::CompactSamples& work, const std::vector<std::size_t>& activeDims, double lo, double range,
                 const CompressSettings& settings, int levels, std::map<std::string, double>& timings) {
  Prepared p;
  p.activeDims = activeDims;
  auto t = Clock::now();
  p.plan = wavelet::planTransform(p.activeDims, settings.order, levels);
  // Normalised samples written straight into the transform's one array.
  wavelet::MallatPyramid mallat = wavelet::forwardTransformInPlace(p.plan, [&](std::span<double> out) {
    work.visit([&](auto values) {
      for (std::size_t i = 0; i < out.size(); ++i) out[i] = (double(values[i]) - lo) / range;
    });
    timings["normalize"] += msSince(t);
    t = Clock::now();
  });
  p.layout = std::make_unique<wavelet::ChannelLayout>(p.plan.layout);
  // Coefficients no sample sees change no decoded value: zero them before the oracle.
  zeroUnsampledCoefficients(mallat, p.plan);
  p.weights = codec::bandWeights(p.plan.layout);
  if (settings.target == TargetKind::All && settings.constraints.empty()) {
    // Quantised straight from the Mallat array: no Fig. 7 copy, no pyramid, no band index.
    p.mallat = std::move(mallat);
    timings["transform"] += msSince(t);
    return p;
  }
  p.flat = wavelet::flattenMallat(mallat);
  mallat = {};
  p.pyramid = p.layout->unflatten(p.flat);
  p.bandOf = codec::bandOfCoefficient(*p.layout);
  timings["transform"] += msSince(t);

  t = Clock::now();
  std::unique_ptr<oracle::Weights> local;
  if (!settings.regions.empty())
    local = std::make_unique<oracle::Weights>(p.plan.layout, p.plan.finestIntervals(), settings.regions);
  // Every coefficient kept, or an embedded coder cut by rate: no rejection order.
  const bool needOrder = oracleChooses(settings);
  if (!needOrder) return p;
  if (settings.oracle == OracleMethod::None) p.order = oracle::noneOrder(p.pyramid, local.get());
  else if (settings.oracle == OracleMethod::Greedy) p.order = oracle::greedyOrder(p.pyramid, local.get());
  else p.order = oracle::magnitudeOrder(p.pyramid, local.get());
  timings["oracle"] += msSince(t);
  return p;
}

/// The rejection count and quantiser chosen for a target, and what they give.
struct Choice {
  std::size_t rejections = 0;
  int bits = 12;
  double rangeScale = 1.0;
  double psnrDb = -std::numeric_limits<double>::infinity(); ///< measured (rate targets only)
  double payload = 0;                                         ///< channel bytes (rate and PSNR targets)
  std::optional<codec::EncodedChannels> encoded;              ///< embedded targets: the cut channels
};

/// Smallest x in [lo, hi] (integers) with fits(x), for a payload that decreases with x: false
/// position on the payload, falling back to bisection when one end stalls; stops once the
/// fitting end's payload is within 0.5 % of \p target. \p payloadAt(lo) must exceed target and
/// payloadAt(hi) must not.
std::size_t smallestFitting(std::size_t lo, double pLo, std::size_t hi, double pHi, double target,
                            const std::function<double(std::size_t)>& payloadAt) {
  bool bisect = false;
  int lastSide = 0; // +1: the fitting end moved last, −1: the other end, 0: after a bisection
  while (hi - lo > 1 && pHi < 0.995 * target) {
    std::size_t mid;
    if (bisect || !(pLo > pHi)) {
      mid = lo + (hi - lo) / 2;
      lastSide = 0;
    } else {
      const double f = (pLo - target) / (pLo - pHi);
      mid = lo + std::clamp<std::size_t>(std::size_t(std::llround(f * double(hi - lo))), 1, hi - lo - 1);
    }
    const double pm = payloadAt(mid);
    const int side = pm <= target ? 1 : -1;
    bisect = side == lastSide; // the same end moved twice in a row: bisect next
    lastSide = side;
    if (side > 0) hi = mid, pHi = pm;
    else lo = mid, pLo = pm;
  }
  return hi;
}

/// One prepared transform and the data it came from: what every target's search measures.
struct Search {
  const Prepared& p;
  const CompressSettings& settings;
  const grid::Grid& input;               ///< the original's dims and metadata (its values may be gone)
  const grid::CompactSamples& original;  ///< the original samples (PSNR is measured against them)
  double lo = 0, range = 1;              ///< the normalisation x' = (x − lo) / range
  double originalRange = 1;              ///< max − min of the valid original samples

  /// Encode, decode and compare on the samples — the PSNR the user will see.
  double measurePsnr(std::size_t rej, int b, double scale = 1.0) const {
    codec::QuantizedChannels q = quantizeWith(p, rej, b, scale);
    return psnrOfChannels(q.channels, b, q.coeffMin, q.coeffMax);
  }
  /// The PSNR of quantised channels after decoding to the source's type (what `decompress` writes).
  double psnrOfChannels(const std::vector<std::vector<std::int32_t>>& channels, int b, double coeffMin,
                        double coeffMax) const {
    std::vector<double> flat(p.layout->size());
    for (std::size_t c = 0; c < channels.size(); ++c)
      codec::dequantizeChannel(channels[c], c, *p.layout, p.weights, p.bandOf, b, coeffMin, coeffMax, flat);
    wavelet::Pyramid pyramid = p.layout->unflatten(flat);
    std::vector<double>().swap(flat);
    const grid::NdArray rec = wavelet::inverseTransform(pyramid, p.plan, p.plan.layout.levels);
    ErrorSum e;
    e.add(original, input.noData, 0, rec.data, [&](double v) { return input.outputValue(lo + range * v); });
    return e.stats(originalRange).psnrDb;
  }
  /// The channels' coded size for a rejection count, bits and range scale.
  double payloadOf(std::size_t rej, int b, double scale) const {
    return double(codec::payloadBytes(settings.coder, quantizeWith(p, rej, b, scale).channels, p.plan.layout));
  }
  int defaultBits() const { return settings.quantBits == 0 ? 12 : settings.quantBits; }
};

/// TargetKind::KeepFraction: the oracle's best kept fraction of the coefficients.
Choice chooseKeepFraction(const Search& s) {
  if (!(s.settings.targetValue > 0 && s.settings.targetValue <= 1))
    throw InvalidSetting("keep", "the kept fraction must be in (0, 1]");
  const std::size_t total = s.p.layout->size();
  Choice ch;
  ch.bits = s.defaultBits();
  ch.rejections = oracle::rejectionsForCount(s.p.order, std::size_t(std::llround(s.settings.targetValue * double(total))), total);
  return ch;
}

/// TargetKind::Count: the oracle's best kept count.
Choice chooseCount(const Search& s) {
  if (!(s.settings.targetValue >= 1)) throw InvalidSetting("count", "the kept count must be ≥ 1");
  Choice ch;
  ch.bits = s.defaultBits();
  ch.rejections = oracle::rejectionsForCount(s.p.order, std::size_t(s.settings.targetValue), s.p.layout->size());
  return ch;
}

/// TargetKind::L2Error: as many rejections as the L2 bound allows (eq. 6–7 bookkeeping).
Choice chooseL2Error(const Search& s) {
  if (!(s.settings.targetValue >= 0)) throw InvalidSetting("l2_error", "the L2 error bound must be ≥ 0");
  const double e = s.settings.targetValue / s.range;
  Choice ch;
  ch.bits = s.defaultBits();
  ch.rejections = oracle::rejectionsForError(s.p.order, e * e);
  return ch;
}

/// TargetKind::Psnr: bits from the quantisation noise, the count by bisection on the measured
/// PSNR, then a continuous step widening while the target still holds.
Choice choosePsnr(const Search& s) {
  const Prepared& p = s.p;
  const CompressSettings& settings = s.settings;
  const std::size_t total = p.layout->size();
  auto measurePsnr = [&](std::size_t rej, int b, double scale = 1.0) { return s.measurePsnr(rej, b, scale); };
  Choice ch;
  ch.bits = s.defaultBits();
  const double target = settings.targetValue;
  if (!(target > 0 && target < 400)) throw InvalidSetting("psnr", "the target PSNR must be in (0, 400) dB");
  int bits = ch.bits;
  // Bits: quantisation noise alone ~10 dB under the target (MSE ≈ N Δ² / 12 in weighted units).
  if (settings.quantBits == 0) {
    const double mse = std::pow(10.0, -target / 10.0);
    codec::QuantizedChannels probe = quantizeWith(p, 0, 16);
    const double s = std::max(std::abs(probe.coeffMin), std::abs(probe.coeffMax));
    const double need = s * std::sqrt(10.0 * double(total) / (12.0 * mse));
    bits = std::clamp(int(std::ceil(std::log2(std::max(need, 1.0)))) + 1, 4, 31);
  }
  // Increase bits until keeping everything reaches the target, then bisect the count.
  while (measurePsnr(0, bits) < target && bits < 31) ++bits;
  std::size_t good = 0, bad = p.order.size() + 1; // PSNR(good) ≥ target
  std::size_t guess = oracle::rejectionsForPsnr(p.order, target + 0.05);
  if (guess > 0 && measurePsnr(guess, bits) >= target) good = guess;
  else bad = std::max<std::size_t>(guess, 1);
  while (bad - good > 1) {
    const std::size_t mid = good + (bad - good) / 2;
    if (measurePsnr(mid, bits) >= target) good = mid;
    else bad = mid;
  }
  // Fine control: widen the quantiser range (a continuous step) while the target still holds.
  double okScale = 1.0, failScale = 64.0;
  for (int it = 0; it < 16; ++it) {
    const double mid = std::sqrt(okScale * failScale);
    if (measurePsnr(good, bits, mid) >= target) okScale = mid;
    else failScale = mid;
  }
  ch.bits = bits;
  ch.rejections = good;
  ch.rangeScale = okScale;
  ch.payload = s.payloadOf(good, bits, okScale);
  return ch;
}

/// The bytes of everything but the channel payloads (header, index, mask, constraints): they do
/// not depend on the count or the bits.
double fixedSectionBytes(const Prepared& p, const grid::Grid& input, const std::vector<std::uint64_t>& fieldDims,
                         std::size_t maskBytes, const std::vector<constraint::Polyline>& constraints,
                         stream::Coder coder = stream::Coder::Paper, const codec::EncodedChannels* cut = nullptr) {
  double overhead = double(maskBytes);
  const std::vector<std::uint8_t> constraintBytes =
      constraints.empty() ? std::vector<std::uint8_t>{} : constraint::encodeConstraints(constraints, fieldDims);
  stream::StreamHeader draft;
  draft.originalDims = fieldDims;
  draft.coarseIntervals.assign(p.plan.layout.coarseIntervals.begin(), p.plan.layout.coarseIntervals.end());
  draft.bandWeights = p.weights;
  draft.spacing.assign(input.dims.size(), 1.0);
  draft.origin.assign(input.dims.size(), 0.0);
  draft.metadataJson = stream::metadataToJson(input);
  draft.huffmanTable.assign(codec::kTableBytes, 0);
  draft.channels.resize(p.layout->channelCount());
  // Version 2 codes section lengths as varints: the draft carries the real ones.
  draft.coder = coder;
  draft.mask.length = maskBytes;
  draft.constraints.length = constraintBytes.size();
  if (cut) {
    draft.passes = cut->passes;
    for (std::size_t c = 0; c < cut->segments.size() && c < draft.channels.size(); ++c)
      draft.channels[c].length = cut->segments[c].size();
  }
  overhead += double(stream::serializeHeader(draft).size());
  overhead += double(constraintBytes.size());
  return overhead;
}

/// TargetKind::Bpp: the best measured PSNR among the counts and steps whose stream fills
/// \p fixedBytes + payload ≤ the budget from below within 2 %, over a walk of bit widths.
Choice chooseRate(const Search& s, double fixedBytes) {
  const Prepared& p = s.p;
  const CompressSettings& settings = s.settings;
  const std::size_t samplesCount = s.input.size();
  auto measurePsnr = [&](std::size_t rej, int b, double scale = 1.0) { return s.measurePsnr(rej, b, scale); };
  auto payloadOf = [&](std::size_t rej, int b, double scale) { return s.payloadOf(rej, b, scale); };
  Choice ch;
  ch.bits = s.defaultBits();
  if (!(settings.targetValue > 0)) throw InvalidSetting("bpp", "the bits per value must be > 0");
  const double budget = settings.targetValue * double(samplesCount) / 8.0;
  // Everything but the channel payloads has a size independent of the count and the bits.
  const double overhead = fixedBytes;
  const double target = budget - overhead;
  if (target <= 0)
    throw InvalidSetting("bpp", "the header and fixed sections alone take " + std::to_string(std::llround(overhead)) +
                          " bytes (" + std::to_string(8.0 * overhead / double(samplesCount)) +
                          " bits per value) for " + std::to_string(samplesCount) + " samples; the budget is " +
                          std::to_string(std::llround(budget)) + " bytes");
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  // "Met from below within 2 %": a choice fills the budget when its payload is ≥ 98 % of it
  // (the header is exact). The best filling choice wins; an under-filling one only when no
  // bit width can fill the budget.
  const double filled = target - 0.02 * budget;
  Choice underfill;
  underfill.psnrDb = kNone;
  auto consider = [&](std::size_t rej, int b, double scale, double payload) {
    const double psnr = measurePsnr(rej, b, scale);
    Choice& slot = payload >= filled ? ch : underfill;
    if (psnr > slot.psnrDb) slot.psnrDb = psnr, slot.bits = b, slot.rejections = rej, slot.rangeScale = scale, slot.payload = payload;
    return payload >= filled ? psnr : kNone;
  };
  struct AtBits {
    double psnr = -std::numeric_limits<double>::infinity(); ///< best budget-filling PSNR
    bool under = false; ///< keeping everything at this step stays below the budget
  };
  std::map<int, AtBits> tried;
  // The best budget-filling PSNR at b bits.
  auto atBits = [&](int b) {
    if (auto it = tried.find(b); it != tried.end()) return it->second;
    AtBits r;
    // (a) The oracle decides: the largest kept set (fewest rejections) whose payload fits,
    // at the step of b bits and at a step between b and b − 1 bits.
    const std::size_t n = p.order.size();
    for (double scale : {1.0, std::sqrt(2.0)}) {
      if (target <= 0) continue;
      const double pAll = payloadOf(n, b, scale);
      if (pAll > target) continue;
      const double pNone = payloadOf(0, b, scale);
      std::size_t rej = 0;
      double pay = pNone;
      if (pNone > target) {
        rej = smallestFitting(0, pNone, n, pAll, target, [&](std::size_t x) { return payloadOf(x, b, scale); });
        pay = payloadOf(rej, b, scale);
      }
      r.psnr = std::max(r.psnr, consider(rej, b, scale, pay));
    }
    // (b) Quantisation decides: keep all, widen the step continuously (a dead-zone
    // quantiser) between b and b − 1 bits (scale 1 … 2 on a 1/1024 grid of log2).
    const double p1 = payloadOf(0, b, 1.0);
    if (target > 0 && p1 <= target) {
      r.psnr = std::max(r.psnr, consider(0, b, 1.0, p1));
      r.under = p1 < filled;
    } else if (target > 0) {
      const double p2 = payloadOf(0, b, 2.0);
      if (p2 <= target) {
        auto scaleOf = [](std::size_t i) { return std::pow(2.0, double(i) / 1024.0); };
        const std::size_t i = smallestFitting(0, p1, 1024, p2, target, [&](std::size_t k) { return payloadOf(0, b, scaleOf(k)); });
        r.psnr = std::max(r.psnr, consider(0, b, scaleOf(i), payloadOf(0, b, scaleOf(i))));
      }
    }
    tried[b] = r;
    return r;
  };
  if (settings.quantBits != 0) {
    atBits(settings.quantBits);
  } else {
    // PSNR against bits (each at its best count for the rate) has one broad peak with small
    // wiggles: start from an estimate, climb while the budget cannot be filled, descend while
    // nothing fits, then walk both ways from the best width until two widths in a row are
    // worse — a handful of widths instead of all of them.
    const int lowest = 2, highest = 31;
    int b = std::clamp(int(std::lround(10.0 + 1.5 * std::log2(settings.targetValue))), lowest, highest);
    AtBits r = atBits(b);
    while (r.under && b < highest) r = atBits(++b);
    while (!r.under && r.psnr == kNone && b > lowest) r = atBits(--b);
    int best = b;
    for (int dir : {+1, -1}) {
      int misses = 0;
      for (int k = best + dir; k >= lowest && k <= highest && misses < 2; k += dir) {
        const AtBits x = atBits(k);
        if (x.psnr > tried[best].psnr) best = k, misses = 0;
        else ++misses;
        if ((dir > 0 && !x.under && x.psnr == kNone) || (dir < 0 && x.under)) break;
      }
    }
  }
  if (ch.psnrDb == kNone) ch = underfill;
  if (!(ch.psnrDb > -std::numeric_limits<double>::infinity()))
    throw InvalidSetting("bpp", "the rate is too low for even the coarsest channel (" + std::to_string(std::llround(target)) +
                          " bytes left for the channels after " + std::to_string(std::llround(overhead)) +
                          " bytes of header and sections, at 2 bits of quantisation)");
  return ch;
}

/// An embedded (bit-plane) coding of the prepared transform: every coefficient kept,
/// quantised finely, coded lazily in the global pass order.
struct Embedded {
  int bits = kEmbeddedBits;
  codec::QuantizedChannels q;
  std::unique_ptr<EmbeddedChannels> coding;
  Embedded(const Search& s) {
    bits = s.settings.quantBits != 0 ? s.settings.quantBits : kEmbeddedBits;
    q = quantizeWith(s.p, 0, bits);
    coding = std::make_unique<EmbeddedChannels>(q.channels, s.p.plan.layout);
  }
  /// The decoded PSNR of the cut at \p budget bytes.
  double psnrAt(const Search& s, std::uint64_t budget) const {
    const codec::EncodedChannels cut = coding->cut(budget);
    std::vector<std::vector<std::int32_t>> decoded(cut.segments.size());
    std::vector<std::int32_t> none;
    for (std::size_t c = 0; c < cut.segments.size(); ++c) {
      const codec::Status st = codec::decodeChannel(stream::Coder::Bitplane, codec::HuffmanTable{}, cut.segments[c], c,
                                                    s.p.plan.layout, none, decoded[c], &cut.passes[c]);
      if (!st.ok) throw Error("bit-plane channel " + std::to_string(c) + " does not decode: " + st.message);
    }
    return s.psnrOfChannels(decoded, bits, q.coeffMin, q.coeffMax);
  }
  /// Choice with the cut at \p budget.
  Choice choice(std::uint64_t budget) const {
    Choice ch;
    ch.bits = bits;
    ch.encoded = coding->cut(budget);
    ch.payload = double(budget);
    return ch;
  }
};

/// TargetKind::Bpp with the bit-plane coder: the cut whose whole stream (header and pass table
/// included) fills the budget.
Choice chooseEmbeddedRate(const Search& s, const std::function<double(const codec::EncodedChannels*)>& fixedBytes) {
  if (!(s.settings.targetValue > 0)) throw InvalidSetting("bpp", "the bits per value must be > 0");
  const double budget = s.settings.targetValue * double(s.input.size()) / 8.0;
  const double overhead = fixedBytes(nullptr);
  if (budget - overhead <= 0)
    throw InvalidSetting("bpp", "the header and fixed sections alone take " + std::to_string(std::llround(overhead)) +
                                    " bytes; the budget is " + std::to_string(std::llround(budget)) + " bytes");
  Embedded e(s);
  e.coding->codeUntil(std::uint64_t(budget), -1.0);
  std::uint64_t payload = std::min<std::uint64_t>(std::uint64_t(budget - overhead), e.coding->codedBytes());
  // The pass table grows with the passes kept: shrink the cut until the whole stream fits.
  for (int it = 0; it < 8; ++it) {
    const codec::EncodedChannels cut = e.coding->cut(payload);
    const double total = fixedBytes(&cut) + double(payload);
    if (total <= budget || payload == 0) break;
    payload -= std::min<std::uint64_t>(payload, std::uint64_t(std::ceil(total - budget)));
  }
  Choice ch = e.choice(payload);
  ch.psnrDb = e.psnrAt(s, payload);
  return ch;
}

/// TargetKind::Psnr with the bit-plane coder: the smallest cut whose decoded PSNR (in the
/// source's type) reaches the target, from the passes' distortion account and a few decodes.
/// \p cap: the payload of a choice already made (another level count); a cut that needs more
/// cannot win, so one decode at the cap decides: below the target there, the result is a Choice
/// with an infinite payload; otherwise the search goes on below the cap.
Choice chooseEmbeddedPsnr(const Search& s, std::optional<std::uint64_t> cap = std::nullopt) {
  const double target = s.settings.targetValue;
  if (!(target > 0 && target < 400)) throw InvalidSetting("psnr", "the target PSNR must be in (0, 400) dB");
  Embedded e(s);
  // Weighted integer units: an integer step costs step² of (normalised) squared L2 error.
  const double sMax = std::max(std::abs(e.q.coeffMin), std::abs(e.q.coeffMax));
  const double step = sMax > 0 ? sMax / std::ldexp(1.0, e.bits - 1) : 1.0;
  const double mseTarget = std::pow(10.0, -target / 10.0);
  const double dTarget = mseTarget / (step * step);
  std::map<std::uint64_t, double> measured;
  auto psnr = [&](std::uint64_t b) {
    if (auto it = measured.find(b); it != measured.end()) return it->second;
    return measured[b] = e.psnrAt(s, b);
  };
  // Bracket [lo, hi]: psnr(lo) < target ≤ psnr(hi).
  std::uint64_t hi = 0;
  if (cap) {
    e.coding->codeUntil(*cap, -1.0);
    hi = std::min(*cap, e.coding->codedBytes());
    if (psnr(hi) < target) {
      Choice loses;
      loses.payload = std::numeric_limits<double>::infinity();
      return loses;
    }
  } else {
    double margin = 2.0; // code ~3 dB past the estimate (more, by 12 dB steps, if that falls short)
    e.coding->codeUntil(std::numeric_limits<std::uint64_t>::max(), dTarget / margin);
    hi = e.coding->codedBytes();
    while (psnr(hi) < target && margin < 1e6) {
      margin *= 16;
      e.coding->codeUntil(std::numeric_limits<std::uint64_t>::max(), dTarget / margin);
      if (e.coding->codedBytes() == hi) break; // every pass is coded
      hi = e.coding->codedBytes();
    }
    if (psnr(hi) < target) return e.choice(hi); // the finest coding falls short: keep it all
  }
  std::uint64_t guess = std::clamp<std::uint64_t>(e.coding->budgetFor(dTarget), 1, hi);
  std::uint64_t lo = 0;
  double pLo = -std::numeric_limits<double>::infinity(), pHi = psnr(hi);
  // The next budget: for the first two decodes the passes' distortion account corrected by the
  // decode (below); then, PSNR being close to linear in log rate, the secant of the last two
  // decodes (they approach the target from one side as often as not, where interpolating against
  // the far end of the bracket crawls), else the interpolation across the bracket; a bisection
  // when neither lands inside it, or when three steps have not halved it.
  // The budget where the line through (log b0, p0), (log b1, p1) reaches the target (+0.01 dB).
  auto logGuess = [&](std::uint64_t b0, double p0, std::uint64_t b1, double p1) -> std::uint64_t {
    if (!(p1 != p0) || b0 == 0 || b1 == 0) return 0;
    const double f = (target + 0.01 - p0) / (p1 - p0);
    return std::uint64_t(std::llround(std::exp(std::log(double(b0)) + f * (std::log(double(b1)) - std::log(double(b0))))));
  };
  std::uint64_t prevB = 0;
  double prevP = 0.0;
  std::uint64_t width = hi - lo;
  for (int it = 0; it < 24 && hi - lo > std::max<std::uint64_t>(4, hi / 2000); ++it) {
    if (pHi - target <= 0.02) break;
    const std::uint64_t b = std::clamp<std::uint64_t>(guess, lo + 1, hi - 1);
    const double pb = psnr(b);
    if (pb >= target) hi = b, pHi = pb;
    else lo = b, pLo = pb;
    // First choice: the passes' distortion account, corrected by what this decode measured
    // against it (the offset — rounding to the source type, the transform not being orthogonal —
    // changes slowly with the budget).
    // Near the target the account's steps (whole passes) make the offset jump: from the third
    // decode on, the secant.
    guess = 0;
    if (it < 2) {
      const double offset = pb + 10.0 * std::log10(std::max(e.coding->distortionAt(b), 1e-300) * step * step);
      guess = e.coding->budgetFor(std::pow(10.0, -(target + 0.01 - offset) / 10.0) / (step * step));
    }
    if (guess <= lo || guess >= hi) guess = prevB != 0 ? logGuess(prevB, prevP, b, pb) : 0;
    if (guess <= lo || guess >= hi) guess = std::isfinite(pLo) && lo > 0 ? logGuess(lo, pLo, hi, pHi) : 0;
    if (it % 3 == 2) {
      if (hi - lo > width / 2) guess = 0; // stalled
      width = hi - lo;
    }
    if (guess <= lo || guess >= hi) {
      guess = std::isfinite(pLo) && lo > 0
                  ? lo + (hi - lo) / 2
                  : std::max<std::uint64_t>(1, std::uint64_t(double(hi) * std::pow(10.0, -(pHi - target) / 20.0)));
    }
    prevB = b;
    prevP = pb;
  }
  return e.choice(hi);
}

} // namespace

namespace {

/// Checks the settings and the grid's samples; returns the axes with more than one sample.
std::vector<std::size_t> checkedActiveDims(const grid::Grid& input, const CompressSettings& settings) {
  if (input.values.size() != input.size() || input.size() == 0) throw InvalidArgument("compress: grid has no samples");
  if (settings.quantBits != 0 && (settings.quantBits < 2 || settings.quantBits > 31))
    throw InvalidSetting("bits", "quantisation bits must be 2…31, got " + std::to_string(settings.quantBits));
  std::vector<std::size_t> activeDims;
  for (auto d : input.dims)
    if (d > 1) activeDims.push_back(d);
  if (activeDims.empty()) throw InvalidArgument("compress: the grid has a single sample");
  return activeDims;
}

/// What compressGrid() knows once the samples are checked and the normalisation is fixed.
struct Samples {
  const grid::Grid& input;              ///< dims and metadata (values may be gone)
  const grid::CompactSamples& original; ///< the samples, as given
  const grid::CompactSamples& work;     ///< the samples transformed (no-data cells filled)
  std::vector<std::size_t> activeDims;
  double lo = 0, hi = 0, range = 1;     ///< over the valid samples; range = hi − lo, or 1
  double originalRange = 0;             ///< max − min of the valid original samples
  std::vector<std::uint8_t> mask;       ///< the compressed no-data section
};

/// The pipeline after normalisation: transform, search, quantise, code, assemble, verify.
std::vector<std::uint8_t> compressSamples(const Samples& in, const CompressSettings& requested, CompressReport* report,
                                          std::map<std::string, double>& timings, Clock::time_point tStart) {
  CompressSettings settings = requested;
  settings.coder = resolvedCoder(requested); // "auto" decided once, here
  const grid::Grid& input = in.input;
  const std::vector<std::size_t>& activeDims = in.activeDims;
  const double lo = in.lo, hi = in.hi, range = in.range;
  const std::vector<std::uint8_t>& mask = in.mask;
  auto t = Clock::now();
  std::vector<std::uint64_t> fieldDims(input.dims.begin(), input.dims.end());

  // Constraints: values come from the data (the finest spline interpolates the samples).
  auto fillConstraints = [&](const Prepared& p) {
    std::vector<constraint::Polyline> constraints = settings.constraints;
    if (constraints.empty()) return constraints;
    const wavelet::BSplineField field = wavelet::fieldAtLevel(p.pyramid, p.plan, p.plan.layout.levels);
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      auto& c = constraints[i];
      constraint::validatePolyline(c, i);
      if (c.rank != p.activeDims.size())
        throw InvalidArgument("constraint polyline " + std::to_string(i) + ": has " + std::to_string(c.rank) +
                              " coordinates per vertex, the data has " + std::to_string(p.activeDims.size()) + " axes");
      if (c.values.size() != c.vertexCount() || std::all_of(c.values.begin(), c.values.end(), [](double v) { return std::isnan(v); })) {
        for (std::size_t v = 0; v < c.vertexCount(); ++v)
          c.values[v] = lo + range * field.value(std::span(c.coords).subspan(v * c.rank, c.rank));
      }
    }
    return constraints;
  };

  // Choose the rejection count and the quantisation bits for one prepared transform; \p incumbent:
  // the payload of the best choice of another level count, if any (an embedded PSNR search then
  // only has to beat it).
  auto choose = [&](const Prepared& p, const std::vector<constraint::Polyline>& constraints,
                    std::optional<std::uint64_t> incumbent) {
    const Search search{p, settings, input, in.original, lo, range, in.originalRange};
    switch (settings.target) {
    case TargetKind::All: break;
    case TargetKind::KeepFraction: return chooseKeepFraction(search);
    case TargetKind::Count: return chooseCount(search);
    case TargetKind::L2Error: return chooseL2Error(search);
    case TargetKind::Psnr: return embeddedTarget(settings) ? chooseEmbeddedPsnr(search, incumbent) : choosePsnr(search);
    case TargetKind::Bpp:
      if (embeddedTarget(settings))
        return chooseEmbeddedRate(search, [&](const codec::EncodedChannels* cut) {
          return fixedSectionBytes(p, input, fieldDims, mask.size(), constraints, settings.coder, cut);
        });
      return chooseRate(search, fixedSectionBytes(p, input, fieldDims, mask.size(), constraints));
    }
    Choice all;
    all.bits = search.defaultBits();
    return all;
  };

  // Rate and PSNR targets without --levels also try one more level than the default (more
  // levels compact better but pad more; which wins depends on the data) and keep the better.
  const bool rateTarget = settings.target == TargetKind::Bpp || settings.target == TargetKind::Psnr;
  std::vector<int> levelCandidates{settings.levels};
  if (rateTarget && settings.levels < 0) {
    const int m = wavelet::defaultLevels(activeDims, settings.order);
    levelCandidates = {m};
    // As defaultLevels() requires: 2^M ≤ N − 1 and n_0 ≥ max(2, k − 1) on every axis.
    bool ok = m + 1 <= 30;
    for (std::size_t a = 0; ok && a < activeDims.size(); ++a) ok = (std::size_t(1) << (m + 1)) <= activeDims[a] - 1;
    if (ok) {
      try {
        const wavelet::TransformPlan plan = wavelet::planTransform(activeDims, settings.order, m + 1);
        for (auto n0 : plan.layout.coarseIntervals) ok = ok && n0 >= std::max<std::size_t>(2, std::size_t(settings.order) - 1);
      } catch (const InvalidArgument&) {
        ok = false;
      }
    }
    if (ok) levelCandidates.push_back(m + 1);
  }
  Prepared p;
  Choice choice;
  std::vector<constraint::Polyline> constraints;
  for (int levels : levelCandidates) {
    Prepared candidate = prepare(in.work, activeDims, lo, range, settings, levels, timings);
    std::vector<constraint::Polyline> cons = fillConstraints(candidate);
    candidate.pyramid = {}; // the oracle and the constraint values are done with it
    t = Clock::now();
    const bool first = levels == levelCandidates.front();
    const Choice c = choose(candidate, cons, first ? std::nullopt : std::optional<std::uint64_t>(std::uint64_t(choice.payload)));
    timings["search"] += msSince(t);
    const bool better = first ||
                        (settings.target == TargetKind::Bpp ? c.psnrDb > choice.psnrDb : c.payload < choice.payload);
    if (better) p = std::move(candidate), choice = c, constraints = std::move(cons);
  }
  const std::size_t total = p.layout->size();
  const std::size_t rejections = choice.rejections;
  const int bits = choice.bits;
  const double rangeScale = choice.rangeScale;

  // Quantise and code.
  t = Clock::now();
  util::releaseFreedMemory(); // the search's freed temporaries, before the integers join the transform
  // The coder reads the integers only: the transform (the largest array) goes as it is read.
  codec::QuantizedChannels q = p.mallat ? codec::quantizeConsuming(std::move(*p.mallat), *p.layout, p.weights, bits, rangeScale)
                                        : quantizeWith(p, rejections, bits, rangeScale);
  p.mallat.reset();
  std::vector<double>().swap(p.flat);
  p.order = {};
  std::vector<std::uint32_t>().swap(p.bandOf);
  timings["quantize"] = msSince(t);
  t = Clock::now();
  codec::EncodedChannels encoded =
      choice.encoded ? std::move(*choice.encoded) : codec::encodeChannels(settings.coder, q.channels, p.plan.layout);
  const std::vector<std::vector<std::uint8_t>>& segments = encoded.segments;
  std::vector<CompressReport::Channel> channelStats;
  std::optional<std::size_t> keptCoded; // bit-plane: the significant coefficients of the cut
  for (std::size_t c = 0; c < segments.size(); ++c) {
    CompressReport::Channel ch;
    ch.bytes = segments[c].size();
    ch.coefficients = q.channels[c].size();
    const std::vector<std::int32_t>* values = &q.channels[c];
    std::vector<std::int32_t> cut;
    if (settings.coder == stream::Coder::Bitplane) {
      // What the (possibly truncated) segment holds.
      std::vector<std::int32_t> none;
      if (codec::decodeChannel(settings.coder, codec::HuffmanTable{}, segments[c], c, p.plan.layout, none, cut,
                               &encoded.passes[c])) {
        values = &cut;
        keptCoded = keptCoded.value_or(0) + std::size_t(std::count_if(cut.begin(), cut.end(), [](std::int32_t v) { return v != 0; }));
      } else {
        keptCoded = keptCoded.value_or(0);
      }
    }
    ch.nonzero = std::size_t(std::count_if(values->begin(), values->end(), [](std::int32_t v) { return v != 0; }));
    channelStats.push_back(ch);
  }
  const double coeffMin = q.coeffMin, coeffMax = q.coeffMax;
  q = {}; // the stream's bytes are all that is needed from here on
  const std::vector<std::uint8_t> constraintBytes =
      constraints.empty() ? std::vector<std::uint8_t>{} : constraint::encodeConstraints(constraints, fieldDims);
  timings["encode"] = msSince(t);

  // Header + index, then the sections in order.
  stream::StreamHeader h;
  h.originalDims = fieldDims;
  h.sourceType = input.sourceType;
  h.order = settings.order;
  h.levels = p.plan.layout.levels;
  h.quantBits = bits;
  h.oracle = settings.target == TargetKind::All || settings.oracle == OracleMethod::None ? stream::OracleKind::None
             : settings.oracle == OracleMethod::Greedy ? stream::OracleKind::Greedy
                                                       : stream::OracleKind::Magnitude;
  for (auto n : p.plan.layout.coarseIntervals) h.coarseIntervals.push_back(std::uint32_t(n));
  h.valueMin = lo;
  h.valueMax = hi;
  h.coeffMin = coeffMin;
  h.coeffMax = coeffMax;
  h.bandWeights = p.weights;
  h.spacing = input.spacing;
  h.origin = input.origin;
  h.spacing.resize(input.dims.size(), 1.0);
  h.origin.resize(input.dims.size(), 0.0);
  h.metadataJson = stream::metadataToJson(input);
  h.huffmanTable = encoded.huffmanTable;
  h.coder = settings.coder;
  h.passes = encoded.passes;
  h.channels.resize(segments.size());
  // Lengths first (version 2 codes them as varints), then the header size, then the offsets.
  h.mask.length = mask.size();
  for (std::size_t c = 0; c < segments.size(); ++c) h.channels[c].length = segments[c].size();
  h.constraints.length = constraintBytes.size();
  h.headerSize = std::uint32_t(stream::serializeHeader(h).size()); // sizes do not depend on offsets
  std::uint64_t offset = h.headerSize;
  h.mask = {offset, mask.size(), codec::crc32(mask)};
  offset += mask.size();
  for (std::size_t c = 0; c < segments.size(); ++c) {
    h.channels[c] = {offset, segments[c].size(), codec::crc32(segments[c])};
    offset += segments[c].size();
  }
  h.constraints = {offset, constraintBytes.size(), codec::crc32(constraintBytes)};
  std::vector<std::uint8_t> out = stream::serializeHeader(h);
  out.insert(out.end(), mask.begin(), mask.end());
  for (const auto& s : segments) out.insert(out.end(), s.begin(), s.end());
  out.insert(out.end(), constraintBytes.begin(), constraintBytes.end());
  const int levelsUsed = h.levels;
  encoded = {};
  p = Prepared{}; // verification decodes the stream: release the transform first

  if (report) {
    t = Clock::now();
    // What `decompress` writes, decoded slab by slab and compared as it comes.
    util::releaseFreedMemory(); // the coder's and the transform's freed memory, before the decoder's
    ErrorSum sum;
    {
      stream::StreamDecoder decoder;
      decoder.feed(out);
      if (auto st = decoder.finish(); !st.ok)
        throw FileError("(in-memory stream)", st.message + " (byte offset " + std::to_string(st.byteOffset) + ")");
      decoder.evaluateSlabs(decoder.header().channels.size(), [&](std::size_t first, std::span<const double> values) {
        sum.add(in.original, input.noData, first, values, [&](double v) { return input.outputValue(v); });
      }, input.size() / 64); // a quarter of decompress's slabs: the original samples are held too
    }
    const ErrorStats e = sum.stats(in.originalRange);
    timings["verify"] = msSince(t);
    CompressReport& r = *report;
    r = CompressReport{};
    r.dims.assign(input.dims.begin(), input.dims.end());
    r.coder = settings.coder;
    r.usedOracle = oracleChooses(settings);
    r.originalBytes = std::uint64_t(input.size()) * grid::valueTypeSize(input.sourceType);
    r.compressedBytes = out.size();
    r.ratio = double(r.originalBytes) / double(out.size());
    r.bitsPerValue = 8.0 * double(out.size()) / double(input.size());
    r.psnrDb = e.psnrDb;
    r.rmse = e.rmse;
    r.maxAbsError = e.maxAbsError;
    r.totalCoefficients = total;
    r.keptCoefficients = total - rejections;
    if (keptCoded) r.keptCoefficients = *keptCoded;
    r.levels = levelsUsed;
    r.quantBits = bits;
    r.channels = std::move(channelStats);
    timings["total"] = msSince(tStart);
    r.timingsMs = timings;
  }
  return out;
}

} // namespace

stream::Coder resolvedCoder(const CompressSettings& settings) {
  if (settings.coderAuto && settings.target == TargetKind::Psnr && settings.regions.empty()) return stream::Coder::Bitplane;
  return settings.coder;
}

std::vector<std::uint8_t> compressGrid(const grid::Grid& input, const CompressSettings& settings, CompressReport* report) {
  const auto tStart = Clock::now();
  std::map<std::string, double> timings;
  std::vector<std::size_t> activeDims = checkedActiveDims(input, settings);

  // No-data masked and filled smoothly; normalisation range over valid samples (§3.2).
  auto t = Clock::now();
  // A working copy only when no-data cells must be filled; otherwise the input itself.
  const bool nonFinite = std::any_of(input.values.begin(), input.values.end(), [](double v) { return !std::isfinite(v); });
  std::optional<grid::Grid> copy;
  if (nonFinite || input.hasNoData()) copy = input;
  if (copy)
    for (std::size_t i = 0; i < copy->values.size(); ++i)
      if (!std::isfinite(copy->values[i])) {
        if (copy->noData.empty()) copy->noData.assign(copy->values.size(), 0);
        copy->noData[i] = 1;
      }
  const grid::Grid& filled = copy ? *copy : input;
  if (filled.noDataCount() == filled.size()) throw InvalidArgument("compress: every sample is no-data");
  const auto valueRange = filled.valueRange();
  const double lo = valueRange.first, hi = valueRange.second;
  if (copy && copy->hasNoData()) grid::fillNoData(*copy);
  const double range = hi > lo ? hi - lo : 1.0;
  timings["normalize"] = msSince(t);

  const grid::CompactSamples original(input.values), work(copy ? std::span<const double>(copy->values) : input.values);
  const auto originalRange = input.valueRange();
  Samples in{input, original, work, std::move(activeDims), lo, hi, range, originalRange.second - originalRange.first,
             compressMask(filled.hasNoData() ? filled.noData : std::vector<std::uint8_t>{})};
  return compressSamples(in, settings, report, timings, tStart);
}

std::vector<std::uint8_t> compressGrid(grid::Grid&& input, const CompressSettings& settings, CompressReport* report) {
  const bool plain = !input.hasNoData() && std::all_of(input.values.begin(), input.values.end(), [](double v) { return std::isfinite(v); });
  if (!plain) return compressGrid(std::as_const(input), settings, report); // no-data cells are filled in a copy
  const auto tStart = Clock::now();
  std::map<std::string, double> timings;
  std::vector<std::size_t> activeDims = checkedActiveDims(input, settings);
  auto t = Clock::now();
  const auto [lo, hi] = input.valueRange();
  const double range = hi > lo ? hi - lo : 1.0;
  // The samples in their narrowest exact type; the float64 values are freed.
  const grid::CompactSamples samples = grid::CompactSamples::take(std::move(input.values));
  input.values.clear();
  util::releaseFreedMemory(); // the reader's freed buffers (GDAL's block cache) before the transform
  timings["normalize"] = msSince(t);
  Samples in{input, samples, samples, std::move(activeDims), lo, hi, range, hi - lo, {}};
  return compressSamples(in, settings, report, timings, tStart);
}

} // namespace splinewave::compress
