// SPDX-License-Identifier: AGPL-3.0-or-later
// Binary little-endian PLY writer (Greg Turk's PLY format, version 1.0), streamed from the
// content through a small buffer.
#include "splinewave/mesh/ply_writer.hpp"

#include "buffered_file.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/mesh/world_geometry.hpp"

#include <bit>
#include <cstdint>
#include <limits>

namespace splinewave::mesh {

static_assert(std::endian::native == std::endian::little, "the PLY writer assumes a little-endian host");

MeshCounts writePly(const std::string& path, const MeshContent& content, const WorldTransform& transform) {
  if (content.tetrahedra != nullptr && content.tetrahedra->tetCount() > 0)
    throw InvalidArgument(path + ": PLY holds no tetrahedra; write a .vtu");
  if (!content.lines.empty())
    throw InvalidArgument(path + ": PLY holds triangles only, not polylines; write a .obj, .vtu or .vtp");
  const MeshContent surface{content.triangles, nullptr, {}, content.triangleSets};
  const MeshCounts n = worldCounts(surface);
  if (n.triangles == 0) throw InvalidArgument(path + ": nothing to export (no triangles)");
  if (n.points > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw InvalidArgument(path + ": " + std::to_string(n.points) + " points exceed PLY's int indices");
  util::AtomicFile file(path);
  {
    detail::BufferedFile out(file.tempPath(), path);
    out.text = "ply\nformat binary_little_endian 1.0\ncomment splinewave export (world coordinates)\n"
               "element vertex " + std::to_string(n.points) +
               "\nproperty double x\nproperty double y\nproperty double z\nproperty double value\n"
               "element face " + std::to_string(n.triangles) + "\nproperty list uchar int vertex_indices\nend_header\n";
    forEachWorldPoint(surface, transform, [&](const std::array<double, 3>& p, double value) {
      for (double c : p) out.put(c);
      out.put(value);
    });
    forEachWorldTriangle(surface, transform, [&](const std::array<std::int64_t, 3>& t) {
      out.put(std::uint8_t(3));
      for (std::int64_t id : t) out.put(static_cast<std::int32_t>(id));
    });
    out.close();
  }
  file.commit();
  return n;
}

} // namespace splinewave::mesh
