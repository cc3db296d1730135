// SPDX-License-Identifier: AGPL-3.0-or-later
// B-spline, linear and marching-cubes isosurfaces side by side through implicit::gridIsosurface.
#include "splinewave/ui/method_comparison.hpp"

#include "splinewave/implicit/grid_isosurface.hpp"
#include "splinewave/implicit/indexed_surface.hpp"

namespace splinewave::ui {

MethodComparison compareIsosurfaceMethods(const grid::NdArray& values, const wavelet::BSplineField& field,
                                          double tau) {
  MethodComparison out;
  implicit::IndexedSurface all;
  const double step = (1.0 + kComparisonGap) * double(values.dims.at(0) - 1);
  for (std::size_t i = 0; i < kComparedMethods.size(); ++i) {
    const implicit::IndexedSurface s = implicit::gridIsosurface(values, &field, tau, kComparedMethods[i]);
    out.triangles[i] = s.triangles.size();
    const auto offset = std::uint32_t(all.points.size());
    for (auto p : s.points) {
      p[0] += double(i) * step;
      all.points.push_back(p);
    }
    for (const auto& t : s.triangles) all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  out.surfaces = std::make_shared<const mesh::TriMesh>(implicit::toTriMesh(all, tau));
  return out;
}

} // namespace splinewave::ui
