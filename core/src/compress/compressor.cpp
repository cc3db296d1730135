// SPDX-License-Identifier: AGPL-3.0-or-later
// The compression pipeline of Fig. 6 (paper §3.1–3.3): normalise, transform, oracles, Fig. 7
// ordering, eq. (8) quantisation, §3.2 entropy coding, §3.3 constraints, .swv assembly, and the
// searches that meet a target PSNR or rate.
#include "splinewave/compress/compressor.hpp"

#include "splinewave/codec/coefficient_coder.hpp"
#include "splinewave/compress/channel_coding.hpp"
#include "splinewave/codec/crc32.hpp"
#include "splinewave/compress/quantizer.hpp"
#include "splinewave/error.hpp"
#include "splinewave/grid/fill_no_data.hpp"
#include "splinewave/oracle/greedy_oracle.hpp"
#include "splinewave/stream/grid_metadata.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/stream/swv_format.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace splinewave::compress {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

/// Everything that does not depend on the rejection count or the quantisation bits.
struct Prepared {
  std::vector<std::size_t> activeDims;
  wavelet::TransformPlan plan;
  std::unique_ptr<wavelet::ChannelLayout> layout;
  std::vector<double> flat;     ///< Fig. 7 coefficients (normalised units)
  std::vector<double> weights;  ///< per band
  std::vector<std::uint32_t> bandOf;
  double vmin = 0, vmax = 1;
  oracle::RejectionOrder order;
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
QuantizedChannels quantizeWith(const Prepared& p, std::size_t rejections, int bits, double rangeScale = 1.0) {
  std::vector<double> flat = p.flat;
  for (std::size_t t = 0; t < rejections; ++t) flat[p.order.flat[t]] = 0.0;
  return quantize(flat, *p.layout, p.weights, bits, rangeScale);
}

grid::Grid decodeToGrid(const std::vector<std::uint8_t>& bytes) { return stream::decodeGrid(bytes, "(in-memory stream)"); }

} // namespace

ErrorStats compareGrids(const grid::Grid& original, const grid::Grid& decoded) {
  ErrorStats s;
  const auto [lo, hi] = original.valueRange();
  s.range = hi - lo;
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < original.values.size(); ++i) {
    if (!original.noData.empty() && original.noData[i]) continue;
    const double e = decoded.values[i] - original.values[i];
    sum += e * e;
    s.maxAbsError = std::max(s.maxAbsError, std::abs(e));
    ++n;
  }
  s.rmse = n ? std::sqrt(sum / double(n)) : 0.0;
  s.psnrDb = s.rmse > 0 ? 20.0 * std::log10((s.range > 0 ? s.range : 1.0) / s.rmse) : std::numeric_limits<double>::infinity();
  return s;
}

std::vector<std::uint8_t> compressGrid(const grid::Grid& input, const CompressSettings& settings, CompressReport* report) {
  const auto tStart = Clock::now();
  std::map<std::string, double> timings;
  if (input.values.size() != input.size() || input.size() == 0) throw InvalidArgument("compress: grid has no samples");
  if (settings.quantBits != 0 && (settings.quantBits < 2 || settings.quantBits > 31))
    throw InvalidArgument("--bits: quantisation bits must be 2…31, got " + std::to_string(settings.quantBits));
  Prepared p;
  for (auto d : input.dims)
    if (d > 1) p.activeDims.push_back(d);
  if (p.activeDims.empty()) throw InvalidArgument("compress: the grid has a single sample");

  // Normalisation to [0, 1] over valid samples (§3.2), no-data filled smoothly first.
  auto t = Clock::now();
  grid::Grid work = input;
  for (std::size_t i = 0; i < work.values.size(); ++i)
    if (!std::isfinite(work.values[i])) {
      if (work.noData.empty()) work.noData.assign(work.values.size(), 0);
      work.noData[i] = 1;
    }
  if (work.noDataCount() == work.size()) throw InvalidArgument("compress: every sample is no-data");
  const auto valueRange = work.valueRange();
  const double lo = valueRange.first, hi = valueRange.second;
  p.vmin = lo;
  p.vmax = hi;
  if (work.hasNoData()) grid::fillNoData(work);
  const double range = hi > lo ? hi - lo : 1.0;
  grid::NdArray samples(p.activeDims);
  for (std::size_t i = 0; i < samples.size(); ++i) samples.data[i] = (work.values[i] - lo) / range;
  timings["normalize"] = msSince(t);

  t = Clock::now();
  p.plan = wavelet::planTransform(p.activeDims, settings.order, settings.levels);
  const wavelet::Pyramid pyramid = wavelet::forwardTransform(samples, p.plan);
  p.layout = std::make_unique<wavelet::ChannelLayout>(p.plan.layout);
  p.flat = p.layout->flatten(pyramid);
  p.weights = bandWeights(p.plan.layout);
  p.bandOf = bandOfCoefficient(*p.layout);
  timings["transform"] = msSince(t);

  t = Clock::now();
  std::unique_ptr<oracle::Weights> local;
  if (!settings.regions.empty())
    local = std::make_unique<oracle::Weights>(p.plan.layout, p.plan.finestIntervals(), settings.regions);
  const bool needOrder = settings.target != TargetKind::All;
  if (!needOrder || settings.oracle == OracleMethod::None) p.order = oracle::noneOrder(pyramid, local.get());
  else if (settings.oracle == OracleMethod::Greedy) p.order = oracle::greedyOrder(pyramid, local.get());
  else p.order = oracle::magnitudeOrder(pyramid, local.get());
  timings["oracle"] = msSince(t);

  // Constraints: values come from the data (the finest spline interpolates the samples).
  std::vector<constraint::Polyline> constraints = settings.constraints;
  std::vector<std::uint64_t> fieldDims(input.dims.begin(), input.dims.end());
  if (!constraints.empty()) {
    const wavelet::BSplineField field = wavelet::fieldAtLevel(pyramid, p.plan, p.plan.layout.levels);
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
  }

  // Choose the rejection count and the quantisation bits.
  t = Clock::now();
  const std::size_t total = p.layout->size();
  const std::size_t samplesCount = input.size();
  int bits = settings.quantBits == 0 ? 12 : settings.quantBits;
  std::size_t rejections = 0;
  double rangeScale = 1.0;
  auto measurePsnr = [&](std::size_t rej, int b, double scale = 1.0) {
    // Encode, decode and compare on the samples — the PSNR the user will see.
    QuantizedChannels q = quantizeWith(p, rej, b, scale);
    std::vector<double> flat(total);
    for (std::size_t c = 0; c < q.channels.size(); ++c)
      dequantizeChannel(q.channels[c], c, *p.layout, p.weights, p.bandOf, b, q.coeffMin, q.coeffMax, flat);
    const grid::NdArray rec = wavelet::inverseTransform(p.layout->unflatten(flat), p.plan, p.plan.layout.levels);
    grid::Grid decoded = input;
    for (std::size_t i = 0; i < rec.size(); ++i) decoded.values[i] = lo + range * rec.data[i];
    return compareGrids(input, decoded).psnrDb;
  };
  switch (settings.target) {
  case TargetKind::All: break;
  case TargetKind::KeepFraction:
    if (!(settings.targetValue > 0 && settings.targetValue <= 1)) throw InvalidArgument("--keep: fraction must be in (0, 1]");
    rejections = oracle::rejectionsForCount(p.order, std::size_t(std::llround(settings.targetValue * double(total))), total);
    break;
  case TargetKind::Count:
    if (!(settings.targetValue >= 1)) throw InvalidArgument("--count: must be ≥ 1");
    rejections = oracle::rejectionsForCount(p.order, std::size_t(settings.targetValue), total);
    break;
  case TargetKind::L2Error: {
    if (!(settings.targetValue >= 0)) throw InvalidArgument("--l2-error: must be ≥ 0");
    const double e = settings.targetValue / range;
    rejections = oracle::rejectionsForError(p.order, e * e);
    break;
  }
  case TargetKind::Psnr: {
    const double target = settings.targetValue;
    if (!(target > 0 && target < 400)) throw InvalidArgument("--psnr: target must be in (0, 400) dB");
    // Bits: quantisation noise alone ~10 dB under the target (MSE ≈ N Δ² / 12 in weighted units).
    if (settings.quantBits == 0) {
      const double mse = std::pow(10.0, -target / 10.0);
      QuantizedChannels probe = quantizeWith(p, 0, 16);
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
    rejections = good;
    // Fine control: widen the quantiser range (a continuous step) while the target still holds.
    double okScale = 1.0, failScale = 64.0;
    for (int it = 0; it < 16; ++it) {
      const double mid = std::sqrt(okScale * failScale);
      if (measurePsnr(rejections, bits, mid) >= target) okScale = mid;
      else failScale = mid;
    }
    rangeScale = okScale;
    break;
  }
  case TargetKind::Bpp: {
    if (!(settings.targetValue > 0)) throw InvalidArgument("--bpp: must be > 0");
    const double budget = settings.targetValue * double(samplesCount) / 8.0;
    // Everything but the channel payloads has a size independent of the count and the bits.
    double overhead = double(compressMask(input.noData).size());
    {
      stream::StreamHeader draft;
      draft.originalDims = fieldDims;
      draft.coarseIntervals.assign(p.plan.layout.coarseIntervals.begin(), p.plan.layout.coarseIntervals.end());
      draft.bandWeights = p.weights;
      draft.spacing.assign(input.dims.size(), 1.0);
      draft.origin.assign(input.dims.size(), 0.0);
      draft.metadataJson = stream::metadataToJson(input);
      draft.huffmanTable.assign(codec::kTableBytes, 0);
      draft.channels.resize(p.layout->channelCount());
      overhead += double(stream::serializeHeader(draft).size());
      if (!constraints.empty()) overhead += double(constraint::encodeConstraints(constraints, fieldDims).size());
    }
    std::vector<int> candidates;
    if (settings.quantBits != 0) candidates.push_back(settings.quantBits);
    else for (int b = 6; b <= 20; ++b) candidates.push_back(b);
    double bestPsnr = -1;
    auto consider = [&](std::size_t rej, int b, double scale) {
      const double psnr = measurePsnr(rej, b, scale);
      if (psnr > bestPsnr) bestPsnr = psnr, bits = b, rejections = rej, rangeScale = scale;
    };
    for (int b : candidates) {
      auto fits = [&](std::size_t rej, double scale) {
        return double(payloadBytes(settings.coder, quantizeWith(p, rej, b, scale).channels, p.plan.layout)) + overhead <=
               budget;
      };
      // (a) The oracle decides: the largest kept set (fewest rejections) whose payload fits,
      // at the step of b bits and at a step between b and b − 1 bits.
      for (double scale : {1.0, std::sqrt(2.0)}) {
        if (p.order.size() == 0 || !fits(p.order.size(), scale)) continue;
        std::size_t lo2 = 0, hi2 = p.order.size();
        if (fits(0, scale)) hi2 = 0;
        else
          while (hi2 - lo2 > 1) {
            const std::size_t mid = lo2 + (hi2 - lo2) / 2;
            if (fits(mid, scale)) hi2 = mid;
            else lo2 = mid;
          }
        consider(hi2, b, scale);
      }
      // (b) Quantisation decides: keep all, widen the step continuously (a dead-zone quantiser)
      // between b and b − 1 bits.
      if (fits(0, 1.0)) {
        consider(0, b, 1.0);
      } else if (fits(0, 2.0)) {
        double failScale = 1.0, okScale = 2.0;
        for (int it = 0; it < 12; ++it) {
          const double mid = std::sqrt(okScale * failScale);
          if (fits(0, mid)) okScale = mid;
          else failScale = mid;
        }
        consider(0, b, okScale);
      }
    }
    if (bestPsnr < 0) throw InvalidArgument("--bpp: the rate is too low for even the coarsest channel");
    break;
  }
  }
  timings["search"] = msSince(t);

  // Quantise and code.
  t = Clock::now();
  const QuantizedChannels q = quantizeWith(p, rejections, bits, rangeScale);
  timings["quantize"] = msSince(t);
  t = Clock::now();
  EncodedChannels encoded = encodeChannels(settings.coder, q.channels, p.plan.layout);
  const std::vector<std::vector<std::uint8_t>>& segments = encoded.segments;
  const std::vector<std::uint8_t> mask = compressMask(input.hasNoData() || work.hasNoData() ? work.noData : std::vector<std::uint8_t>{});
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
  h.coeffMin = q.coeffMin;
  h.coeffMax = q.coeffMax;
  h.bandWeights = p.weights;
  h.spacing = input.spacing;
  h.origin = input.origin;
  h.spacing.resize(input.dims.size(), 1.0);
  h.origin.resize(input.dims.size(), 0.0);
  h.metadataJson = stream::metadataToJson(input);
  h.huffmanTable = encoded.huffmanTable;
  h.coder = settings.coder;
  h.channels.resize(segments.size());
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

  if (report) {
    t = Clock::now();
    const grid::Grid decoded = decodeToGrid(out);
    const ErrorStats e = compareGrids(input, decoded);
    timings["verify"] = msSince(t);
    CompressReport& r = *report;
    r = CompressReport{};
    r.dims.assign(input.dims.begin(), input.dims.end());
    r.originalBytes = std::uint64_t(input.size()) * grid::valueTypeSize(input.sourceType);
    r.compressedBytes = out.size();
    r.ratio = double(r.originalBytes) / double(out.size());
    r.bitsPerValue = 8.0 * double(out.size()) / double(input.size());
    r.psnrDb = e.psnrDb;
    r.rmse = e.rmse;
    r.maxAbsError = e.maxAbsError;
    r.totalCoefficients = total;
    r.keptCoefficients = total - rejections;
    r.levels = h.levels;
    r.quantBits = bits;
    for (std::size_t c = 0; c < segments.size(); ++c) {
      CompressReport::Channel ch;
      ch.bytes = segments[c].size();
      ch.coefficients = q.channels[c].size();
      ch.nonzero = std::size_t(std::count_if(q.channels[c].begin(), q.channels[c].end(), [](std::int32_t v) { return v != 0; }));
      r.channels.push_back(ch);
    }
    timings["total"] = msSince(tStart);
    r.timingsMs = timings;
  }
  return out;
}

} // namespace splinewave::compress
