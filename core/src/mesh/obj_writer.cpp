// SPDX-License-Identifier: AGPL-3.0-or-later
// OBJ export. The mesh is walked with OpenMesh's iterators, but the text is formatted here:
// OpenMesh 9's OBJ writer goes through Vec3f (ExporterT::point), which rounds world coordinates
// to float — 0.25–0.5 m on a UTM northing — so points are printed from the Vec3d mesh at 15
// significant digits instead.
#include "splinewave/mesh/obj_writer.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <string>

namespace splinewave::mesh {

namespace {

void appendNumber(std::string& out, double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 15);
  out.append(buffer, r.ptr);
}

void appendVertex(std::string& out, const std::array<double, 3>& q) {
  out += "v ";
  appendNumber(out, q[0]);
  out += ' ';
  appendNumber(out, q[1]);
  out += ' ';
  appendNumber(out, q[2]);
  out += '\n';
}

} // namespace

void writeObj(const std::string& path, const TriMesh* triangles, std::span<const Polyline3> lines,
              const WorldTransform& transform, std::span<const TriangleSet> triangleSets) {
  if ((triangles == nullptr || triangles->n_faces() == 0) && lines.empty() && triangleSets.empty())
    throw InvalidArgument(path + ": nothing to export (no triangles and no polylines)");
  std::string text = "# splinewave OBJ export (world coordinates)\n";
  std::size_t vertexCount = 0;
  const auto face = [&](std::size_t a, std::size_t b, std::size_t c) {
    text += "f " + std::to_string(a) + ' ' + std::to_string(b) + ' ' + std::to_string(c) + '\n';
  };
  if (triangles != nullptr && triangles->n_faces() > 0) {
    for (auto v : triangles->vertices()) {
      const auto& p = triangles->point(v);
      appendVertex(text, transform.apply({p[0], p[1], p[2]}));
    }
    const bool flip = transform.mirrors(); // keep normals pointing up / outward in world space
    for (auto f : triangles->faces()) {
      int ids[3], n = 0;
      for (auto fv : triangles->fv_range(f)) ids[n++] = fv.idx() + 1;
      if (flip) std::swap(ids[1], ids[2]);
      face(std::size_t(ids[0]), std::size_t(ids[1]), std::size_t(ids[2]));
    }
    vertexCount = triangles->n_vertices();
  }
  for (const TriangleSet& set : triangleSets) {
    for (const auto& p : set.points) appendVertex(text, transform.apply(p));
    const bool flip = transform.mirrors();
    for (const auto& t : set.triangles) {
      if (flip) face(vertexCount + t[0] + 1, vertexCount + t[2] + 1, vertexCount + t[1] + 1);
      else face(vertexCount + t[0] + 1, vertexCount + t[1] + 1, vertexCount + t[2] + 1);
    }
    vertexCount += set.points.size();
  }
  for (const Polyline3& line : lines) {
    if (line.points.empty()) continue;
    for (const auto& p : line.points) appendVertex(text, transform.apply(p));
    text += 'l';
    for (std::size_t i = 0; i < line.points.size(); ++i) text += ' ' + std::to_string(vertexCount + i + 1);
    if (line.closed && line.points.size() > 2) text += ' ' + std::to_string(vertexCount + 1);
    text += '\n';
    vertexCount += line.points.size();
  }
  util::AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw FileError(path, "write failed (disk full?)");
  }
  file.commit();
}

} // namespace splinewave::mesh
