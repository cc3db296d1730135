// SPDX-License-Identifier: AGPL-3.0-or-later
// OBJ export: OpenMesh's writer for the triangles, `l` records for polylines.
#include <OpenMesh/Core/IO/MeshIO.hh> // before any mesh kernel (registers the OBJ writer)

#include "splinewave/error.hpp"
#include "splinewave/io/atomic_file.hpp"
#include "splinewave/mesh/obj_writer.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

namespace splinewave::mesh {

namespace {

/// A copy of \p in in world coordinates, winding reversed when the transform mirrors.
TriMesh worldCopy(const TriMesh& in, const WorldTransform& t) {
  TriMesh out;
  out.reserve(in.n_vertices(), in.n_edges(), in.n_faces());
  for (auto v : in.vertices()) {
    const auto& p = in.point(v);
    const auto q = t.apply({p[0], p[1], p[2]});
    out.add_vertex(TriMesh::Point(q[0], q[1], q[2]));
  }
  const bool flip = t.mirrors();
  for (auto f : in.faces()) {
    OpenMesh::VertexHandle v[3];
    int n = 0;
    for (auto fv : in.fv_range(f)) v[n++] = OpenMesh::VertexHandle(fv.idx());
    if (flip) std::swap(v[1], v[2]);
    addTriangle(out, v[0], v[1], v[2]);
  }
  return out;
}

} // namespace

void writeObj(const std::string& path, const TriMesh* triangles, std::span<const Polyline3> lines,
              const WorldTransform& transform) {
  if ((triangles == nullptr || triangles->n_faces() == 0) && lines.empty())
    throw InvalidArgument(path + ": nothing to export (no triangles and no polylines)");
  std::ostringstream text;
  std::size_t vertexCount = 0;
  if (triangles != nullptr && triangles->n_faces() > 0) {
    const TriMesh world = worldCopy(*triangles, transform);
    omlog().disable(); // "[OBJWriter] : write file" would pollute --json output on stdout
    const bool ok = OpenMesh::IO::write_mesh(world, text, ".obj", OpenMesh::IO::Options::Default, 12);
    omlog().enable();
    if (!ok) throw FileError(path, "OpenMesh could not serialise the triangle mesh as OBJ");
    vertexCount = world.n_vertices();
  }
  text << std::setprecision(12);
  for (const Polyline3& line : lines) {
    if (line.points.empty()) continue;
    for (const auto& p : line.points) {
      const auto q = transform.apply(p);
      text << "v " << q[0] << ' ' << q[1] << ' ' << q[2] << '\n';
    }
    text << 'l';
    for (std::size_t i = 0; i < line.points.size(); ++i) text << ' ' << vertexCount + i + 1;
    if (line.closed && line.points.size() > 2) text << ' ' << vertexCount + 1;
    text << '\n';
    vertexCount += line.points.size();
  }
  io::AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary);
    const std::string s = text.str();
    out.write(s.data(), static_cast<std::streamsize>(s.size()));
    out.close();
    if (!out) throw FileError(path, "write failed (disk full?)");
  }
  file.commit();
}

} // namespace splinewave::mesh
