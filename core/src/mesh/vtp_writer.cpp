// SPDX-License-Identifier: AGPL-3.0-or-later
// VTK XML PolyData writer (VTK file format 1.0, appended raw binary, UInt64 headers).
#include "splinewave/mesh/vtp_writer.hpp"

#include "vtk_xml_appended.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/world_geometry.hpp"

#include <cstdint>
#include <sstream>
#include <vector>

namespace splinewave::mesh {

MeshCounts writeVtp(const std::string& path, const MeshContent& content, const WorldTransform& transform) {
  if (content.tetrahedra != nullptr && content.tetrahedra->tetCount() > 0)
    throw InvalidArgument(path + ": VTK PolyData (.vtp) holds no tetrahedra; write a .vtu");
  const WorldGeometry w = toWorldGeometry({content.triangles, nullptr, content.lines, content.triangleSets}, transform);
  if (w.triangles.empty() && w.lines.empty())
    throw InvalidArgument(path + ": nothing to export (no triangles and no polylines)");
  std::vector<std::int64_t> polyConn, polyOffsets, lineConn, lineOffsets;
  for (const auto& t : w.triangles) {
    polyConn.insert(polyConn.end(), t.begin(), t.end());
    polyOffsets.push_back(static_cast<std::int64_t>(polyConn.size()));
  }
  for (const auto& line : w.lines) {
    lineConn.insert(lineConn.end(), line.begin(), line.end());
    lineOffsets.push_back(static_cast<std::int64_t>(lineConn.size()));
  }
  std::vector<double> xyz;
  xyz.reserve(3 * w.points.size());
  for (const auto& p : w.points) xyz.insert(xyz.end(), p.begin(), p.end());

  detail::VtkXmlAppended file;
  std::ostringstream xml;
  xml << "    <Piece NumberOfPoints=\"" << w.points.size() << "\" NumberOfVerts=\"0\" NumberOfLines=\""
      << w.lines.size() << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << w.triangles.size() << "\">\n"
      << "      <PointData Scalars=\"value\">\n        " << file.array("Float64", "value", w.values) << "\n"
      << "      </PointData>\n      <Points>\n        " << file.array("Float64", "", xyz, 3) << "\n"
      << "      </Points>\n";
  if (!w.lines.empty())
    xml << "      <Lines>\n        " << file.array("Int64", "connectivity", lineConn) << "\n        "
        << file.array("Int64", "offsets", lineOffsets) << "\n      </Lines>\n";
  if (!w.triangles.empty())
    xml << "      <Polys>\n        " << file.array("Int64", "connectivity", polyConn) << "\n        "
        << file.array("Int64", "offsets", polyOffsets) << "\n      </Polys>\n";
  xml << "    </Piece>\n";
  file.write(path, "PolyData", xml.str());
  return w.counts();
}

} // namespace splinewave::mesh
