// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// VTK XML PolyData (.vtp) export — ParaView's native surface format, read by
/// vtkXMLPolyDataReader: triangles as Polys, polylines as Lines (a closed one repeats its first
/// point), the data value as point data `value` (Float64). Appended raw binary data (UInt64
/// headers, little endian), Float64 points in the same world coordinates as OBJ / VTU
/// (world_geometry.hpp), Int64 connectivity. Written atomically.
#include "splinewave/mesh/mesh_content.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <string>

namespace splinewave::mesh {

/// Writes the triangles, triangle sets and polylines of \p content to \p path; returns what it
/// wrote. Throws InvalidArgument when \p content has tetrahedra (PolyData holds no volumes: use
/// .vtu) or nothing to write, FileError naming the path when it cannot be written.
MeshCounts writeVtp(const std::string& path, const MeshContent& content, const WorldTransform& transform);

} // namespace splinewave::mesh
