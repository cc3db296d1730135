// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Smooth filling of no-data cells, so that holes (sea in a DEM, outside-the-scan in a volume)
/// do not create large wavelet coefficients around them.
#include "splinewave/grid/grid.hpp"

namespace splinewave::grid {

/// Replaces the value of every cell flagged in g.noData by a smooth continuation of the known
/// values; known cells and the mask itself are left unchanged (the mask stays in g.noData so
/// that no-data can be restored on output). Works for any rank in O(size · 2^rank) time: a
/// push–pull pyramid (known values averaged down by 2 per axis until no hole is left, then
/// interpolated multilinearly back up, each level keeping its fully known cells) with a few
/// Gauss–Seidel sweeps of the discrete Laplace equation over the not-fully-known cells of every
/// level on the way up (more on coarse levels, a cascadic multigrid), so the fill is close to
/// the harmonic continuation: linear fields are reproduced to ~1e-5 away from the grid
/// boundary, where the fill has zero normal derivative. A grid whose cells are all no-data is filled with 0. No-op when g.noData
/// is empty. Precondition: g.values.size() == g.size() and g.noData empty or of that size.
void fillNoData(Grid& g);

} // namespace splinewave::grid
