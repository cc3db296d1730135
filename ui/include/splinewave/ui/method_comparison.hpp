// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The three isosurface methods side by side (paper Fig. 19): implicit::gridIsosurface with
/// Method::BSpline, Linear and MarchingCubes on the same lattice, placed next to each other
/// along x, with their triangle counts. Worker thread.
#include "splinewave/grid/nd_array.hpp"
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <array>
#include <cstddef>
#include <memory>

namespace splinewave::ui {

/// The methods compared, left to right.
inline constexpr std::array<implicit::Method, 3> kComparedMethods = {
    implicit::Method::BSpline, implicit::Method::Linear, implicit::Method::MarchingCubes};

/// Gap between neighbouring surfaces, a fraction of the grid's x extent.
inline constexpr double kComparisonGap = 0.15;

/// The surfaces of kComparedMethods and their triangle counts.
struct MethodComparison {
  /// All three in one mesh (sample-index coordinates, value property τ): method i shifted by
  /// i × (1 + kComparisonGap) × (N_x − 1) along x.
  std::shared_ptr<const mesh::TriMesh> surfaces;
  std::array<std::size_t, 3> triangles{}; ///< per method, kComparedMethods order
};

/// The isosurface f = τ of \p values (rank 3, the lattice values of \p field, see
/// implicit::latticeValues) by each of kComparedMethods. Throws what the core throws.
MethodComparison compareIsosurfaceMethods(const grid::NdArray& values, const wavelet::BSplineField& field,
                                          double tau);

} // namespace splinewave::ui
