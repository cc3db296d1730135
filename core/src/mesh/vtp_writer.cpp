// SPDX-License-Identifier: AGPL-3.0-or-later
// VTK XML PolyData writer (VTK file format 1.0, appended raw binary, UInt64 headers), streamed
// from the geometry: no world copy of it, no array of the file's bytes.
#include "splinewave/mesh/vtp_writer.hpp"

#include "vtk_xml_appended.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/world_geometry.hpp"

#include <cstdint>
#include <sstream>

namespace splinewave::mesh {

MeshCounts writeVtp(const std::string& path, const MeshContent& content, const WorldTransform& transform) {
  if (content.tetrahedra != nullptr && content.tetrahedra->tetCount() > 0)
    throw InvalidArgument(path + ": VTK PolyData (.vtp) holds no tetrahedra; write a .vtu");
  const MeshContent surface{content.triangles, nullptr, content.lines, content.triangleSets};
  const MeshCounts n = worldCounts(surface);
  if (n.triangles == 0 && n.polylines == 0)
    throw InvalidArgument(path + ": nothing to export (no triangles and no polylines)");
  std::uint64_t lineIndices = 0;
  for (const auto& line : content.lines) lineIndices += worldLineIndexCount(line);

  detail::VtkXmlAppendedStream file;
  std::ostringstream xml;
  xml << "    <Piece NumberOfPoints=\"" << n.points << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << n.polylines
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << n.triangles << "\">\n"
      << "      <PointData Scalars=\"value\">\n        " << file.declare<double>("Float64", "value", n.points) << "\n"
      << "      </PointData>\n      <Points>\n        " << file.declare<double>("Float64", "", 3 * n.points, 3) << "\n"
      << "      </Points>\n";
  if (n.polylines > 0)
    xml << "      <Lines>\n        " << file.declare<std::int64_t>("Int64", "connectivity", lineIndices) << "\n        "
        << file.declare<std::int64_t>("Int64", "offsets", n.polylines) << "\n      </Lines>\n";
  if (n.triangles > 0)
    xml << "      <Polys>\n        " << file.declare<std::int64_t>("Int64", "connectivity", 3 * n.triangles)
        << "\n        " << file.declare<std::int64_t>("Int64", "offsets", n.triangles) << "\n      </Polys>\n";
  xml << "    </Piece>\n";
  file.begin(path, "PolyData", xml.str());
  detail::putValuesAndPoints(file, surface, transform);
  if (n.polylines > 0) {
    file.startArray();
    forEachWorldLine(surface, [&](std::span<const std::int64_t> ids) {
      for (std::int64_t i : ids) file.put(i);
    });
    file.startArray();
    std::int64_t end = 0;
    for (const auto& line : content.lines)
      if (!line.points.empty()) file.put(end += std::int64_t(worldLineIndexCount(line)));
  }
  if (n.triangles > 0) {
    file.startArray();
    forEachWorldTriangle(surface, transform, [&](const std::array<std::int64_t, 3>& t) {
      for (std::int64_t i : t) file.put(i);
    });
    file.startArray();
    for (std::int64_t end = 3; end <= 3 * std::int64_t(n.triangles); end += 3) file.put(end);
  }
  file.finish();
  return n;
}

} // namespace splinewave::mesh
