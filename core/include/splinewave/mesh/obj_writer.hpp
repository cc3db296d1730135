// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Wavefront OBJ export: triangles (`f`) and polylines (isolines,
/// constraint paths) as `l` records. Points go out in world coordinates (world_transform.hpp) at
/// 15 significant digits (OpenMesh 9.0's own OBJ writer rounds points to float, too coarse for UTM);
/// when the transform mirrors (a north-up GeoTIFF), triangle winding is reversed so normals keep
/// pointing up. Written atomically (temporary file + rename).
#include "splinewave/mesh/mesh_content.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/mesh/triangle_set.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <span>
#include <string>

namespace splinewave::mesh {

/// Writes \p triangles (may be null) and \p lines to \p path; returns what it wrote. Throws
/// FileError naming the path when it cannot be written, InvalidArgument when there is nothing
/// to write.
MeshCounts writeObj(const std::string& path, const TriMesh* triangles, std::span<const Polyline3> lines,
              const WorldTransform& transform, std::span<const TriangleSet> triangleSets = {});

} // namespace splinewave::mesh
