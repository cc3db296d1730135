// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Interior and exterior regions of a terrain mesh cut along an isoline (paper §5.1, Fig. 16a).
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

namespace splinewave::implicit {

/// Both sides of a mesh cut along f = τ.
struct Regions {
  mesh::TriMesh interior; ///< where f > τ
  mesh::TriMesh exterior; ///< where f ≤ τ
};

/// Cuts every triangle of \p mesh (points (i, j, f), f from the value property, else z) along the
/// isoline f = τ (crossings as in extractIsolines, by \p method; \p field rank 2 for BSpline):
/// triangles of cases 000 / 111 go whole to one side; in cases with one lone vertex (the paper's
/// 001, 010, 100 and their complements 011, 101, 110) the lone vertex's side gets one triangle
/// and the other side the remaining quadrilateral as 2 triangles (split along its shorter
/// diagonal in (x, y)). Original vertices keep their points and values; crossing points are
/// (x, y, τ) with value τ and appear, with identical coordinates, in both meshes. Triangles keep
/// the winding of the triangle they come from. The (x, y)-projected areas of the two sides sum
/// to that of \p mesh. Throws InvalidArgument if BSpline is asked without a rank-2 field.
Regions splitRegions(const mesh::TriMesh& mesh, const wavelet::BSplineField* field, double tau,
                     Method method = Method::BSpline);

} // namespace splinewave::implicit
