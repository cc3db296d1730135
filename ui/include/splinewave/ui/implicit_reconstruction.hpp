// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The studio's bridge to the core's implicit reconstructions (paper §5): isolines on the
/// terrain mesh (implicit::extractIsolines) and the isosurface of a volume
/// (implicit::gridIsosurface), with the Implicit panel's isovalues and method. Worker thread.
#include "splinewave/grid/grid.hpp"
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/ui/project.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace splinewave::ui {

/// What the implicit reconstruction of one decoded function gives.
struct ImplicitResult {
  std::vector<mesh::Polyline3> isolines;            ///< 2-D: f = τ for every isovalue
  /// 3-D: f = τ of the first isovalue, or (ImplicitOptions::interiorVolume) the shrunken
  /// tetrahedra of the interior volume, clipped.
  std::shared_ptr<const mesh::TriMesh> isosurface;
  std::shared_ptr<const mesh::TetMesh> interiorVolume; ///< 3-D, interiorVolume: f > τ, unclipped
  /// 3-D, compareMethods: triangles of the B-spline, linear and marching-cubes surfaces, which
  /// isosurface then holds side by side (method_comparison.hpp).
  std::optional<std::array<std::size_t, 3>> methodTriangles;
};

/// "bspline", "linear", "mc", "bspline-mc", "marching_cubes" (version 1) → the core's method; "auto" → BSpline.
implicit::Method implicitMethod(const QString& name);
/// The method of a volume isosurface on the full grid for the Implicit panel's \p name: "auto"
/// is BSplineCubes (app::ImplicitSettings::fullGridMethod), any other name implicitMethod's.
implicit::Method fullGridMethod(const QString& name);

/// Isolines (2-D, on \p terrain, or on the full-lattice mesh of \p decoded when null) or the
/// isosurface (3-D) of \p field (the decoded function; \p decoded its samples) for \p options.
/// Empty when there are no isovalues. The interior volume needs the transform's \p levels
/// (TransformPlan::layout.levels; none when < 1). Throws what the core throws.
ImplicitResult reconstructImplicit(const ImplicitOptions& options, const grid::Grid& decoded,
                                   const wavelet::BSplineField& field, const mesh::TriMesh* terrain,
                                   int levels = -1);

} // namespace splinewave::ui
