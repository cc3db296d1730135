// SPDX-License-Identifier: AGPL-3.0-or-later
// Coefficients whose basis functions vanish at every original sample (support beyond the last
// sample of some axis, inside the padding of sample_transform.cpp).
#include "splinewave/compress/unsampled_coefficients.hpp"

#include "splinewave/oracle/local_oracle.hpp"
#include "splinewave/wavelet/channel_layout.hpp"

#include <cstdint>

namespace splinewave::compress {

std::vector<std::uint8_t> unsampledCoefficients(const wavelet::TransformPlan& plan) {
  const wavelet::ChannelLayout layout(plan.layout);
  const oracle::SupportBoxes boxes(plan.layout, plan.finestIntervals());
  const std::size_t rank = plan.layout.rank();
  std::vector<std::uint8_t> out(layout.size(), 0);
  std::vector<double> lo(rank), hi(rank);
  for (std::size_t i = 0; i < out.size(); ++i) {
    boxes.box(i, lo.data(), hi.data());
    for (std::size_t a = 0; a < rank; ++a)
      if (lo[a] >= double(plan.sampleDims[a] - 1)) {
        out[i] = 1;
        break;
      }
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
