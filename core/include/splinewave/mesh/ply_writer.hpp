// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Stanford PLY export (binary_little_endian 1.0): `element vertex` with double x, y, z (UTM
/// coordinates need more than float32) and double `value`, `element face` with `list uchar
/// int vertex_indices`. Triangles only; the same world coordinates and winding as OBJ / VTU
/// (world_geometry.hpp). Written atomically.
#include "splinewave/mesh/mesh_content.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <string>

namespace splinewave::mesh {

/// Writes the triangles and triangle sets of \p content to \p path; returns what it wrote.
/// Throws InvalidArgument when \p content has tetrahedra or polylines (PLY holds triangles
/// here: use .vtu / .vtp / .obj) or no triangles, or more than 2^31 − 1 points; FileError naming
/// the path when it cannot be written.
MeshCounts writePly(const std::string& path, const MeshContent& content, const WorldTransform& transform);

} // namespace splinewave::mesh
