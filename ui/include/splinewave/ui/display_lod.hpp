// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Screen-space level of detail for drawing adaptive terrain meshes. The reconstruction's mesh
/// at a small ε (1–2 m on the sample DEM) has about as many triangles as samples — more than
/// the viewport has pixels — and Mesa's software renderer needs 70–300 ms to draw 260k of them,
/// which would stall the GUI thread. So the viewport draws a display mesh: the true mesh when it
/// fits a triangle budget (about one triangle per 4 device pixels, at most
/// kMaxDisplayTriangles), else the core's one-shot point insertion (paper §4.2) on the
/// reconstruction's samples, worst cell first up to the budget — or with the threshold of half
/// a pixel on screen if that needs fewer triangles. Its true vertical error is measured against
/// the samples and reported in pixels. Statistics keep reporting the true mesh's counts.
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/lattice_values.hpp"
#include "splinewave/mesh/quadtree_triangulation.hpp"
#include "splinewave/mesh/tri_mesh.hpp"

#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace splinewave::ui {

/// At most this many triangles are drawn for a terrain mesh (≈ 25 ms solid, 45 ms with edges
/// on llvmpipe, measured by tests/ui/display_lod_test.cpp).
inline constexpr std::size_t kMaxDisplayTriangles = 80'000;
/// The budget never goes below this (tiny viewports).
inline constexpr std::size_t kMinDisplayTriangles = 20'000;

/// How finely the viewport can show detail, captured when a job is submitted.
struct DisplayDetail {
  double pixelsPerUnit = 0; ///< device pixels per local (world) unit at the camera's focal point; 0: unknown
  std::size_t triangleBudget = kMaxDisplayTriangles;
  /// Triangles drawn at most for a volume isosurface (isosurface_display.hpp): unlimited unless
  /// the viewport renders interactively on a software rasteriser (Mesa llvmpipe / softpipe),
  /// where millions of triangles take seconds per frame.
  std::size_t isosurfaceBudget = std::numeric_limits<std::size_t>::max();
  bool operator==(const DisplayDetail&) const = default;
};

/// The budget of a viewport of \p devicePixels: one triangle per 4 pixels, clamped to
/// [kMinDisplayTriangles, kMaxDisplayTriangles].
std::size_t displayTriangleBudget(double devicePixels);

/// What to draw for a terrain mesh.
struct DisplayMesh {
  std::shared_ptr<const mesh::TriMesh> mesh; ///< the true mesh when it fits the budget
  bool simplified = false;                    ///< mesh is a coarser display mesh
  double maxError = 0;    ///< vertical error of mesh against the samples (data units; 0 unsimplified)
  double errorPixels = 0; ///< maxError on screen at the detail's scale (0 if unknown)
};

/// The display mesh of \p trueMesh (sample-index points (x, y, f), made on the 2-D grid
/// \p samples with \p constraints), for heights drawn at \p exaggeration local units per data
/// unit and \p detail. Null \p trueMesh gives an empty DisplayMesh.
DisplayMesh terrainDisplayMesh(const std::shared_ptr<const mesh::TriMesh>& trueMesh, const grid::Grid& samples,
                               const std::vector<constraint::Polyline>& constraints, double exaggeration,
                               const DisplayDetail& detail);
/// The same for a true mesh of \p trueTriangles triangles not built yet (the display mesh needs
/// only the samples): mesh stays null when the true mesh fits the budget. So the display mesh can
/// be made while another thread builds the true mesh.
DisplayMesh terrainDisplayMesh(std::size_t trueTriangles, const grid::Grid& samples,
                               const std::vector<constraint::Polyline>& constraints, double exaggeration,
                               const DisplayDetail& detail);

/// The vertical error (data units) of lattice \p triangles drawn at \p heights against the valid
/// samples of the 2-D grid \p samples on the same lattice: an earlier progressive step's
/// triangles shown at the current channel's heights. Throws InvalidArgument for another lattice.
double latticeDisplayError(const std::vector<mesh::LatticeTriangle>& triangles, const mesh::LatticeValues& heights,
                           const grid::Grid& samples);

} // namespace splinewave::ui
