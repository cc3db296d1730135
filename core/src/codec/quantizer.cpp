// SPDX-License-Identifier: AGPL-3.0-or-later
// Eq. (8) quantisation with per-band weights (paper §3.2, Table 2 weightArr / min / maxValue).
#include "splinewave/codec/quantizer.hpp"

#include "splinewave/util/allocator_tuning.hpp"
#include "splinewave/wavelet/operators.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace splinewave::codec {

namespace {
double meanDiagonal(const wavelet::BandedRows& g) {
  double s = 0.0;
  for (std::size_t i = 0; i < g.rows(); ++i) s += g.at(i, i);
  return s / double(g.rows());
}
} // namespace

std::vector<double> bandWeights(const wavelet::PyramidLayout& layout) {
  std::vector<double> w;
  double coarse = 1.0;
  for (std::size_t a = 0; a < layout.rank(); ++a) coarse *= meanDiagonal(*wavelet::cachedGram(layout.order, layout.intervals(a, 0)));
  w.push_back(std::sqrt(coarse));
  for (int j = 0; j < layout.levels; ++j) {
    std::vector<double> phi(layout.rank()), psi(layout.rank());
    for (std::size_t a = 0; a < layout.rank(); ++a) {
      auto ops = wavelet::levelOperators(layout.order, layout.intervals(a, j));
      phi[a] = meanDiagonal(ops->phiCoarse);
      psi[a] = meanDiagonal(ops->psi);
    }
    for (std::size_t b = 1; b <= layout.bandCount(); ++b) {
      double g = 1.0;
      for (std::size_t a = 0; a < layout.rank(); ++a) g *= (b >> a) & 1 ? psi[a] : phi[a];
      w.push_back(std::sqrt(g));
    }
  }
  return w;
}

std::vector<std::uint32_t> bandOfCoefficient(const wavelet::ChannelLayout& layout) {
  std::vector<std::uint32_t> band(layout.size(), 0);
  const auto& pl = layout.pyramid();
  std::uint32_t idx = 1;
  for (int j = 0; j < pl.levels; ++j)
    for (std::size_t b = 1; b <= pl.bandCount(); ++b, ++idx) {
      const std::size_t begin = layout.bandBegin(j, b);
      const std::size_t end = begin + grid::NdArray::count(pl.bandDims(j, b));
      std::fill(band.begin() + std::ptrdiff_t(begin), band.begin() + std::ptrdiff_t(end), idx);
    }
  return band;
}

namespace {

/// Eq. (8) over the coefficients \p visit enumerates: visit(f) calls f(channel, offset, weight,
/// values, count) for runs of consecutive Fig. 7 coefficients of one band (channel offsets in
/// increasing order), twice — once for the range S, once to quantise.
/// Calls f(channel, offset, weight, values, count) for the runs of every band of \p mallat in
/// Fig. 7 order (channels below \p channelEnd only).
template <class F>
void visitMallat(const wavelet::MallatPyramid& mallat, const std::vector<double>& weights, std::size_t channelEnd, F&& f) {
  const grid::NdArray& a = mallat.coefficients;
  std::size_t channel = 0, at = 0;
  wavelet::forEachBand(mallat.layout, [&](std::size_t c, std::size_t w, const wavelet::BandBox& box) {
    if (c >= channelEnd) return;
    if (c != channel) channel = c, at = 0;
    wavelet::forEachBoxRun(a.dims, box, [&](std::size_t off, std::size_t n) {
      f(c, at, weights[w], a.data.data() + off, n);
      at += n;
    });
  });
}

template <class Visit>
QuantizedChannels quantizeRuns(std::size_t channels, const wavelet::ChannelLayout& layout, int bits, double rangeScale,
                               Visit&& visit) {
  QuantizedChannels q;
  double lo = 0.0, hi = 0.0;
  visit([&](std::size_t, std::size_t, double w, const double* x, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const double v = x[i] * w;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  });
  q.coeffMin = lo * rangeScale;
  q.coeffMax = hi * rangeScale;
  const double s = std::max(std::abs(q.coeffMin), std::abs(q.coeffMax));
  const double scale = s > 0 ? std::ldexp(1.0, bits - 1) / s : 0.0;
  q.channels.resize(channels);
  for (std::size_t c = 0; c < channels; ++c) q.channels[c].resize(layout.channelEnd(c) - layout.channelBegin(c));
  visit([&](std::size_t c, std::size_t at, double w, const double* x, std::size_t n) {
    std::int32_t* out = q.channels[c].data() + at;
    for (std::size_t i = 0; i < n; ++i) out[i] = std::int32_t(std::lround(x[i] * w * scale));
  });
  return q;
}

} // namespace

QuantizedChannels quantize(const std::vector<double>& flat, const wavelet::ChannelLayout& layout,
                           const std::vector<double>& weights, int bits, double rangeScale) {
  const auto& pl = layout.pyramid();
  return quantizeRuns(layout.channelCount(), layout, bits, rangeScale, [&](auto&& f) {
    f(0, 0, weights[0], flat.data(), layout.channelEnd(0));
    std::size_t w = 1;
    for (int j = 0; j < pl.levels; ++j)
      for (std::size_t b = 1; b <= pl.bandCount(); ++b, ++w) {
        const std::size_t begin = layout.bandBegin(j, b), c = std::size_t(j) + 1;
        f(c, begin - layout.channelBegin(c), weights[w], flat.data() + begin, grid::NdArray::count(pl.bandDims(j, b)));
      }
  });
}

QuantizedChannels quantize(const wavelet::MallatPyramid& mallat, const wavelet::ChannelLayout& layout,
                           const std::vector<double>& weights, int bits, double rangeScale) {
  return quantizeRuns(layout.channelCount(), layout, bits, rangeScale,
                      [&](auto&& f) { visitMallat(mallat, weights, layout.channelCount(), f); });
}

namespace {

/// Calls f(row offset, x0, width, channel offset, weight index) for every axis-0 run of the
/// finest channel (level M − 1's bands) of a Mallat array, in the array's memory order, then
/// done(values read so far) after each row.
template <class F, class Done>
void forEachFinestRun(const wavelet::ChannelLayout& layout, const std::vector<std::size_t>& dims, F&& f, Done&& done) {
  const wavelet::PyramidLayout& pl = layout.pyramid();
  const std::size_t rank = pl.rank(), finest = layout.channelCount() - 1;
  const int level = pl.levels - 1;
  const std::vector<std::size_t> coarse = pl.scalingDims(level);
  const std::size_t d0 = dims[0], rows = grid::NdArray::count(dims) / d0;
  std::vector<std::size_t> idx(rank, 0);
  for (std::size_t r = 0; r < rows; ++r) {
    std::size_t outerBand = 0, outerOffset = 0;
    for (std::size_t a = rank; a-- > 1;) {
      const bool detail = idx[a] >= coarse[a];
      if (detail) outerBand |= std::size_t(1) << a;
      const std::size_t extent = detail ? pl.intervals(a, level) : coarse[a]; // the band's dim
      outerOffset = outerOffset * extent + (idx[a] - (detail ? coarse[a] : 0));
    }
    for (std::size_t part = 0; part < 2; ++part) {
      const std::size_t band = outerBand | part;
      if (band == 0) continue; // c_{M−1}: the coarser channels
      const std::size_t x0 = part ? coarse[0] : 0, width = part ? pl.intervals(0, level) : coarse[0];
      const std::size_t begin = layout.bandBegin(level, band) - layout.channelBegin(finest);
      f(r * d0, x0, width, begin + outerOffset * width, 1 + std::size_t(level) * pl.bandCount() + band - 1);
    }
    for (std::size_t a = 1; a < rank && ++idx[a] == dims[a]; ++a) idx[a] = 0;
    done((r + 1) * d0);
  }
}

} // namespace

QuantizedChannels quantizeConsuming(wavelet::MallatPyramid&& mallat, const wavelet::ChannelLayout& layout,
                                    const std::vector<double>& weights, int bits, double rangeScale) {
  if (mallat.layout.levels == 0) {
    QuantizedChannels q = quantize(mallat, layout, weights, bits, rangeScale);
    mallat = {};
    return q;
  }
  grid::NdArray& a = mallat.coefficients;
  const std::size_t finest = layout.channelCount() - 1;
  const std::size_t finestCount = layout.channelEnd(finest) - layout.channelBegin(finest);
  bool rangeDone = false;
  QuantizedChannels q = quantizeRuns(finest, layout, bits, rangeScale, [&](auto&& f) {
    // First the range over every band, then the coarser channels (the low corner) only.
    visitMallat(mallat, weights, rangeDone ? finest : finest + 1, f);
    rangeDone = true;
  });
  const double s = std::max(std::abs(q.coeffMin), std::abs(q.coeffMax));
  const double scale = s > 0 ? std::ldexp(1.0, bits - 1) / s : 0.0;
  // The finest channel's integers in memory order, written over the array's own front: integer k
  // lands in bytes [4k, 4k + 4), never past the double being read (index ≥ k). The pages beyond
  // where those integers end are given back once read.
  double* data = a.data.data();
  auto* bytes = reinterpret_cast<unsigned char*>(data);
  const std::size_t stageEnd = finestCount * sizeof(std::int32_t);
  std::size_t k = 0, discarded = stageEnd;
  constexpr std::size_t kChunk = std::size_t(2) << 20;
  forEachFinestRun(layout, a.dims,
                   [&](std::size_t row, std::size_t x0, std::size_t width, std::size_t, std::size_t w) {
                     const double* x = data + row + x0;
                     for (std::size_t i = 0; i < width; ++i, ++k) {
                       const std::int32_t v = std::int32_t(std::lround(x[i] * weights[w] * scale));
                       std::memcpy(bytes + k * sizeof(v), &v, sizeof(v));
                     }
                   },
                   [&](std::size_t read) {
                     const std::size_t readBytes = read * sizeof(double);
                     if (readBytes >= discarded + kChunk || read == a.size()) {
                       util::discardPages(bytes + discarded, readBytes - discarded);
                       discarded = readBytes;
                     }
                   });
  // Then scattered into the channel's band order.
  q.channels.resize(finest + 1);
  std::vector<std::int32_t>& out = q.channels[finest];
  out.resize(finestCount);
  k = 0;
  forEachFinestRun(layout, a.dims,
                   [&](std::size_t, std::size_t, std::size_t width, std::size_t at, std::size_t) {
                     std::memcpy(out.data() + at, bytes + k * sizeof(std::int32_t), width * sizeof(std::int32_t));
                     k += width;
                   },
                   [](std::size_t) {});
  mallat = {};
  return q;
}

double dequantizationStep(int bits, double coeffMin, double coeffMax) {
  return std::max(std::abs(coeffMin), std::abs(coeffMax)) / std::ldexp(1.0, bits - 1);
}

void dequantizeChannel(const std::vector<std::int32_t>& q, std::size_t channel, const wavelet::ChannelLayout& layout,
                       const std::vector<double>& weights, const std::vector<std::uint32_t>& bandOf, int bits,
                       double coeffMin, double coeffMax, std::vector<double>& flat) {
  const double step = dequantizationStep(bits, coeffMin, coeffMax);
  for (std::size_t i = layout.channelBegin(channel), o = 0; i < layout.channelEnd(channel); ++i, ++o)
    flat[i] = double(q[o]) * step / weights[bandOf[i]];
}

} // namespace splinewave::codec
