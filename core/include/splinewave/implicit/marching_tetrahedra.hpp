// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Isosurfaces of a tetrahedral mesh by marching tetrahedra (paper §5.2, Fig. 16b).
#include "splinewave/implicit/indexed_surface.hpp"
#include "splinewave/implicit/level_set_refinement.hpp"
#include "splinewave/implicit/method.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/wavelet/bspline_field.hpp"

namespace splinewave::implicit {

/// The isosurface f = τ on \p mesh (points in sample-index coordinates, values f, positively
/// oriented tetrahedra): one vertex per crossed edge, shared (Method::BSpline: binary search on
/// \p field, rank 3; Linear / MarchingCubes: linear interpolation of the point values, \p field
/// may be null); per tetrahedron 1 triangle (one vertex differs) or 2 (two and two), from
/// tetCaseTable(). Normals (right-hand rule) point toward decreasing f, out of the interior
/// f > τ. For BSpline with \p tolerance > 0 (sample spacings) the mesh is first refined with
/// refineAlongLevelSet, so that the triangles between their vertices (which lie on the B-spline's
/// level set) follow it within the tolerance. Throws InvalidArgument for BSpline without a
/// rank-3 field.
IndexedSurface marchingTetrahedra(const mesh::TetMesh& mesh, const wavelet::BSplineField* field, double tau,
                                  Method method = Method::BSpline, double tolerance = kDefaultSurfaceTolerance);

/// marchingTetrahedra as a TriMesh (value property τ).
mesh::TriMesh isosurface(const mesh::TetMesh& mesh, const wavelet::BSplineField* field, double tau,
                         Method method = Method::BSpline, double tolerance = kDefaultSurfaceTolerance);

} // namespace splinewave::implicit
