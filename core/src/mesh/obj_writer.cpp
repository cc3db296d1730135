// SPDX-License-Identifier: AGPL-3.0-or-later
// OBJ export. The text is formatted here rather than by OpenMesh: OpenMesh 9's OBJ writer goes
// through Vec3f (ExporterT::point), which rounds world coordinates to float — 0.25–0.5 m on a
// UTM northing — so points are printed from the world geometry at 15 significant digits.
#include "splinewave/mesh/obj_writer.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"
#include "splinewave/mesh/world_geometry.hpp"

#include <charconv>
#include <string>

namespace splinewave::mesh {

namespace {

void appendNumber(std::string& out, double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 15);
  out.append(buffer, r.ptr);
}

} // namespace

MeshCounts writeObj(const std::string& path, const TriMesh* triangles, std::span<const Polyline3> lines,
                    const WorldTransform& transform, std::span<const TriangleSet> triangleSets) {
  const WorldGeometry w = toWorldGeometry({triangles, nullptr, lines, triangleSets}, transform);
  if (w.triangles.empty() && w.lines.empty())
    throw InvalidArgument(path + ": nothing to export (no triangles and no polylines)");
  std::string text = "# splinewave OBJ export (world coordinates)\n";
  for (const auto& q : w.points) {
    text += "v ";
    appendNumber(text, q[0]);
    text += ' ';
    appendNumber(text, q[1]);
    text += ' ';
    appendNumber(text, q[2]);
    text += '\n';
  }
  for (const auto& t : w.triangles)
    text += "f " + std::to_string(t[0] + 1) + ' ' + std::to_string(t[1] + 1) + ' ' + std::to_string(t[2] + 1) + '\n';
  for (const auto& line : w.lines) {
    text += 'l';
    for (std::int64_t i : line) text += ' ' + std::to_string(i + 1);
    text += '\n';
  }
  util::writeFileAtomically(path, {text});
  return w.counts();
}

} // namespace splinewave::mesh
