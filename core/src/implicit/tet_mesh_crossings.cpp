// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.2: intersections of the isosurface f(x, y, z) = τ (eq. 12) with tetrahedral edges, by
// the binary search on the B-spline volume (or linear interpolation, the baseline).
#include "splinewave/implicit/tet_mesh_crossings.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/edge_crossing.hpp"

#include <utility>

namespace splinewave::implicit {

TetMeshCrossings::TetMeshCrossings(const mesh::TetMesh& mesh, const wavelet::BSplineField* field, double tau,
                                   Method method)
    : m_mesh(mesh), m_field(field), m_tau(tau), m_method(method) {
  if (method == Method::BSplineCubes) throw InvalidArgument("method: bspline-mc is for full grids (gridIsosurface)");
  if (method == Method::BSpline && (field == nullptr || field->rank() != 3))
    throw InvalidArgument("field: the B-spline method needs a 3-D field");
  if (mesh.values.size() != mesh.points.size()) throw InvalidArgument("mesh: one value per point expected");
  m_interior.resize(mesh.points.size());
  for (std::size_t i = 0; i < m_interior.size(); ++i) m_interior[i] = isInterior(mesh.values[i], tau);
}

unsigned TetMeshCrossings::caseBits(std::size_t t) const {
  const auto& tet = m_mesh.tets[t];
  return unsigned(m_interior[tet[0]]) | unsigned(m_interior[tet[1]]) << 1 | unsigned(m_interior[tet[2]]) << 2 |
         unsigned(m_interior[tet[3]]) << 3;
}

std::uint32_t TetMeshCrossings::crossing(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  const auto [it, inserted] = m_edges.try_emplace((std::uint64_t(a) << 32) | b, std::uint32_t(m_points.size()));
  if (!inserted) return it->second;
  const auto& p0 = m_mesh.points[a];
  const auto& p1 = m_mesh.points[b];
  const double t = m_method == Method::BSpline ? bsplineCrossing(*m_field, p0, p1, interior(a), m_tau)
                                               : linearCrossing(m_mesh.values[a], m_mesh.values[b], m_tau);
  m_points.push_back({p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1]), p0[2] + t * (p1[2] - p0[2])});
  return it->second;
}

} // namespace splinewave::implicit
