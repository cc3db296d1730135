// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Level of detail for drawing volume isosurfaces (the companion of display_lod.hpp for
/// terrain). The MRI's B-spline isosurface has millions of triangles, which Mesa's software
/// renderer needs seconds to draw on the GUI thread. When an isosurface has more triangles than
/// the viewport's isosurface budget — set only when it renders interactively on a software
/// rasteriser (DisplayDetail::isosurfaceBudget) — the viewport draws a display surface instead: the same B-spline field
/// evaluated on every s-th sample of each axis and contoured there (marching tetrahedra, linear
/// on that coarser lattice), with the smallest stride s that fits the budget. Statistics and
/// exports keep the true surface; only the drawing is coarser.
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/ui/display_lod.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace splinewave::ui {

/// What to draw for an isosurface f = \p tau of \p field (sample-index coordinates, grid
/// \p dims, three axes): \p trueMesh itself when it fits detail.isosurfaceBudget (simplified =
/// false), else the display surface of the smallest stride s ≥ 2 whose triangle count fits
/// (simplified = true, maxError = 0: not measured). \p stride, if given, receives s (1 for the
/// true mesh). A null \p trueMesh gives an empty DisplayMesh.
DisplayMesh isosurfaceDisplayMesh(const std::shared_ptr<const mesh::TriMesh>& trueMesh, const wavelet::BSplineField& field,
                                  const std::vector<std::size_t>& dims, double tau, const DisplayDetail& detail,
                                  std::size_t* stride = nullptr);

} // namespace splinewave::ui
