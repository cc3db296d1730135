// SPDX-License-Identifier: AGPL-3.0-or-later
#include "geometry_output.hpp"

#include "splinewave/constraint/geojson.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_format.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <cmath>

namespace splinewave::cli {

std::vector<constraint::Polyline> gatherConstraints(const FieldSource& source, const std::string& geojsonPath,
                                                    const wavelet::BSplineField& field) {
  std::vector<constraint::Polyline> all = source.constraints;
  if (!geojsonPath.empty()) {
    std::vector<constraint::Polyline> more = constraint::readGeoJsonConstraints(geojsonPath, source.samples);
    all.insert(all.end(), more.begin(), more.end());
  }
  for (auto& p : all) {
    if (p.values.size() != p.vertexCount()) p.values.assign(p.coords.size() / p.rank, NAN);
    for (std::size_t v = 0; v < p.values.size(); ++v)
      if (std::isnan(p.values[v])) p.values[v] = field.value(std::span<const double>(&p.coords[v * p.rank], p.rank));
  }
  return all;
}

void checkGeometryExtension(const std::string& path, bool needsVtu, bool needsLines) {
  mesh::checkMeshOutput(path, {needsVtu, needsLines});
}

mesh::MeshCounts writeGeometry(const std::string& path, const FieldSource& source, const mesh::TriMesh* triangles,
                               const mesh::TetMesh* tetrahedra, std::span<const mesh::Polyline3> lines,
                               std::span<const mesh::TriangleSet> triangleSets) {
  return mesh::writeMesh(path, {triangles, tetrahedra, lines, triangleSets},
                         mesh::WorldTransform::forGrid(source.samples));
}

nlohmann::json writtenReport(const std::string& path, const mesh::MeshCounts& counts) {
  const auto format = mesh::meshFormatOf(path);
  return {{"format", format ? mesh::meshFormatName(*format) : "?"},
          {"points", counts.points},
          {"triangles", counts.triangles},
          {"tetrahedra", counts.tetrahedra},
          {"polylines", counts.polylines}};
}

nlohmann::json geometryReport(const std::string& input, const std::string& output, const FieldSource& source) {
  nlohmann::json r;
  r["input"] = input;
  r["output"] = output;
  r["dims"] = source.samples.dims;
  r["channels_used"] = source.stepsUsed;
  r["channels_total"] = source.stepsAvailable;
  return r;
}

void removeFaces(mesh::TriMesh& m, const std::vector<std::uint8_t>& faceFlags) {
  if (std::none_of(faceFlags.begin(), faceFlags.end(), [](std::uint8_t f) { return f != 0; })) return;
  m.request_face_status();
  m.request_edge_status();
  m.request_vertex_status();
  for (auto f : m.faces())
    if (faceFlags[std::size_t(f.idx())]) m.delete_face(f, true);
  m.garbage_collection();
}

} // namespace splinewave::cli
