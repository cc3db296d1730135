// SPDX-License-Identifier: AGPL-3.0-or-later
// Display surfaces of large isosurfaces: the B-spline field contoured on a strided lattice.
#include "splinewave/ui/isosurface_display.hpp"

#include "splinewave/implicit/grid_isosurface.hpp"
#include "splinewave/implicit/indexed_surface.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::ui {

DisplayMesh isosurfaceDisplayMesh(const std::shared_ptr<const mesh::TriMesh>& trueMesh, const wavelet::BSplineField& field,
                                  const std::vector<std::size_t>& dims, double tau, const DisplayDetail& detail,
                                  std::size_t* stride) {
  DisplayMesh out;
  out.mesh = trueMesh;
  if (stride) *stride = 1;
  if (!trueMesh || dims.size() != 3 || trueMesh->n_faces() <= detail.isosurfaceBudget) return out;
  const std::size_t budget = std::max<std::size_t>(detail.isosurfaceBudget, 1);
  // Triangles scale with the area of the surface in lattice cells, i.e. ~ 1/s².
  std::size_t s = std::max<std::size_t>(2, std::size_t(std::ceil(std::sqrt(double(trueMesh->n_faces()) / double(budget)))));
  const std::size_t smallest = *std::min_element(dims.begin(), dims.end());
  for (; s < smallest; ++s) {
    std::vector<std::vector<double>> coords(3);
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t i = 0; i < dims[a]; i += s) coords[a].push_back(double(i));
    if (coords[0].size() < 2 || coords[1].size() < 2 || coords[2].size() < 2) break;
    const grid::NdArray values = field.evaluateLattice(coords);
    implicit::IndexedSurface surface = implicit::gridIsosurface(values, nullptr, tau, implicit::Method::Linear);
    if (surface.triangles.size() > budget) continue;
    for (auto& p : surface.points)
      for (double& x : p) x *= double(s); // coarse lattice index → sample index
    out.mesh = std::make_shared<const mesh::TriMesh>(implicit::toTriMesh(surface, tau));
    out.simplified = true;
    if (stride) *stride = s;
    return out;
  }
  return out; // nothing coarser fits: draw the true surface
}

} // namespace splinewave::ui
