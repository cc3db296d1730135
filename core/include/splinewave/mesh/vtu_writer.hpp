// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// VTK XML UnstructuredGrid (.vtu) export, readable by ParaView and VTK's vtkXMLUnstructuredGridReader:
/// triangles (VTK_TRIANGLE), tetrahedra (VTK_TETRA) and polylines (VTK_POLY_LINE; a closed one
/// repeats its first point), with the data value as point data `value` (Float64). Binary appended
/// data (raw, UInt64 headers, little endian), Float64 points in world coordinates, Int64
/// connectivity. A mirroring transform reverses triangle winding and swaps two tetrahedron
/// vertices so volumes stay positive. Written atomically.
#include "splinewave/mesh/mesh_content.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/mesh/triangle_set.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <span>
#include <string>

namespace splinewave::mesh {

/// What goes into one .vtu file (every part of MeshContent may be written).
using VtuContent = MeshContent;

/// Writes \p content to \p path; returns what it wrote. Throws FileError naming the path when
/// it cannot be written, InvalidArgument when there is nothing to write.
MeshCounts writeVtu(const std::string& path, const VtuContent& content, const WorldTransform& transform);

} // namespace splinewave::mesh
