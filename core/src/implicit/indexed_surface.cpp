// SPDX-License-Identifier: AGPL-3.0-or-later
// Indexed isosurfaces (paper §5.2: "indexed output, shared vertices") to OpenMesh.
#include "splinewave/implicit/indexed_surface.hpp"

namespace splinewave::implicit {

mesh::TriMesh toTriMesh(const IndexedSurface& surface, double value) {
  mesh::TriMesh out;
  const auto prop = mesh::valueProperty(out);
  out.reserve(surface.points.size(), 3 * surface.triangles.size() / 2 + 16, surface.triangles.size());
  std::vector<OpenMesh::VertexHandle> v(surface.points.size());
  for (std::size_t i = 0; i < surface.points.size(); ++i) {
    const auto& p = surface.points[i];
    v[i] = out.add_vertex(mesh::TriMesh::Point(p[0], p[1], p[2]));
    out.property(prop, v[i]) = value;
  }
  for (const auto& t : surface.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue; // collapsed (a crossing at a vertex)
    mesh::addTriangle(out, v[t[0]], v[t[1]], v[t[2]]);
  }
  return out;
}

} // namespace splinewave::implicit
