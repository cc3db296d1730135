// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.1 (eq. 11, Fig. 16a): polyline approximation of isolines from a marching-triangles
// table on the triangle mesh, crossings by binary search on the B-spline.
#include "splinewave/implicit/isolines.hpp"

#include "splinewave/implicit/tri_mesh_crossings.hpp"

#include <cstdint>

namespace splinewave::implicit {
namespace {

struct Segment {
  std::int32_t from, to;
};

/// Chains directed segments (each crossing has at most one outgoing and one incoming segment on
/// a consistently oriented manifold mesh; anything else is still walked without loss).
void chain(const std::vector<Segment>& segments, const TriMeshCrossings& crossings, double tau,
           std::vector<mesh::Polyline3>& out) {
  const std::size_t n = crossings.points.size();
  std::vector<std::int32_t> firstOut(n, -1), nextOut(segments.size(), -1);
  std::vector<std::uint32_t> inDegree(n, 0);
  for (std::size_t s = segments.size(); s-- > 0;) {
    nextOut[s] = firstOut[std::size_t(segments[s].from)];
    firstOut[std::size_t(segments[s].from)] = std::int32_t(s);
    ++inDegree[std::size_t(segments[s].to)];
  }
  std::vector<std::uint8_t> used(segments.size(), 0);
  auto takeOut = [&](std::int32_t vertex) -> std::int32_t {
    for (std::int32_t s = firstOut[std::size_t(vertex)]; s >= 0; s = nextOut[std::size_t(s)])
      if (!used[std::size_t(s)]) return used[std::size_t(s)] = 1, s;
    return -1;
  };
  auto walk = [&](std::int32_t start, bool mayClose) {
    mesh::Polyline3 line;
    line.value = tau;
    line.points.push_back(crossings.points[std::size_t(start)]);
    std::int32_t at = start;
    for (std::int32_t s = takeOut(at); s >= 0; s = takeOut(at)) {
      at = segments[std::size_t(s)].to;
      if (at == start && mayClose) {
        line.closed = true;
        break;
      }
      line.points.push_back(crossings.points[std::size_t(at)]);
    }
    out.push_back(std::move(line));
  };
  // Open polylines start where nothing comes in (the boundary); the rest are loops.
  for (std::size_t v = 0; v < n; ++v)
    while (inDegree[v] == 0 && firstOut[v] >= 0) {
      bool any = false;
      for (std::int32_t s = firstOut[v]; s >= 0; s = nextOut[std::size_t(s)]) any |= !used[std::size_t(s)];
      if (!any) break;
      walk(std::int32_t(v), false);
    }
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s]) walk(segments[s].from, true);
}

} // namespace

std::vector<mesh::Polyline3> extractIsolines(const mesh::TriMesh& mesh, const wavelet::BSplineField* field,
                                             std::span<const double> taus, Method method) {
  std::vector<mesh::Polyline3> out;
  const std::vector<double> values = vertexValues(mesh);
  for (const double tau : taus) {
    const TriMeshCrossings crossings = triMeshCrossings(mesh, field, values, tau, method);
    std::vector<Segment> segments;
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
    chain(segments, crossings, tau, out);
  }
  return out;
}

} // namespace splinewave::implicit
