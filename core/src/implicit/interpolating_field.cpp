// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.1: the interpolation problem for the coefficients c⁰ of eqs. 11, 12 (linear time,
// banded per axis), on the padded domain of the wavelet transform.
#include "splinewave/implicit/interpolating_field.hpp"

#include "splinewave/wavelet/interpolation.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

namespace splinewave::implicit {

wavelet::BSplineField interpolatingField(const grid::NdArray& samples, int order) {
  const wavelet::TransformPlan plan = wavelet::planTransform(samples.dims, order);
  const std::vector<std::size_t> n = plan.finestIntervals();
  return wavelet::BSplineField(order, n, wavelet::interpolateSamples(wavelet::padSamples(samples, plan), order), n);
}

} // namespace splinewave::implicit
