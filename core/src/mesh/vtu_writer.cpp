// SPDX-License-Identifier: AGPL-3.0-or-later
// VTK XML UnstructuredGrid writer (VTK file format 1.0, appended raw binary, UInt64 headers),
// streamed from the mesh: no world copy of the geometry, no array of the file's bytes.
#include "splinewave/mesh/vtu_writer.hpp"

#include "vtk_xml_appended.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/world_geometry.hpp"

#include <cstdint>
#include <sstream>

namespace splinewave::mesh {

namespace {

constexpr std::uint8_t kVtkPolyLine = 4, kVtkTriangle = 5, kVtkTetra = 10;

} // namespace

MeshCounts writeVtu(const std::string& path, const VtuContent& content, const WorldTransform& transform) {
  const MeshCounts n = worldCounts(content);
  std::uint64_t lineIndices = 0;
  for (const auto& line : content.lines) lineIndices += worldLineIndexCount(line);
  const std::uint64_t cells = n.triangles + n.tetrahedra + n.polylines;
  if (cells == 0) throw InvalidArgument(path + ": nothing to export (no cells)");

  detail::VtkXmlAppendedStream file;
  std::ostringstream xml;
  xml << "    <Piece NumberOfPoints=\"" << n.points << "\" NumberOfCells=\"" << cells << "\">\n"
      << "      <PointData Scalars=\"value\">\n        " << file.declare<double>("Float64", "value", n.points) << "\n"
      << "      </PointData>\n      <Points>\n        " << file.declare<double>("Float64", "", 3 * n.points, 3) << "\n"
      << "      </Points>\n      <Cells>\n"
      << "        " << file.declare<std::int64_t>("Int64", "connectivity", 3 * n.triangles + 4 * n.tetrahedra + lineIndices)
      << "\n"
      << "        " << file.declare<std::int64_t>("Int64", "offsets", cells) << "\n"
      << "        " << file.declare<std::uint8_t>("UInt8", "types", cells) << "\n"
      << "      </Cells>\n    </Piece>\n";
  file.begin(path, "UnstructuredGrid", xml.str());
  detail::putValuesAndPoints(file, content, transform);
  file.startArray();
  forEachWorldTriangle(content, transform, [&](const std::array<std::int64_t, 3>& t) {
    for (std::int64_t i : t) file.put(i);
  });
  forEachWorldTetrahedron(content, transform, [&](const std::array<std::int64_t, 4>& t) {
    for (std::int64_t i : t) file.put(i);
  });
  forEachWorldLine(content, [&](std::span<const std::int64_t> ids) {
    for (std::int64_t i : ids) file.put(i);
  });
  file.startArray();
  std::int64_t end = 0;
  for (std::size_t i = 0; i < n.triangles; ++i) file.put(end += 3);
  for (std::size_t i = 0; i < n.tetrahedra; ++i) file.put(end += 4);
  for (const auto& line : content.lines)
    if (!line.points.empty()) file.put(end += std::int64_t(worldLineIndexCount(line)));
  file.startArray();
  for (std::size_t i = 0; i < n.triangles; ++i) file.put(kVtkTriangle);
  for (std::size_t i = 0; i < n.tetrahedra; ++i) file.put(kVtkTetra);
  for (std::size_t i = 0; i < n.polylines; ++i) file.put(kVtkPolyLine);
  file.finish();
  return n;
}

} // namespace splinewave::mesh
