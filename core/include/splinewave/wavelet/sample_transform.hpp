// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Samples of any size ↔ wavelet pyramid. A grid of N_a samples per axis is padded smoothly to
/// n_M + 1 samples (n_M = n_0 · 2^M ≥ N_a − 1) by odd reflection (value and slope continuous),
/// interpolated by the finest-level spline (interpolation.hpp), and decomposed (pyramid.hpp).
/// Back: reconstruct to any level s, evaluate the spline at the original sample sites and so
/// crop exactly. Sample i of axis a sits at u = i / n_{M,a}; the vertex lattice of level s is
/// every 2^(M−s)-th sample.
#include "splinewave/grid/nd_array.hpp"
#include "splinewave/wavelet/bspline_field.hpp"
#include "splinewave/wavelet/mallat_pyramid.hpp"
#include "splinewave/wavelet/pyramid.hpp"

#include <functional>
#include <span>

#include <vector>

namespace splinewave::wavelet {

struct TransformPlan {
  std::vector<std::size_t> sampleDims; ///< N_a of the data (every axis has N_a ≥ 2)
  PyramidLayout layout;                ///< order, M, n_0 per axis
  /// n_M per axis.
  std::vector<std::size_t> finestIntervals() const;
  /// Padded sample dims n_M + 1.
  std::vector<std::size_t> paddedDims() const;
};

/// The default number of levels: the largest M (≤ 30) for which every axis keeps
/// n_0 ≥ max(2, k − 1) coarse intervals and the padded grid has at most 10 % more samples
/// (else the M with the least padding). 403 × 344 → M = 5, 181 × 217 × 181 → M = 3.
int defaultLevels(const std::vector<std::size_t>& sampleDims, int order);

/// Plans the transform of \p sampleDims (all ≥ 2) with order k and M = \p levels (−1: default).
/// Throws InvalidArgument for order < 2 or > 12, levels > 30, or a size the order cannot
/// interpolate.
TransformPlan planTransform(const std::vector<std::size_t>& sampleDims, int order, int levels = -1);

/// Pads samples to plan.paddedDims() by repeated odd reflection at the high end of each axis
/// (in \p samples' own storage when it is moved in).
grid::NdArray padSamples(grid::NdArray samples, const TransformPlan& plan);

/// Samples (dims plan.sampleDims) → pyramid. Move the samples in when they are not needed
/// afterwards: each stage then frees its input (samples, padded, interpolant decomposed in place).
Pyramid forwardTransform(grid::NdArray samples, const TransformPlan& plan);

/// forwardTransform() in one array: \p fill writes the samples (plan.sampleDims, axis 0
/// fastest) into the span it is given; padding, interpolation and every decomposition level then
/// run in place in the array of the finest coefficients (dims scalingDims(M)), which becomes the
/// Mallat array. Bit for bit forwardTransform()'s coefficients, at 8 bytes a coefficient plus a
/// copy of c_{M−1} (1 / 2^D of it) instead of several arrays of the grid's size.
MallatPyramid forwardTransformInPlace(const TransformPlan& plan, const std::function<void(std::span<double>)>& fill);

/// The continuous function of level \p level (channels 0 … level), in sample coordinates.
BSplineField fieldAtLevel(const Pyramid& pyramid, const TransformPlan& plan, int level);

/// Values at the original sample sites (dims plan.sampleDims) of the level-\p level function.
grid::NdArray inverseTransform(const Pyramid& pyramid, const TransformPlan& plan, int level);
/// \p field evaluated at the samples of \p plan (sample i at x = i on every axis).
grid::NdArray evaluateAtSamples(const BSplineField& field, const TransformPlan& plan);

} // namespace splinewave::wavelet
