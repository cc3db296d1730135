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

/// Calls row(r, idx, outer) for every axis-0 row r of a band of \p dims (idx its multi-index,
/// idx[0] = 0), outer = whether its index on some axis ≥ 1 is flagged in \p axisFlags (separable:
/// the support box is a product of per-axis intervals).
template <class Row>
void forEachRow(const std::vector<std::size_t>& dims, const std::vector<std::vector<std::uint8_t>>& axisFlags, Row&& row) {
  const std::size_t rank = dims.size();
  std::vector<std::size_t> idx(rank, 0);
  const std::size_t rows = grid::NdArray::count(dims) / dims[0];
  for (std::size_t r = 0; r < rows; ++r) {
    std::uint8_t outer = 0;
    for (std::size_t a = 1; a < rank; ++a) outer |= axisFlags[a][idx[a]];
    row(r, idx, outer != 0);
    for (std::size_t a = 1; a < rank; ++a) {
      if (++idx[a] < dims[a]) break;
      idx[a] = 0;
    }
  }
}

/// Calls f(level, band, dims, axisFlags) for the coarse array (level −1, band 0) and every band,
/// in Fig. 7 order, with per axis the flags of the 1-D basis functions that start at or after
/// the last sample.
template <class F>
void forEachBandFlags(const wavelet::TransformPlan& plan, F&& f) {
  const wavelet::PyramidLayout& pl = plan.layout;
  const oracle::SupportBoxes boxes(pl, plan.finestIntervals());
  const std::size_t rank = pl.rank();
  auto axisFlags = [&](std::size_t axis, int level, bool wavelet) {
    const auto& iv = boxes.axisIntervals(axis, level, wavelet);
    std::vector<std::uint8_t> flags(iv.size());
    const double last = double(plan.sampleDims[axis] - 1);
    for (std::size_t i = 0; i < iv.size(); ++i) flags[i] = iv[i].lo >= last ? 1 : 0;
    return flags;
  };
  std::vector<std::vector<std::uint8_t>> flags(rank);
  for (std::size_t a = 0; a < rank; ++a) flags[a] = axisFlags(a, 0, false);
  f(-1, std::size_t(0), pl.scalingDims(0), flags);
  for (int j = 0; j < pl.levels; ++j)
    for (std::size_t b = 1; b <= pl.bandCount(); ++b) {
      for (std::size_t a = 0; a < rank; ++a) flags[a] = axisFlags(a, j, (b >> a) & 1);
      f(j, b, pl.bandDims(j, b), flags);
    }
}

} // namespace

std::vector<std::uint8_t> unsampledCoefficients(const wavelet::TransformPlan& plan) {
  const wavelet::ChannelLayout layout(plan.layout);
  std::vector<std::uint8_t> out(layout.size(), 0);
  forEachBandFlags(plan, [&](int level, std::size_t band, const std::vector<std::size_t>& dims,
                             const std::vector<std::vector<std::uint8_t>>& flags) {
    const std::size_t begin = level < 0 ? 0 : layout.bandBegin(level, band), d0 = dims[0];
    forEachRow(dims, flags, [&](std::size_t r, const std::vector<std::size_t>&, bool outer) {
      std::uint8_t* row = out.data() + begin + r * d0;
      if (outer) std::fill(row, row + d0, std::uint8_t(1));
      else
        for (std::size_t x = 0; x < d0; ++x) row[x] = flags[0][x];
    });
  });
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

namespace splinewave::compress {

std::size_t zeroUnsampledCoefficients(wavelet::MallatPyramid& mallat, const wavelet::TransformPlan& plan) {
  grid::NdArray& c = mallat.coefficients;
  std::size_t count = 0;
  forEachBandFlags(plan, [&](int level, std::size_t band, const std::vector<std::size_t>& dims,
                             const std::vector<std::vector<std::uint8_t>>& flags) {
    const wavelet::BandBox box = wavelet::mallatBandBox(plan.layout, level, band);
    forEachRow(dims, flags, [&](std::size_t, const std::vector<std::size_t>& idx, bool outer) {
      std::size_t off = 0;
      for (std::size_t a = c.rank(); a-- > 0;) off = off * c.dims[a] + box.lo[a] + idx[a];
      double* row = c.data.data() + off;
      for (std::size_t x = 0; x < dims[0]; ++x)
        if (outer || flags[0][x]) row[x] = 0.0, ++count;
    });
  });
  return count;
}

} // namespace splinewave::compress
