// SPDX-License-Identifier: AGPL-3.0-or-later
// The interpolating field equals the samples at the sample sites and the wavelet transform's
// finest level everywhere.
#include "splinewave/implicit/interpolating_field.hpp"

#include "splinewave/implicit/grid_isosurface.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace splinewave::implicit {
namespace {

TEST(InterpolatingField, EqualsTheSamplesAndTheFinestWaveletLevel) {
  grid::NdArray samples({13, 10, 11});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 255.0);
  for (double& v : samples.data) v = std::round(u(rng));
  const auto field = interpolatingField(samples);
  const grid::NdArray atSamples = latticeValues(field, samples.dims);
  double worst = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) worst = std::max(worst, std::abs(atSamples.data[i] - samples.data[i]));
  EXPECT_LT(worst, 1e-9);
  const auto plan = wavelet::planTransform(samples.dims, 4);
  const auto reference = wavelet::fieldAtLevel(wavelet::forwardTransform(samples, plan), plan, plan.layout.levels);
  for (int trial = 0; trial < 50; ++trial) {
    const double x[3] = {12.0 * (trial % 7) / 7.0 + 0.3, 9.0 * (trial % 5) / 5.0 + 0.2, 10.0 * (trial % 3) / 3.0 + 0.1};
    EXPECT_NEAR(field.value(x), reference.value(x), 1e-8);
  }
}

} // namespace
} // namespace splinewave::implicit
