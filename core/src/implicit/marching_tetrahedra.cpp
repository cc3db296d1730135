// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.2 (Fig. 16b): marching tetrahedra on a tetrahedral mesh, the crossing on each edge by
// the binary search on the B-spline volume (eq. 12).
#include "splinewave/implicit/marching_tetrahedra.hpp"

#include "splinewave/implicit/case_tables.hpp"
#include "splinewave/implicit/tet_mesh_crossings.hpp"

namespace splinewave::implicit {

IndexedSurface marchingTetrahedra(const mesh::TetMesh& input, const wavelet::BSplineField* field, double tau,
                                  Method method, double tolerance) {
  const bool refine = method == Method::BSpline && tolerance > 0 && field != nullptr && field->rank() == 3;
  const mesh::TetMesh refined = refine ? refineAlongLevelSet(input, *field, tau, tolerance) : mesh::TetMesh{};
  const mesh::TetMesh& mesh = refine ? refined : input;
  TetMeshCrossings crossings(mesh, field, tau, method);
  const TetCaseTable& table = tetCaseTable();
  const auto& edges = tetEdges();
  IndexedSurface out;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const unsigned bits = crossings.caseBits(t);
    const auto& tet = mesh.tets[t];
    for (const auto& tri : table.triangles[bits]) {
      std::array<std::uint32_t, 3> v{};
      for (int i = 0; i < 3; ++i) {
        const auto& e = edges[tri[std::size_t(i)]];
        v[std::size_t(i)] = crossings.crossing(tet[std::size_t(e[0])], tet[std::size_t(e[1])]);
      }
      out.triangles.push_back(v);
    }
  }
  out.points = crossings.points();
  return out;
}

mesh::TriMesh isosurface(const mesh::TetMesh& mesh, const wavelet::BSplineField* field, double tau, Method method,
                         double tolerance) {
  return toTriMesh(marchingTetrahedra(mesh, field, tau, method, tolerance), tau);
}

} // namespace splinewave::implicit
