// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Isolines of a 2-D field on a triangle mesh (paper §5.1, Fig. 16a, Fig. 18).
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

#include <span>
#include <vector>

namespace splinewave::implicit {

/// The isolines f(x, y) = τ for every τ in \p taus on the terrain mesh \p mesh (points (i, j, f)
/// in sample-index coordinates; f from the value property, else z).
/// Each crossed edge gives one vertex (Method::BSpline: bracketed search on \p field, which must
/// then be rank 2; Linear / MarchingCubes: linear interpolation of the vertex values; \p field
/// may be null for those). Each triangle with a crossing contributes one segment; segments are
/// chained into maximal polylines: `closed` ones (the last point connects to the first, not
/// repeated) and open ones that end on the mesh boundary. Points are (x, y, τ), `value` = τ.
/// Orientation: walking along a polyline, the interior (f > τ) lies on the left seen from +z,
/// so closed isolines around a maximum run counter-clockwise. Vertices with f == τ are exterior.
/// Output order: by τ as given, then open polylines, then closed ones.
/// Throws InvalidArgument if BSpline is asked without a rank-2 field.
std::vector<mesh::Polyline3> extractIsolines(const mesh::TriMesh& mesh, const wavelet::BSplineField* field,
                                             std::span<const double> taus, Method method = Method::BSpline);

} // namespace splinewave::implicit
