// SPDX-License-Identifier: AGPL-3.0-or-later
// Geometry files by extension in world coordinates, and the counts of what they hold.
#include "splinewave/app/geometry_output.hpp"

#include "splinewave/constraint/geojson.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_format.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::app {

namespace {

} // namespace

GeometryCounts countGeometry(const Geometry& g) {
  GeometryCounts c;
  if (g.triangles) {
    c.vertices += g.triangles->n_vertices();
    c.triangles += g.triangles->n_faces();
  }
  if (g.tetrahedra) {
    c.vertices += g.tetrahedra->pointCount();
    c.tetrahedra += g.tetrahedra->tetCount();
  }
  for (const auto& l : g.lines) {
    c.vertices += l.points.size();
    c.polylines += 1;
    if (l.points.size() >= 2) c.segments += l.points.size() - 1 + (l.closed ? 1 : 0);
  }
  for (const auto& s : g.triangleSets) {
    c.vertices += s.points.size();
    c.triangles += s.triangles.size();
  }
  return c;
}

void checkGeometryPath(const std::string& path, bool volume, bool lines) {
  try {
    mesh::checkMeshOutput(path, {volume, lines}, "output file");
  } catch (const InvalidSetting&) {
    throw;
  } catch (const InvalidArgument& e) {
    throw InvalidSetting("output", e.what());
  }
}

GeometryCounts writeGeometry(const std::string& path, const grid::Grid& samples, const Geometry& g) {
  const bool volume = g.tetrahedra != nullptr && g.tetrahedra->tetCount() > 0;
  checkGeometryPath(path, volume, !g.lines.empty());
  const mesh::MeshCounts written =
      mesh::writeMesh(path, {g.triangles, g.tetrahedra, g.lines, g.triangleSets}, mesh::WorldTransform::forGrid(samples));
  // The writer's own counts: what the file holds.
  GeometryCounts c = countGeometry(g);
  c.vertices = written.points;
  c.triangles = written.triangles;
  c.tetrahedra = written.tetrahedra;
  c.polylines = written.polylines;
  const auto format = mesh::meshFormatOf(path);
  c.format = format ? mesh::meshFormatName(*format) : "";
  return c;
}

std::vector<constraint::Polyline> gatherConstraints(const Source& source, const std::string& geojsonPath,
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

void removeFaces(mesh::TriMesh& m, const std::vector<std::uint8_t>& faceFlags) {
  if (std::none_of(faceFlags.begin(), faceFlags.end(), [](std::uint8_t f) { return f != 0; })) return;
  m.request_face_status();
  m.request_edge_status();
  m.request_vertex_status();
  for (auto f : m.faces())
    if (faceFlags[std::size_t(f.idx())]) m.delete_face(f, true);
  m.garbage_collection();
}

} // namespace splinewave::app
