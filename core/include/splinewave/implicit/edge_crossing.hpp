// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The crossing of f = τ on one mesh edge (paper §5.1, "binary search along the edge"): on the
/// continuous B-spline by a bracketed search, or by linear interpolation of the vertex values.
/// Classification convention of the whole namespace: a vertex is interior when f > τ, exterior
/// otherwise (f == τ is exterior), so an edge is crossed exactly when its ends differ.
#include "splinewave/implicit/method.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <span>

namespace splinewave::implicit {

/// True when value \p f is interior to the isovalue \p tau (f > τ).
inline bool isInterior(double f, double tau) { return f > tau; }

/// Edge parameter t ∈ [0, 1] of the point p0 + t (p1 − p0) where the linear interpolant of the
/// end values \p f0, \p f1 equals \p tau (clamped; 0.5 if f0 == f1).
double linearCrossing(double f0, double f1, double tau);

/// Edge parameter t ∈ [0, 1] of a point where f(p0 + t (p1 − p0)) = τ on the continuous
/// B-spline \p field (points of size field.rank(), sample-index coordinates). The caller
/// classifies the ends: \p interior0 is whether p0 is interior (then p1 is taken as exterior, and
/// vice versa). Safeguarded Newton on the directional derivative from valueAndGradient, inside a
/// bisection bracket that keeps h(lo) > 0 ≥ h(hi) for h = ±(f − τ); stops when the bracket or the
/// step is below kCrossingTolerance. If the field disagrees with the classification at an end
/// (e.g. rounding), the search still returns a point of the bracket — never leaves [0, 1].
double bsplineCrossing(const wavelet::BSplineField& field, std::span<const double> p0,
                       std::span<const double> p1, bool interior0, double tau);

} // namespace splinewave::implicit
