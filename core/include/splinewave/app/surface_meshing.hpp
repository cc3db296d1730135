// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Adaptive triangles of parametric surfaces (paper §4.3, dims {nu, nv, 3}, components x, y, z)
/// with the true 3-D errors.
#include "splinewave/app/report.hpp"
#include "splinewave/app/settings.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/parametric/surface_insertion.hpp"

namespace splinewave::app {

/// The adaptive mesh of \p surface: ε = settings.epsilon (data units) or epsilon_rel (default
/// 0.005) × the bounding-box diagonal; fills epsilon, diagonal, full_grid_triangles, max_error
/// and rms_error (3-D distance at every (u, v) sample). Throws InvalidSetting for a budget.
parametric::SurfaceMesh meshSurface(const grid::Grid& surface, const MeshSettings& settings, Report& report);

} // namespace splinewave::app
