// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Mesh output by file extension — the one dispatch every command and the studio call:
/// `.obj` (triangles, polylines), `.vtu` (triangles, tetrahedra, polylines), `.vtp` (triangles,
/// polylines), `.ply` (triangles, double-precision points), `.stl` (binary, triangles, float32).
/// Every format gets the same world coordinates (world_geometry.hpp). Extensions are matched
/// case-insensitively.
#include "splinewave/mesh/mesh_content.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <optional>
#include <string>

namespace splinewave::mesh {

enum class MeshFormat { Obj, Vtu, Vtp, Ply, Stl };

/// The format of \p path's extension, or std::nullopt for an unknown one.
std::optional<MeshFormat> meshFormatOf(const std::string& path);

/// Lower-case name without the dot: "obj", "vtu", "vtp", "ply", "stl".
const char* meshFormatName(MeshFormat format);

/// What a file will hold, to check the format before any work.
struct MeshNeeds {
  bool tetrahedra = false;
  bool polylines = false;
};

/// Throws InvalidArgument, starting with \p optionName and \p path, when \p path's extension is
/// unknown (listing the known ones) or its format cannot hold \p needs (naming formats that can).
void checkMeshOutput(const std::string& path, MeshNeeds needs, const std::string& optionName = "--output");

/// Writes \p content to \p path in the format of its extension; returns what was written (the
/// writer's own counts). Throws like checkMeshOutput (option name "--output") and like the
/// format's writer (FileError naming the path, InvalidArgument for nothing to write).
MeshCounts writeMesh(const std::string& path, const MeshContent& content, const WorldTransform& transform);

} // namespace splinewave::mesh
