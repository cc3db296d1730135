// SPDX-License-Identifier: AGPL-3.0-or-later
// The context-modelling coefficient coder (coder id 1) against the paper's §3.2 coder (id 0):
// encode/decode speed (items = coefficients) and bits per coefficient on synthetic wavelet-like
// channels, and total channel bytes and PSNR on the real DEM quantised as the compressor does
// (no oracle rejections): BM_DemSameQuantisation compares both coders on the same integers,
// BM_DemAtOneBitPerSample finds each coder's quantiser step for 1 bit/sample and reports PSNR.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "splinewave/codec/coefficient_coder.hpp"
#include "splinewave/codec/context_coder.hpp"
#include "splinewave/codec/quantizer.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/wavelet/channel_layout.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

namespace {

using namespace splinewave;
using codec::BandShape;

struct Channels {
  std::vector<std::vector<BandShape>> bands;
  std::vector<std::vector<std::int32_t>> values;
  std::size_t count() const {
    std::size_t n = 0;
    for (const auto& v : values) n += v.size();
    return n;
  }
};

std::vector<std::vector<BandShape>> bandShapes(const wavelet::PyramidLayout& layout) {
  std::vector<std::vector<BandShape>> shapes;
  shapes.push_back({BandShape{layout.scalingDims(0)}});
  for (int j = 0; j < layout.levels; ++j) {
    std::vector<BandShape> level;
    for (std::size_t b = 1; b <= layout.bandCount(); ++b) level.push_back({layout.bandDims(j, b)});
    shapes.push_back(level);
  }
  return shapes;
}

/// A 2-D synthetic stream: Laplacian magnitudes decaying with level, clustered significance.
Channels synthetic(std::size_t n0, int levels, double scale) {
  wavelet::PyramidLayout layout{4, levels, {n0, n0}};
  Channels c;
  c.bands = bandShapes(layout);
  std::mt19937_64 rng(17);
  std::exponential_distribution<double> expo(1.0);
  for (std::size_t ch = 0; ch < c.bands.size(); ++ch) {
    std::vector<std::int32_t> v;
    for (const auto& band : c.bands[ch]) {
      const std::size_t w = band.dims[0], h = band.dims[1];
      for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x) {
          const double u = (double(x) + 0.5) / double(w), t = (double(y) + 0.5) / double(h);
          if (ch == 0) {
            v.push_back(std::int32_t(std::lround(scale * 100.0 * (2.0 + std::sin(3 * u) + std::cos(2 * t)))));
            continue;
          }
          const double activity = 0.1 + 2.0 * std::exp(-40.0 * (u - 0.3) * (u - 0.3)) + 1.5 * std::exp(-60.0 * (t - 0.7) * (t - 0.7));
          const double m = std::floor(expo(rng) * scale * activity * std::pow(0.4, double(ch - 1)) + 0.25);
          v.push_back(m <= 0 ? 0 : std::int32_t(rng() & 1 ? -m : m));
        }
    }
    c.values.push_back(std::move(v));
  }
  return c;
}

std::size_t paperBytes(const Channels& c) {
  codec::SymbolHistogram h{};
  for (const auto& v : c.values) codec::accumulateHistogram(v, h);
  const auto table = codec::buildTable(h);
  std::size_t n = 0;
  for (const auto& v : c.values) n += codec::encodeChannel(table, v).size();
  return n;
}

std::vector<std::vector<std::uint8_t>> contextSegments(const Channels& c) {
  std::vector<std::vector<std::uint8_t>> out;
  for (std::size_t ch = 0; ch < c.values.size(); ++ch)
    out.push_back(ch ? codec::encodeChannelContext(c.values[ch], c.bands[ch], c.values[ch - 1], c.bands[ch - 1])
                     : codec::encodeChannelContext(c.values[ch], c.bands[ch], {}, {}));
  return out;
}

std::size_t contextBytes(const Channels& c) {
  std::size_t n = 0;
  for (const auto& s : contextSegments(c)) n += s.size();
  return n;
}

void BM_ContextEncode(benchmark::State& state) {
  const Channels c = synthetic(8, 7, double(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(contextBytes(c));
  state.SetItemsProcessed(std::int64_t(state.iterations() * c.count()));
  state.counters["ctxBitsPerCoef"] = 8.0 * double(contextBytes(c)) / double(c.count());
  state.counters["paperBitsPerCoef"] = 8.0 * double(paperBytes(c)) / double(c.count());
}
BENCHMARK(BM_ContextEncode)->Arg(1)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_ContextDecode(benchmark::State& state) {
  const Channels c = synthetic(8, 7, double(state.range(0)));
  const auto segments = contextSegments(c);
  std::vector<std::int32_t> out;
  for (auto _ : state)
    for (std::size_t ch = 0; ch < segments.size(); ++ch) {
      const auto s = ch ? codec::decodeChannelContext(segments[ch], c.bands[ch], c.values[ch - 1], c.bands[ch - 1], out)
                        : codec::decodeChannelContext(segments[ch], c.bands[ch], {}, {}, out);
      if (!s.ok) state.SkipWithError(s.message.c_str());
      benchmark::DoNotOptimize(out.data());
    }
  state.SetItemsProcessed(std::int64_t(state.iterations() * c.count()));
}
BENCHMARK(BM_ContextDecode)->Arg(1)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_PaperEncode(benchmark::State& state) {
  const Channels c = synthetic(8, 7, double(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(paperBytes(c));
  state.SetItemsProcessed(std::int64_t(state.iterations() * c.count()));
}
BENCHMARK(BM_PaperEncode)->Arg(1)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_PaperDecode(benchmark::State& state) {
  const Channels c = synthetic(8, 7, double(state.range(0)));
  codec::SymbolHistogram h{};
  for (const auto& v : c.values) codec::accumulateHistogram(v, h);
  const auto table = codec::buildTable(h);
  std::vector<std::vector<std::uint8_t>> segments;
  for (const auto& v : c.values) segments.push_back(codec::encodeChannel(table, v));
  std::vector<std::int32_t> out;
  for (auto _ : state)
    for (std::size_t ch = 0; ch < segments.size(); ++ch) {
      if (!codec::decodeChannel(table, segments[ch], c.values[ch].size(), out).ok) state.SkipWithError("decode");
      benchmark::DoNotOptimize(out.data());
    }
  state.SetItemsProcessed(std::int64_t(state.iterations() * c.count()));
}
BENCHMARK(BM_PaperDecode)->Arg(1)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond);

/// The DEM, normalised to [0, 1] and transformed as the compressor does (order 4, default levels).
struct Dem {
  grid::NdArray samples;
  wavelet::TransformPlan plan;
  std::unique_ptr<wavelet::ChannelLayout> layout;
  std::vector<double> flat, weights;
  std::vector<std::uint32_t> bandOf;
};

const Dem& dem() {
  static const Dem d = [] {
    Dem d;
    grid::Grid g = io::readGrid(std::string(SPLINEWAVE_SAMPLE_DATA_DIR) + "/terrain/jacksboro_fault_dem.tif");
    std::vector<std::size_t> dims;
    for (auto n : g.dims)
      if (n > 1) dims.push_back(n);
    const auto [lo, hi] = g.valueRange();
    d.samples = grid::NdArray(dims);
    for (std::size_t i = 0; i < d.samples.size(); ++i) d.samples.data[i] = (g.values[i] - lo) / (hi - lo);
    d.plan = wavelet::planTransform(dims, 4);
    d.layout = std::make_unique<wavelet::ChannelLayout>(d.plan.layout);
    d.flat = d.layout->flatten(wavelet::forwardTransform(d.samples, d.plan));
    d.weights = codec::bandWeights(d.plan.layout);
    d.bandOf = codec::bandOfCoefficient(*d.layout);
    return d;
  }();
  return d;
}

struct Quantised {
  Channels channels;
  double coeffMin = 0, coeffMax = 0;
};

Quantised quantiseDem(int bits, double scale) {
  const Dem& d = dem();
  auto q = codec::quantize(d.flat, *d.layout, d.weights, bits, scale);
  Quantised out;
  out.channels.bands = bandShapes(d.plan.layout);
  out.channels.values = std::move(q.channels);
  out.coeffMin = q.coeffMin;
  out.coeffMax = q.coeffMax;
  return out;
}

double psnr(const Quantised& q, int bits) {
  const Dem& d = dem();
  std::vector<double> flat(d.flat.size(), 0.0);
  for (std::size_t c = 0; c < q.channels.values.size(); ++c)
    codec::dequantizeChannel(q.channels.values[c], c, *d.layout, d.weights, d.bandOf, bits, q.coeffMin, q.coeffMax, flat);
  const auto rec = wavelet::inverseTransform(d.layout->unflatten(flat), d.plan, d.plan.layout.levels);
  double se = 0;
  for (std::size_t i = 0; i < rec.size(); ++i) se += (rec.data[i] - d.samples.data[i]) * (rec.data[i] - d.samples.data[i]);
  return 20.0 * std::log10(1.0 / std::sqrt(se / double(rec.size())));
}

/// Both coders on the same quantised DEM channels: args quantiser bits, rangeScale × 100.
void BM_DemSameQuantisation(benchmark::State& state) {
  const int bits = int(state.range(0));
  const Quantised q = quantiseDem(bits, double(state.range(1)) / 100.0);
  std::size_t ctx = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ctx = contextBytes(q.channels));
  const double samples = double(dem().samples.size());
  const double paper = double(paperBytes(q.channels));
  state.counters["paperBpp"] = 8.0 * paper / samples;
  state.counters["ctxBpp"] = 8.0 * double(ctx) / samples;
  state.counters["ratio"] = double(ctx) / paper;
  state.counters["psnrDb"] = psnr(q, bits);
  state.SetItemsProcessed(std::int64_t(state.iterations() * q.channels.count()));
}
BENCHMARK(BM_DemSameQuantisation)
    ->Args({10, 100})->Args({10, 200})->Args({10, 400})->Args({12, 100})->Args({12, 400})->Args({8, 100})
    ->Iterations(3)->Unit(benchmark::kMillisecond);

/// For each coder, the rangeScale at \p bits that gives 1 bit/sample (bisection), and the PSNR.
void BM_DemAtOneBitPerSample(benchmark::State& state) {
  const int bits = int(state.range(0));
  const double samples = double(dem().samples.size());
  auto scaleFor = [&](auto bytesOf) {
    double lo = 1.0, hi = 1.0;
    while (8.0 * double(bytesOf(quantiseDem(bits, hi).channels)) / samples > 1.0 && hi < 1e6) hi *= 2;
    if (hi == 1.0) return 1.0; // already below 1 bpp at the finest step of these bits
    lo = hi / 2;
    for (int it = 0; it < 20; ++it) {
      const double mid = std::sqrt(lo * hi);
      (8.0 * double(bytesOf(quantiseDem(bits, mid).channels)) / samples > 1.0 ? lo : hi) = mid;
    }
    return hi;
  };
  for (auto _ : state) {
    const double sp = scaleFor([](const Channels& c) { return paperBytes(c); });
    const double sc = scaleFor([](const Channels& c) { return contextBytes(c); });
    const Quantised qp = quantiseDem(bits, sp), qc = quantiseDem(bits, sc);
    state.counters["paperScale"] = sp;
    state.counters["ctxScale"] = sc;
    state.counters["paperBpp"] = 8.0 * double(paperBytes(qp.channels)) / samples;
    state.counters["ctxBpp"] = 8.0 * double(contextBytes(qc.channels)) / samples;
    state.counters["paperPsnrDb"] = psnr(qp, bits);
    state.counters["ctxPsnrDb"] = psnr(qc, bits);
    state.counters["ctxBytesAtPaperStep"] = double(contextBytes(qp.channels));
    state.counters["paperBytesAtPaperStep"] = double(paperBytes(qp.channels));
  }
}
BENCHMARK(BM_DemAtOneBitPerSample)->Arg(10)->Arg(12)->Iterations(1)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
