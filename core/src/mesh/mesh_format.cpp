// SPDX-License-Identifier: AGPL-3.0-or-later
// Mesh output dispatch by extension (see mesh_format.hpp).
#include "splinewave/mesh/mesh_format.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/obj_writer.hpp"
#include "splinewave/mesh/ply_writer.hpp"
#include "splinewave/mesh/stl_writer.hpp"
#include "splinewave/mesh/vtp_writer.hpp"
#include "splinewave/mesh/vtu_writer.hpp"

#include <algorithm>
#include <cctype>

namespace splinewave::mesh {

std::optional<MeshFormat> meshFormatOf(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return std::nullopt;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (MeshFormat f : {MeshFormat::Obj, MeshFormat::Vtu, MeshFormat::Vtp, MeshFormat::Ply, MeshFormat::Stl})
    if (ext == meshFormatName(f)) return f;
  return std::nullopt;
}

const char* meshFormatName(MeshFormat format) {
  switch (format) {
  case MeshFormat::Obj: return "obj";
  case MeshFormat::Vtu: return "vtu";
  case MeshFormat::Vtp: return "vtp";
  case MeshFormat::Ply: return "ply";
  case MeshFormat::Stl: return "stl";
  }
  return "?";
}

void checkMeshOutput(const std::string& path, MeshNeeds needs, const std::string& optionName) {
  const auto format = meshFormatOf(path);
  const std::string what = optionName + " " + path + ": ";
  if (!format) throw InvalidArgument(what + "unknown extension (use .obj, .vtu, .vtp, .ply or .stl)");
  if (needs.tetrahedra && *format != MeshFormat::Vtu)
    throw InvalidArgument(what + "tetrahedra need a .vtu file (" + meshFormatName(*format) + " holds no volumes)");
  if (needs.polylines && (*format == MeshFormat::Ply || *format == MeshFormat::Stl))
    throw InvalidArgument(what + "polylines need a .obj, .vtu or .vtp file (" + meshFormatName(*format) +
                          " holds triangles only)");
}

MeshCounts writeMesh(const std::string& path, const MeshContent& content, const WorldTransform& transform) {
  checkMeshOutput(path, {content.tetrahedra != nullptr && content.tetrahedra->tetCount() > 0, !content.lines.empty()});
  switch (*meshFormatOf(path)) {
  case MeshFormat::Obj: return writeObj(path, content.triangles, content.lines, transform, content.triangleSets);
  case MeshFormat::Vtu: return writeVtu(path, content, transform);
  case MeshFormat::Vtp: return writeVtp(path, content, transform);
  case MeshFormat::Ply: return writePly(path, content, transform);
  case MeshFormat::Stl: return writeStl(path, content, transform);
  }
  return {};
}

} // namespace splinewave::mesh
