// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The volume between one triangle of a cut surface and the curved level set f = τ it
/// approximates (issue 14: "make each cut tetrahedron's volume exact to the spline"): the
/// integral of the height of the level set over the triangle, measured along its normal.
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>

namespace splinewave::implicit {

/// ∫ δ dA over the triangle (\p a, \p b, \p c), whose corners lie on f = τ of \p field (rank 3):
/// δ(x) is the signed distance from x along the triangle's unit normal n — taken on the side of
/// \p towardExterior (a direction from the interior f > τ to the exterior) — to the level set,
/// positive where the interior reaches beyond the triangle. δ is found by Newton steps on
/// f(x + δ n) = τ (kept within the triangle's longest edge) at the three edge midpoints, and
/// integrated by the edge-midpoint rule (exact when δ is quadratic over the triangle, i.e. up to
/// third-order terms in the triangle's size). Adding it to the interior volume of the linear
/// cut (and subtracting it from the exterior) gives the volumes of the B-spline's level set.
/// Returns 0 for a degenerate triangle.
double levelSetHeightIntegral(const wavelet::BSplineField& field, double tau, const std::array<double, 3>& a,
                              const std::array<double, 3>& b, const std::array<double, 3>& c,
                              const std::array<double, 3>& towardExterior);

} // namespace splinewave::implicit
