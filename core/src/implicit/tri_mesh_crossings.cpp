// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.1: intersections of the isoline f(x, y) = τ (eq. 11) with the triangle edges.
#include "splinewave/implicit/tri_mesh_crossings.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/edge_crossing.hpp"

namespace splinewave::implicit {

std::vector<double> vertexValues(const mesh::TriMesh& mesh) {
  std::vector<double> values(mesh.n_vertices());
  const auto prop = mesh::findValueProperty(mesh);
  for (const auto v : mesh.vertices())
    values[std::size_t(v.idx())] = prop.is_valid() ? mesh.property(prop, v) : mesh.point(v)[2];
  return values;
}

TriMeshCrossings triMeshCrossings(const mesh::TriMesh& mesh, const wavelet::BSplineField* field,
                                  const std::vector<double>& values, double tau, Method method) {
  if (method == Method::BSplineCubes) throw InvalidArgument("method: bspline-mc is for full grids (gridIsosurface)");
  if (method == Method::BSpline && (field == nullptr || field->rank() != 2))
    throw InvalidArgument("field: the B-spline method needs a 2-D field");
  if (values.size() != mesh.n_vertices()) throw InvalidArgument("values: one per mesh vertex expected");
  TriMeshCrossings out;
  out.interior.resize(mesh.n_vertices());
  for (std::size_t v = 0; v < values.size(); ++v) out.interior[v] = isInterior(values[v], tau);
  out.edgeCrossing.assign(mesh.n_edges(), -1);
  for (const auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    const auto a = std::size_t(mesh.from_vertex_handle(h).idx()), b = std::size_t(mesh.to_vertex_handle(h).idx());
    if (out.interior[a] == out.interior[b]) continue;
    const auto& pa = mesh.point(OpenMesh::VertexHandle(int(a)));
    const auto& pb = mesh.point(OpenMesh::VertexHandle(int(b)));
    const double p0[2] = {pa[0], pa[1]}, p1[2] = {pb[0], pb[1]};
    const double t = method == Method::BSpline ? bsplineCrossing(*field, p0, p1, out.interior[a] != 0, tau)
                                               : linearCrossing(values[a], values[b], tau);
    out.edgeCrossing[std::size_t(e.idx())] = std::int32_t(out.points.size());
    out.points.push_back({p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1]), tau});
  }
  return out;
}

bool faceCase(const mesh::TriMesh& mesh, OpenMesh::FaceHandle f, const TriMeshCrossings& crossings, FaceCase& out) {
  int n = 0;
  for (const auto he : mesh.fh_range(f)) {
    if (n == 3) return false;
    out.h[n++] = he;
  }
  if (n != 3) return false;
  out.bits = 0;
  for (int i = 0; i < 3; ++i) {
    out.v[i] = std::size_t(mesh.from_vertex_handle(out.h[i]).idx());
    out.bits |= unsigned(crossings.interior[out.v[i]]) << i;
  }
  out.lone = -1;
  if (out.bits == 0 || out.bits == 7) return true;
  out.lone = (out.bits == 1 || out.bits == 6) ? 0 : (out.bits == 2 || out.bits == 5) ? 1 : 2;
  out.outgoing = crossings.edgeCrossing[std::size_t(mesh.edge_handle(out.h[out.lone]).idx())];
  out.incoming = crossings.edgeCrossing[std::size_t(mesh.edge_handle(out.h[(out.lone + 2) % 3]).idx())];
  return true;
}

} // namespace splinewave::implicit
