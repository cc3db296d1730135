// SPDX-License-Identifier: AGPL-3.0-or-later
// Coefficients whose basis functions vanish at every original sample (support beyond the last
// sample of some axis, inside the padding of sample_transform.cpp).
#include "splinewave/compress/unsampled_coefficients.hpp"

#include "splinewave/oracle/local_oracle.hpp"
#include "splinewave/wavelet/channel_layout.hpp"

#include <algorithm>
#include <cstdint>

namespace splinewave::compress {

namespace {

/// Marks [begin, begin + Π dims) of \p out where some axis index is flagged in \p axisFlags
/// (separable: the support box is a product of per-axis intervals).
void markBand(std::vector<std::uint8_t>& out, std::size_t begin, const std::vector<std::size_t>& dims,
              const std::vector<std::vector<std::uint8_t>>& axisFlags) {
  const std::size_t rank = dims.size();
  std::vector<std::size_t> idx(rank, 0);
  const std::size_t d0 = dims[0];
  const std::size_t rows = grid::NdArray::count(dims) / d0;
  for (std::size_t r = 0; r < rows; ++r) {
    std::uint8_t outer = 0;
    for (std::size_t a = 1; a < rank; ++a) outer |= axisFlags[a][idx[a]];
    std::uint8_t* row = out.data() + begin + r * d0;
    if (outer) std::fill(row, row + d0, std::uint8_t(1));
    else
      for (std::size_t x = 0; x < d0; ++x) row[x] = axisFlags[0][x];
    for (std::size_t a = 1; a < rank; ++a) {
      if (++idx[a] < dims[a]) break;
      idx[a] = 0;
    }
  }
}

} // namespace

std::vector<std::uint8_t> unsampledCoefficients(const wavelet::TransformPlan& plan) {
  const wavelet::PyramidLayout& pl = plan.layout;
  const wavelet::ChannelLayout layout(pl);
  const oracle::SupportBoxes boxes(pl, plan.finestIntervals());
  const std::size_t rank = pl.rank();
  // Per axis, level and kind: which 1-D basis functions start at or after the last sample.
  auto axisFlags = [&](std::size_t axis, int level, bool wavelet) {
    const auto& iv = boxes.axisIntervals(axis, level, wavelet);
    std::vector<std::uint8_t> f(iv.size());
    const double last = double(plan.sampleDims[axis] - 1);
    for (std::size_t i = 0; i < iv.size(); ++i) f[i] = iv[i].lo >= last ? 1 : 0;
    return f;
  };
  std::vector<std::uint8_t> out(layout.size(), 0);
  std::vector<std::vector<std::uint8_t>> flags(rank);
  for (std::size_t a = 0; a < rank; ++a) flags[a] = axisFlags(a, 0, false);
  markBand(out, 0, pl.scalingDims(0), flags);
  for (int j = 0; j < pl.levels; ++j)
    for (std::size_t b = 1; b <= pl.bandCount(); ++b) {
      for (std::size_t a = 0; a < rank; ++a) flags[a] = axisFlags(a, j, (b >> a) & 1);
      markBand(out, layout.bandBegin(j, b), pl.bandDims(j, b), flags);
    }
  return out;
}

std::size_t zeroUnsampledCoefficients(std::vector<double>& flat, const wavelet::TransformPlan& plan) {
  const std::vector<std::uint8_t> unsampled = unsampledCoefficients(plan);
  std::size_t count = 0;
  for (std::size_t i = 0; i < flat.size(); ++i)
    if (unsampled[i]) flat[i] = 0.0, ++count;
  return count;
}

} // namespace splinewave::compress
