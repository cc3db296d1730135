// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Adaptive line segments of curves (paper §4.1): a 1-D grid (y-distance) or a parametric
/// curve (dims {n, 2|3} with components; chord distance), with the true errors.
#include "splinewave/app/geometry_output.hpp"
#include "splinewave/app/report.hpp"
#include "splinewave/app/settings.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/curve_insertion.hpp"

namespace splinewave::app {

/// ε in data units for \p curve: settings.epsilon, or epsilon_rel (default 0.005) × the value
/// range (a 1-D curve) or × the bounding-box diagonal of the points (a parametric curve).
/// Throws InvalidSetting for an element budget (curves have none).
double curveEpsilon(const grid::Grid& curve, const MeshSettings& settings);

/// The adaptive polyline of \p curve (a Curve or ParametricCurve grid; 1-D grids of shape
/// {n, 1, …} too); fills epsilon, segments, max_error and rms_error (the distance insertion
/// uses, over every sample).
mesh::CurveInsertion meshCurve(const grid::Grid& curve, const MeshSettings& settings, Report& report);

/// Writes the adaptive polyline \p c of \p curve to \p path in world coordinates: a 1-D curve
/// as (x = i · spacing + origin, f, 0), a parametric curve as its points.
GeometryCounts writeCurve(const std::string& path, const grid::Grid& curve, const mesh::CurveInsertion& c);

} // namespace splinewave::app
