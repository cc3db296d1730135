// SPDX-License-Identifier: AGPL-3.0-or-later
// Binary STL writer, streamed through a small buffer (only the world points are held).
#include "splinewave/mesh/stl_writer.hpp"

#include "buffered_file.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/mesh/world_geometry.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>
#include <limits>

namespace splinewave::mesh {

static_assert(std::endian::native == std::endian::little, "the STL writer assumes a little-endian host");

MeshCounts writeStl(const std::string& path, const MeshContent& content, const WorldTransform& transform) {
  if (content.tetrahedra != nullptr && content.tetrahedra->tetCount() > 0)
    throw InvalidArgument(path + ": STL holds no tetrahedra; write a .vtu");
  if (!content.lines.empty())
    throw InvalidArgument(path + ": STL holds triangles only, not polylines; write a .obj, .vtu or .vtp");
  const MeshContent surface{content.triangles, nullptr, {}, content.triangleSets};
  const MeshCounts counts = worldCounts(surface);
  if (counts.triangles == 0) throw InvalidArgument(path + ": nothing to export (no triangles)");
  if (counts.triangles > std::numeric_limits<std::uint32_t>::max())
    throw InvalidArgument(path + ": " + std::to_string(counts.triangles) + " triangles exceed STL's uint32 count");
  // The corners are looked up by index: the world points are held (24 bytes each), the rest streams.
  std::vector<std::array<double, 3>> points;
  points.reserve(counts.points);
  forEachWorldPoint(surface, transform, [&](const std::array<double, 3>& p, double) { points.push_back(p); });
  util::AtomicFile file(path);
  {
    detail::BufferedFile out(file.tempPath(), path);
    out.text.assign(80, ' ');
    const std::string title = "splinewave binary STL export (world coordinates, float32)";
    out.text.replace(0, title.size(), title);
    out.put(static_cast<std::uint32_t>(counts.triangles));
    forEachWorldTriangle(surface, transform, [&](const std::array<std::int64_t, 3>& t) {
      const auto& a = points[std::size_t(t[0])];
      const auto& p = points[std::size_t(t[1])];
      const auto& q = points[std::size_t(t[2])];
      const double u[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]}, v[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
      double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double& c : n) c = len > 0 ? c / len : 0.0;
      for (double c : n) out.put(static_cast<float>(c));
      for (const auto* corner : {&a, &p, &q})
        for (double c : *corner) out.put(static_cast<float>(c));
      out.put(std::uint16_t(0));
    });
    out.close();
  }
  file.commit();
  return {3 * counts.triangles, counts.triangles, 0, 0};
}

} // namespace splinewave::mesh
