// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The continuous function the implicit reconstructions search on, straight from samples (paper
/// §5.1: "precompute an interpolation problem to get the appropriate coefficients c⁰").
#include "splinewave/grid/nd_array.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

namespace splinewave::implicit {

/// The order-\p order B-spline interpolating \p samples (any rank, every extent ≥ 2) at the
/// sample sites — the finest level of wavelet::forwardTransform's plan (same padding and
/// not-a-knot interpolation), without the decomposition: field.value(i, j, …) = sample (i, j, …)
/// up to rounding. Throws InvalidArgument for sizes the order cannot interpolate.
wavelet::BSplineField interpolatingField(const grid::NdArray& samples, int order = 4);

} // namespace splinewave::implicit
