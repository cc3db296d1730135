// SPDX-License-Identifier: AGPL-3.0-or-later
// Binary STL writer.
#include "splinewave/mesh/stl_writer.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/mesh/world_geometry.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace splinewave::mesh {

namespace {

static_assert(std::endian::native == std::endian::little, "the STL writer assumes a little-endian host");

void putFloat(std::string& out, double v) {
  const float f = static_cast<float>(v);
  char b[4];
  std::memcpy(b, &f, 4);
  out.append(b, 4);
}

} // namespace

MeshCounts writeStl(const std::string& path, const MeshContent& content, const WorldTransform& transform) {
  if (content.tetrahedra != nullptr && content.tetrahedra->tetCount() > 0)
    throw InvalidArgument(path + ": STL holds no tetrahedra; write a .vtu");
  if (!content.lines.empty())
    throw InvalidArgument(path + ": STL holds triangles only, not polylines; write a .obj, .vtu or .vtp");
  const WorldGeometry w = toWorldGeometry({content.triangles, nullptr, {}, content.triangleSets}, transform);
  if (w.triangles.empty()) throw InvalidArgument(path + ": nothing to export (no triangles)");
  if (w.triangles.size() > std::numeric_limits<std::uint32_t>::max())
    throw InvalidArgument(path + ": " + std::to_string(w.triangles.size()) + " triangles exceed STL's uint32 count");
  std::string out(80, ' ');
  const std::string title = "splinewave binary STL export (world coordinates, float32)";
  out.replace(0, title.size(), title);
  const auto count = static_cast<std::uint32_t>(w.triangles.size());
  char b[4];
  std::memcpy(b, &count, 4);
  out.append(b, 4);
  out.reserve(out.size() + std::size_t(count) * 50);
  for (const auto& t : w.triangles) {
    const auto& a = w.points[std::size_t(t[0])];
    const auto& p = w.points[std::size_t(t[1])];
    const auto& q = w.points[std::size_t(t[2])];
    const double u[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]}, v[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n) c = len > 0 ? c / len : 0.0;
    for (double c : n) putFloat(out, c);
    for (const auto* corner : {&a, &p, &q})
      for (double c : *corner) putFloat(out, c);
    out.append(2, '\0');
  }
  util::writeFileAtomically(path, {out});
  return {3 * w.triangles.size(), w.triangles.size(), 0, 0};
}

} // namespace splinewave::mesh
