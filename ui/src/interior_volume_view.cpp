// SPDX-License-Identifier: AGPL-3.0-or-later
// The interior volume of a volume dataset through the core (octree tetrahedra, splitVolume) and
// its shrunken-tetrahedra display.
#include "splinewave/ui/interior_volume_view.hpp"

#include "splinewave/app/implicit_extraction.hpp"
#include "splinewave/app/volume_meshing.hpp"

#include <algorithm>
#include <limits>

namespace splinewave::ui {

mesh::TetMesh interiorVolume(const wavelet::BSplineField& field, const std::vector<std::size_t>& dims, int levels,
                             double tau, implicit::Method method, double relativeEpsilon, double surfaceTolerance) {
  app::MeshSettings settings = app::meshSettings(app::defaults(app::kReconstruction));
  settings.epsilonRel = relativeEpsilon;
  // NaN: the range of the field on the lattice (as the octree refiner measures it); the octree
  // sees the level set τ at every sample, the cut follows the spline within the default tolerance.
  const mesh::TetMesh tets =
      app::volumeMesh(field, dims, levels, settings, std::numeric_limits<double>::quiet_NaN(), tau);
  return app::volumes(tets, field, tau, method, surfaceTolerance).interior;
}

bool keptByClip(const std::array<double, 3>& c, const std::vector<std::size_t>& dims, const VolumeClip& clip) {
  if (clip.position >= 1.0 || clip.axis < 0 || clip.axis > 2 || std::size_t(clip.axis) >= dims.size()) return true;
  const double extent = double(dims[std::size_t(clip.axis)] - 1);
  return c[std::size_t(clip.axis)] <= clip.position * extent;
}

mesh::TriMesh shrunkenTetrahedra(const mesh::TetMesh& tets, const std::vector<std::size_t>& dims,
                                 const VolumeClip& clip, double scale) {
  mesh::TriMesh out;
  const auto value = mesh::valueProperty(out);
  // Faces opposite vertex 3, 2, 1, 0 of a positively oriented tetrahedron, wound outward.
  constexpr int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& t : tets.tets) {
    std::array<double, 3> c{0, 0, 0};
    for (std::uint32_t i : t)
      for (int a = 0; a < 3; ++a) c[std::size_t(a)] += tets.points[i][std::size_t(a)] / 4.0;
    if (!keptByClip(c, dims, clip)) continue;
    OpenMesh::VertexHandle v[4];
    for (int k = 0; k < 4; ++k) {
      const auto& p = tets.points[t[std::size_t(k)]];
      v[k] = out.add_vertex(mesh::TriMesh::Point(c[0] + scale * (p[0] - c[0]), c[1] + scale * (p[1] - c[1]),
                                                 c[2] + scale * (p[2] - c[2])));
      out.property(value, v[k]) = tets.values[t[std::size_t(k)]];
    }
    for (const auto& f : kFaces) mesh::addTriangle(out, v[f[0]], v[f[1]], v[f[2]]);
  }
  return out;
}

} // namespace splinewave::ui
