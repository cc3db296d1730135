// SPDX-License-Identifier: AGPL-3.0-or-later
// VTK XML UnstructuredGrid writer (VTK file format 1.0, appended raw binary, UInt64 headers).
#include "splinewave/mesh/vtu_writer.hpp"

#include "vtk_xml_appended.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/world_geometry.hpp"

#include <cstdint>
#include <sstream>
#include <vector>

namespace splinewave::mesh {

namespace {

constexpr std::uint8_t kVtkPolyLine = 4, kVtkTriangle = 5, kVtkTetra = 10;

} // namespace

MeshCounts writeVtu(const std::string& path, const VtuContent& content, const WorldTransform& transform) {
  const WorldGeometry w = toWorldGeometry(content, transform);
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  const auto close = [&](std::uint8_t type) {
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(type);
  };
  for (const auto& t : w.triangles) {
    connectivity.insert(connectivity.end(), t.begin(), t.end());
    close(kVtkTriangle);
  }
  for (const auto& t : w.tetrahedra) {
    connectivity.insert(connectivity.end(), t.begin(), t.end());
    close(kVtkTetra);
  }
  for (const auto& line : w.lines) {
    connectivity.insert(connectivity.end(), line.begin(), line.end());
    close(kVtkPolyLine);
  }
  if (types.empty()) throw InvalidArgument(path + ": nothing to export (no cells)");

  std::vector<double> xyz;
  xyz.reserve(3 * w.points.size());
  for (const auto& p : w.points) xyz.insert(xyz.end(), p.begin(), p.end());
  detail::VtkXmlAppended file;
  std::ostringstream xml;
  xml << "    <Piece NumberOfPoints=\"" << w.points.size() << "\" NumberOfCells=\"" << types.size() << "\">\n"
      << "      <PointData Scalars=\"value\">\n        " << file.array("Float64", "value", w.values) << "\n"
      << "      </PointData>\n      <Points>\n        " << file.array("Float64", "", xyz, 3) << "\n"
      << "      </Points>\n      <Cells>\n"
      << "        " << file.array("Int64", "connectivity", connectivity) << "\n"
      << "        " << file.array("Int64", "offsets", offsets) << "\n"
      << "        " << file.array("UInt8", "types", types) << "\n"
      << "      </Cells>\n    </Piece>\n";
  file.write(path, "UnstructuredGrid", xml.str());
  return w.counts();
}

} // namespace splinewave::mesh
