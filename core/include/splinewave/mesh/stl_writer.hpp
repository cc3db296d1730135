// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Binary STL export for 3-D printers and slicers: an 80-byte header, a uint32 triangle count,
/// then per triangle a float32 unit normal, three float32 corners and a zero uint16. STL stores
/// float32 only, so world coordinates (the same as OBJ / VTU, world_geometry.hpp) are rounded to
/// float — about 0.25 m at a UTM northing; use PLY or VTP to keep them. Triangles only, winding
/// counter-clockwise seen from the normal's side. Written atomically.
#include "splinewave/mesh/mesh_content.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <string>

namespace splinewave::mesh {

/// Writes the triangles and triangle sets of \p content to \p path; returns what it wrote
/// (points = 3 × triangles, as STL stores them). Throws InvalidArgument when \p content has
/// tetrahedra or polylines, no triangles, or more than 2^32 − 1 triangles; FileError naming the
/// path when it cannot be written.
MeshCounts writeStl(const std::string& path, const MeshContent& content, const WorldTransform& transform);

} // namespace splinewave::mesh
