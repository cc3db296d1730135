// SPDX-License-Identifier: AGPL-3.0-or-later
// Binary little-endian PLY writer (Greg Turk's PLY format, version 1.0).
#include "splinewave/mesh/ply_writer.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/mesh/world_geometry.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace splinewave::mesh {

namespace {

static_assert(std::endian::native == std::endian::little, "the PLY writer assumes a little-endian host");

template <class T> void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

} // namespace

MeshCounts writePly(const std::string& path, const MeshContent& content, const WorldTransform& transform) {
  if (content.tetrahedra != nullptr && content.tetrahedra->tetCount() > 0)
    throw InvalidArgument(path + ": PLY holds no tetrahedra; write a .vtu");
  if (!content.lines.empty())
    throw InvalidArgument(path + ": PLY holds triangles only, not polylines; write a .obj, .vtu or .vtp");
  const WorldGeometry w = toWorldGeometry({content.triangles, nullptr, {}, content.triangleSets}, transform);
  if (w.triangles.empty()) throw InvalidArgument(path + ": nothing to export (no triangles)");
  if (w.points.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw InvalidArgument(path + ": " + std::to_string(w.points.size()) + " points exceed PLY's int indices");
  const std::string header = "ply\nformat binary_little_endian 1.0\ncomment splinewave export (world coordinates)\n"
                             "element vertex " + std::to_string(w.points.size()) +
                             "\nproperty double x\nproperty double y\nproperty double z\nproperty double value\n"
                             "element face " + std::to_string(w.triangles.size()) +
                             "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body;
  body.reserve(w.points.size() * 32 + w.triangles.size() * 13);
  for (std::size_t i = 0; i < w.points.size(); ++i) {
    for (double c : w.points[i]) put(body, c);
    put(body, w.values[i]);
  }
  for (const auto& t : w.triangles) {
    put(body, std::uint8_t(3));
    for (std::int64_t id : t) put(body, static_cast<std::int32_t>(id));
  }
  util::writeFileAtomically(path, {header, body});
  return w.counts();
}

} // namespace splinewave::mesh
