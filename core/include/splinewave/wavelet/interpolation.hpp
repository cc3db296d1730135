// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Samples ↔ B-spline coefficients on the finest level (paper §5.1: "precompute an
/// interpolation problem"). Sample i of n + 1 sits on knot u_i = i / n; the n + k − 1
/// coefficients of the order-k clamped spline are fixed by the n + 1 interpolation conditions
/// plus k − 2 not-a-knot conditions (the (k−1)-th derivative is continuous at the first
/// ⌈(k−2)/2⌉ and last ⌊(k−2)/2⌋ interior knots), which keep the O(hᵏ) accuracy of the spline
/// up to the boundary. Solved by a banded LU per axis, linear time.
#include "splinewave/grid/nd_array.hpp"
#include "splinewave/wavelet/banded.hpp"

#include <memory>

namespace splinewave::wavelet {

/// The interpolation system of order \p order with \p intervals intervals (n ≥ k − 1 required
/// for the not-a-knot conditions to be independent; n ≥ 1 for k = 2).
struct InterpolationOperator {
  int order = 0;
  std::size_t intervals = 0;
  BandedRows system;       ///< (n+k−1)², rows: sample 0, left conditions, samples 1…n−1, right conditions, sample n
  BandedRows collocation;  ///< (n+1) × (n+k−1): B_t(u_i), coefficients → samples
  BandedLU factor;
  std::size_t leftConditions = 0, rightConditions = 0;
};

/// Builds (uncached) the operator; throws InvalidArgument if n is too small for the order.
InterpolationOperator buildInterpolationOperator(int order, std::size_t intervals);
/// Cached per (order, intervals), thread-safe.
std::shared_ptr<const InterpolationOperator> interpolationOperator(int order, std::size_t intervals);

/// Coefficients (dims n_a + k − 1) of the tensor-product spline interpolating \p samples
/// (dims n_a + 1) on the knots, axis by axis.
grid::NdArray interpolateSamples(const grid::NdArray& samples, int order);

/// The spline's values at the knots (dims n_a + 1) from its coefficients (dims n_a + k − 1):
/// the inverse of interpolateSamples.
grid::NdArray evaluateAtKnots(const grid::NdArray& coefficients, int order);

} // namespace splinewave::wavelet
