// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Adaptive tetrahedra of volumes (paper §4.2, octree point insertion, then the conforming
/// octree-cell split or TetGen), progressive or one shot, with the true errors.
#include "splinewave/app/report.hpp"
#include "splinewave/app/settings.hpp"
#include "splinewave/app/source.hpp"
#include "splinewave/mesh/tet_mesh.hpp"

#include <limits>

namespace splinewave::app {

/// The adaptive tetrahedral mesh of a 3-D source after its steps used (constraints from the
/// stream plus \p geojsonPath); fills epsilon, steps (progressive), max_error, rms_error,
/// samples_checked, tetrahedralization, kept_vertices, constraint_polylines and timings.
/// Throws InvalidSetting for a progressive budget.
/// \p isovalue (not NaN): one shot, the octree also refines until every sample lies on its side
/// of τ (regions and interior volumes).
mesh::TetMesh buildVolumeMesh(const Source& source, const MeshSettings& settings, const std::string& geojsonPath,
                              Report& report, double isovalue = std::numeric_limits<double>::quiet_NaN());

/// The same mesh without error statistics from a function alone (one shot): \p field on a grid
/// of \p dims samples with \p levels transform levels; \p range for a relative threshold.
mesh::TetMesh volumeMesh(const wavelet::BSplineField& field, const std::vector<std::size_t>& dims, int levels,
                         const MeshSettings& settings, double range,
                         double isovalue = std::numeric_limits<double>::quiet_NaN());

} // namespace splinewave::app
