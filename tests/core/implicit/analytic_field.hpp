// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Analytic test fields for the implicit reconstructions: an isotropic Gaussian sampled on a grid
// (its level sets are exact circles / spheres) and the interpolating B-spline of the samples.
#include "splinewave/grid/nd_array.hpp"
#include "splinewave/wavelet/bspline_field.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <cmath>
#include <vector>

namespace splinewave::test {

struct GaussianField {
  std::vector<double> center;
  double sigma = 10.0;
  grid::NdArray samples;
  wavelet::BSplineField field;

  double value(const double* x) const {
    double r2 = 0.0;
    for (std::size_t a = 0; a < center.size(); ++a) r2 += (x[a] - center[a]) * (x[a] - center[a]);
    return std::exp(-r2 / (2.0 * sigma * sigma));
  }
  /// Radius of the exact level set f = τ.
  double radius(double tau) const { return sigma * std::sqrt(-2.0 * std::log(tau)); }
  /// Distance of \p x from the center.
  double distance(const double* x) const {
    double r2 = 0.0;
    for (std::size_t a = 0; a < center.size(); ++a) r2 += (x[a] - center[a]) * (x[a] - center[a]);
    return std::sqrt(r2);
  }
};

/// exp(−|x − center|² / (2σ²)) sampled at the integer points of \p dims, with its cubic
/// interpolating spline (finest level of the wavelet transform).
inline GaussianField gaussianField(const std::vector<std::size_t>& dims, std::vector<double> center, double sigma) {
  GaussianField g;
  g.center = std::move(center);
  g.sigma = sigma;
  g.samples = grid::NdArray(dims);
  std::vector<std::size_t> idx(dims.size(), 0);
  for (std::size_t n = 0; n < g.samples.size(); ++n) {
    std::size_t rest = n;
    double x[8];
    for (std::size_t a = 0; a < dims.size(); ++a) x[a] = double(rest % dims[a]), rest /= dims[a];
    g.samples.data[n] = g.value(x);
  }
  const wavelet::TransformPlan plan = wavelet::planTransform(dims, 4);
  g.field = wavelet::fieldAtLevel(wavelet::forwardTransform(g.samples, plan), plan, plan.layout.levels);
  return g;
}

} // namespace splinewave::test
