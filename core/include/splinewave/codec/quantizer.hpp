// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Quantisation of the channel-ordered coefficient vector (paper §3.2, eq. 8):
///   q = round(2^(n−1) · w_b · c / S),
/// where w_b is the band's weight (Table 2 "weightArr": the L2 norm of a typical basis function
/// of band b, so equal integer steps cost equal L2 error in every band) and S = max |w_b c|
/// (Table 2 min/maxValue), which maps every weighted coefficient into [−1, 1].
#include "splinewave/wavelet/channel_layout.hpp"
#include "splinewave/wavelet/mallat_pyramid.hpp"

#include <cstdint>
#include <vector>

namespace splinewave::codec {

/// Band weights: entry 0 for the coarse channel, then level j band b at 1 + j(2^D − 1) + b − 1.
/// w = sqrt(mean of the diagonal of the band's Kronecker Gram matrix).
std::vector<double> bandWeights(const wavelet::PyramidLayout& layout);

/// Index into bandWeights() of every flat coefficient position (Fig. 7 order).
std::vector<std::uint32_t> bandOfCoefficient(const wavelet::ChannelLayout& layout);

struct QuantizedChannels {
  std::vector<std::vector<std::int32_t>> channels; ///< Fig. 7 channels
  double coeffMin = 0, coeffMax = 0;               ///< range of w · c
};

/// Quantises \p flat (Fig. 7 vector) with \p bits (2…31). \p rangeScale ≥ 1 widens the
/// quantiser range [coeffMin, coeffMax] (and so the step) continuously, for rate and PSNR
/// control finer than whole bits; the widened range is what the header stores.
QuantizedChannels quantize(const std::vector<double>& flat, const wavelet::ChannelLayout& layout,
                           const std::vector<double>& weights, int bits, double rangeScale = 1.0);
/// quantize() of the Fig. 7 vector of \p mallat (flattenMallat()), read from the Mallat array:
/// the same integers without a flat copy or a band index per coefficient.
QuantizedChannels quantize(const wavelet::MallatPyramid& mallat, const wavelet::ChannelLayout& layout,
                           const std::vector<double>& weights, int bits, double rangeScale = 1.0);
/// The same integers, consuming \p mallat: the finest channel is quantised in the array's memory
/// order and the pages already read are given back as it goes (util::discardPages), so the
/// float64 array and the int32 channels are never both whole — about 8 bytes a coefficient at
/// the peak instead of 12. \p mallat is empty on return.
QuantizedChannels quantizeConsuming(wavelet::MallatPyramid&& mallat, const wavelet::ChannelLayout& layout,
                                    const std::vector<double>& weights, int bits, double rangeScale = 1.0);

/// The value of one integer step in weighted units: max(|coeffMin|, |coeffMax|) / 2^(bits − 1);
/// a coefficient of band b is q · step / w_b.
double dequantizationStep(int bits, double coeffMin, double coeffMax);

/// Dequantises channel \p channel of \p q into \p flat (the channel's range of the Fig. 7 vector).
void dequantizeChannel(const std::vector<std::int32_t>& q, std::size_t channel, const wavelet::ChannelLayout& layout,
                       const std::vector<double>& weights, const std::vector<std::uint32_t>& bandOf, int bits,
                       double coeffMin, double coeffMax, std::vector<double>& flat);

} // namespace splinewave::codec
