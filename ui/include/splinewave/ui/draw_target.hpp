// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Where the viewport will draw a result (its frame, value range and on-screen detail, taken on
/// the GUI thread when a job is submitted), and the viewport geometry of a mesh prepared for it
/// on a worker thread: a terrain mesh larger than the triangle budget becomes its display mesh
/// (display_lod.hpp), a volume isosurface its screen-sized version (isosurface_display.hpp), and
/// the Implicit panel's interior / exterior colouring (paper Fig. 16a) tints the chosen sides; a
/// progressive terrain step is drawn from its lattice triangles without an OpenMesh mesh.
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/ui/display_lod.hpp"
#include "splinewave/ui/mesh_geometry.hpp"
#include "splinewave/ui/project.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <memory>
#include <utility>
#include <vector>

namespace splinewave::ui {

class LatticeTerrain;   // lattice_terrain.hpp
class LatticeTriangles; // lattice_terrain.hpp

/// The viewport's drawing parameters at the time a job is submitted.
struct DrawTarget {
  SampleFrame frame;
  std::pair<double, double> range;
  DisplayDetail detail;

  /// The viewport geometry of \p m (null for null), made on the worker thread. \p samples is the
  /// grid \p m was made from, \p constraints the terrain's polylines (kept by a display mesh),
  /// \p field the continuous B-spline of the reconstruction (isosurfaces, colouring).
  std::shared_ptr<const PreparedSurface> prepare(const std::shared_ptr<const mesh::TriMesh>& m, const grid::Grid& samples,
                                                 const std::vector<constraint::Polyline>& constraints,
                                                 const ImplicitOptions& implicit,
                                                 const wavelet::BSplineField& field) const;
  /// The same with \p display made ahead for a height field (terrainDisplayMesh of \p m's
  /// triangle count: its mesh, or null to draw \p m itself).
  std::shared_ptr<const PreparedSurface> prepare(const std::shared_ptr<const mesh::TriMesh>& m, const grid::Grid& samples,
                                                 const ImplicitOptions& implicit, const wavelet::BSplineField& field,
                                                 DisplayMesh display) const;
  /// The viewport geometry of a progressive terrain step without its OpenMesh mesh: \p terrain's
  /// lattice triangles when they fit the triangle budget; over it, \p earlier (an earlier step's
  /// lattice triangles within the budget, drawn at \p terrain's heights, their error measured
  /// against \p samples) or, without one, the one-shot display mesh of \p samples. Only the
  /// interior / exterior colouring builds the mesh (LatticeTerrain::mesh). source is \p terrain.
  std::shared_ptr<const PreparedSurface> prepare(const std::shared_ptr<const LatticeTerrain>& terrain,
                                                 const grid::Grid& samples,
                                                 const std::vector<constraint::Polyline>& constraints,
                                                 const ImplicitOptions& implicit, const wavelet::BSplineField& field,
                                                 const LatticeTriangles* earlier) const;
};

} // namespace splinewave::ui
