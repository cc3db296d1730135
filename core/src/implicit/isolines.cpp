// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.1 (eq. 11, Fig. 16a): polyline approximation of isolines from a marching-triangles
// table on the triangle mesh, crossings by binary search on the B-spline.
#include "splinewave/implicit/isolines.hpp"

#include "splinewave/implicit/segment_chaining.hpp"
#include "splinewave/implicit/tri_mesh_crossings.hpp"

#include <cstdint>

namespace splinewave::implicit {

std::vector<mesh::Polyline3> extractIsolines(const mesh::TriMesh& mesh, const wavelet::BSplineField* field,
                                             std::span<const double> taus, Method method) {
  std::vector<mesh::Polyline3> out;
  const std::vector<double> values = vertexValues(mesh);
  for (const double tau : taus) {
    const TriMeshCrossings crossings = triMeshCrossings(mesh, field, values, tau, method);
    std::vector<IsolineSegment> segments;
    FaceCase fc;
    for (const auto f : mesh.faces()) {
      if (!faceCase(mesh, f, crossings, fc) || fc.lone < 0) continue;
      double p[3][2];
      for (int i = 0; i < 3; ++i) {
        const auto& q = mesh.point(OpenMesh::VertexHandle(int(fc.v[i])));
        p[i][0] = q[0], p[i][1] = q[1];
      }
      // The lone vertex a has edges a → b (outgoing) and c → a (incoming). In a
      // counter-clockwise triangle, segment p_ab → p_ca has a on its left.
      const double area2 = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
      const bool loneInterior = crossings.interior[fc.v[fc.lone]] != 0;
      if (loneInterior == (area2 >= 0.0))
        segments.push_back({fc.outgoing, fc.incoming});
      else
        segments.push_back({fc.incoming, fc.outgoing});
    }
    chainSegments(segments, crossings.points, tau, out);
  }
  return out;
}

} // namespace splinewave::implicit
