// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// What a mesh file holds (triangles, tetrahedra, polylines, plain triangle sets, in sample-index
/// coordinates) and what a writer reports having written.
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/mesh/triangle_set.hpp"

#include <cstddef>
#include <span>

namespace splinewave::mesh {

/// The geometry one export writes; any part may be absent.
struct MeshContent {
  const TriMesh* triangles = nullptr;        ///< value property if present, else the point's z
  const TetMesh* tetrahedra = nullptr;
  std::span<const Polyline3> lines;          ///< value = Polyline3::value
  std::span<const TriangleSet> triangleSets; ///< plain triangle sets, value = TriangleSet::value
};

/// What a writer put into its file, counted from the written geometry: points as stored (STL
/// repeats each triangle's three corners, the other formats share points), triangles,
/// tetrahedra and polylines.
struct MeshCounts {
  std::size_t points = 0, triangles = 0, tetrahedra = 0, polylines = 0;
};

} // namespace splinewave::mesh
