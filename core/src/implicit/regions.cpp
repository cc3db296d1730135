// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.1, Fig. 16a: the extended marching-triangles look-up table that extracts the parts of
// the surface interior (f > τ) and exterior to the isoline; cases 011, 101, 110 split a triangle
// into 2 primitives on one side.
#include "splinewave/implicit/regions.hpp"

#include "splinewave/implicit/tri_mesh_crossings.hpp"

#include <array>

namespace splinewave::implicit {
namespace {

/// One output side: vertices created on first use, keyed by original vertex or crossing.
class Side {
public:
  Side(std::size_t vertexCount, std::size_t crossingCount)
      : m_value(mesh::valueProperty(out)), m_vertex(vertexCount), m_crossing(crossingCount) {}

  OpenMesh::VertexHandle vertex(const mesh::TriMesh& source, const std::vector<double>& values, std::size_t v) {
    if (!m_vertex[v].is_valid()) {
      m_vertex[v] = out.add_vertex(source.point(OpenMesh::VertexHandle(int(v))));
      out.property(m_value, m_vertex[v]) = values[v];
    }
    return m_vertex[v];
  }
  OpenMesh::VertexHandle crossing(const TriMeshCrossings& crossings, std::int32_t c) {
    auto& h = m_crossing[std::size_t(c)];
    if (!h.is_valid()) {
      const auto& p = crossings.points[std::size_t(c)];
      h = out.add_vertex(mesh::TriMesh::Point(p[0], p[1], p[2]));
      out.property(m_value, h) = p[2];
    }
    return h;
  }

  mesh::TriMesh out;

private:
  OpenMesh::VPropHandleT<double> m_value;
  std::vector<OpenMesh::VertexHandle> m_vertex, m_crossing;
};

double distance2(const mesh::TriMesh::Point& a, const mesh::TriMesh::Point& b) {
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
}

} // namespace

Regions splitRegions(const mesh::TriMesh& mesh, const wavelet::BSplineField* field, double tau, Method method) {
  const std::vector<double> values = vertexValues(mesh);
  const TriMeshCrossings crossings = triMeshCrossings(mesh, field, values, tau, method);
  Side sides[2] = {Side(mesh.n_vertices(), crossings.points.size()), Side(mesh.n_vertices(), crossings.points.size())};
  FaceCase fc;
  for (const auto f : mesh.faces()) {
    if (!faceCase(mesh, f, crossings, fc)) continue;
    if (fc.lone < 0) {
      Side& s = sides[fc.bits == 7 ? 0 : 1];
      mesh::addTriangle(s.out, s.vertex(mesh, values, fc.v[0]), s.vertex(mesh, values, fc.v[1]),
                        s.vertex(mesh, values, fc.v[2]));
      continue;
    }
    // Lone vertex a, then b, c in the triangle's order.
    const std::size_t a = fc.v[fc.lone], b = fc.v[(fc.lone + 1) % 3], c = fc.v[(fc.lone + 2) % 3];
    const std::int32_t pab = fc.outgoing, pca = fc.incoming;
    Side& lone = sides[crossings.interior[a] ? 0 : 1];
    Side& pair = sides[crossings.interior[a] ? 1 : 0];
    mesh::addTriangle(lone.out, lone.vertex(mesh, values, a), lone.crossing(crossings, pab),
                      lone.crossing(crossings, pca));
    const auto qab = pair.crossing(crossings, pab), qb = pair.vertex(mesh, values, b),
               qc = pair.vertex(mesh, values, c), qca = pair.crossing(crossings, pca);
    // Quadrilateral p_ab, b, c, p_ca: split along the shorter diagonal.
    if (distance2(pair.out.point(qab), pair.out.point(qc)) <= distance2(pair.out.point(qb), pair.out.point(qca))) {
      mesh::addTriangle(pair.out, qab, qb, qc);
      mesh::addTriangle(pair.out, qab, qc, qca);
    } else {
      mesh::addTriangle(pair.out, qab, qb, qca);
      mesh::addTriangle(pair.out, qb, qc, qca);
    }
  }
  return Regions{std::move(sides[0].out), std::move(sides[1].out)};
}

} // namespace splinewave::implicit
