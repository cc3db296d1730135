// SPDX-License-Identifier: AGPL-3.0-or-later
// Eq. (8) quantisation with per-band weights (paper §3.2, Table 2 weightArr / min / maxValue).
#include "splinewave/codec/quantizer.hpp"

#include "splinewave/wavelet/operators.hpp"

#include <algorithm>
#include <cmath>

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
  const grid::NdArray& a = mallat.coefficients;
  return quantizeRuns(layout.channelCount(), layout, bits, rangeScale, [&](auto&& f) {
    std::size_t channel = 0, at = 0;
    wavelet::forEachBand(mallat.layout, [&](std::size_t c, std::size_t w, const wavelet::BandBox& box) {
      if (c != channel) channel = c, at = 0;
      wavelet::forEachBoxRun(a.dims, box, [&](std::size_t off, std::size_t n) {
        f(c, at, weights[w], a.data.data() + off, n);
        at += n;
      });
    });
  });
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
