// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// ‖f‖²_{L2([0,1]^D)} of a B-spline function by Gauss–Legendre quadrature on every knot interval
/// (k points per axis and interval: exact for the degree 2k − 2 polynomial pieces of f²) — an
/// evaluation-only check of the energy eq. (5) computes from Gram matrices.
#include "splinewave/wavelet/bspline_field.hpp"

namespace splinewave::wavelet {

/// ∫ f(u)² du over the unit domain of \p field (its padded sample domain). Works slab by slab
/// along the last axis so that at most \p maxLatticePoints values are held at once.
double squaredNormByQuadrature(const BSplineField& field, std::size_t maxLatticePoints = std::size_t(1) << 24);

} // namespace splinewave::wavelet
