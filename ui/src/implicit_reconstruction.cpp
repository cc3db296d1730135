// SPDX-License-Identifier: AGPL-3.0-or-later
// Isolines and isosurfaces for the studio (paper §5.1, §5.2) via the core's implicit module.
#include "splinewave/ui/implicit_reconstruction.hpp"

#include "splinewave/app/implicit_extraction.hpp"
#include "splinewave/implicit/grid_isosurface.hpp"
#include "splinewave/implicit/indexed_surface.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"
#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/interior_volume_view.hpp"
#include "splinewave/ui/method_comparison.hpp"

namespace splinewave::ui {

implicit::Method implicitMethod(const QString& name) {
  if (name == "auto") return implicit::Method::BSpline; // fullGridMethod() for volume isosurfaces on the full grid
  // Version-1 projects spelled marching cubes "marching_cubes"; the schema says "mc".
  return implicit::parseMethod(name == "marching_cubes" ? std::string("mc") : name.toStdString());
}

implicit::Method fullGridMethod(const QString& name) {
  return name == "auto" ? implicit::Method::BSplineCubes : implicitMethod(name);
}

ImplicitResult reconstructImplicit(const ImplicitOptions& options, const grid::Grid& decoded,
                                   const wavelet::BSplineField& field, const mesh::TriMesh* terrain,
                                   int levels) {
  ImplicitResult out;
  if (options.isovalues.empty()) return out;
  const implicit::Method method = implicitMethod(options.method);
  const std::size_t rank = displayRank(decoded);
  if (rank == 2 && decoded.components.empty()) {
    mesh::TriMesh full;
    if (!terrain) {
      full = mesh::uniformGridTriMesh({decoded.dims[0], decoded.dims[1]}, decoded.values);
      terrain = &full;
    }
    app::ImplicitSettings settings;
    settings.isovalues = options.isovalues;
    settings.method = method;
    out.isolines = app::isolines(*terrain, field, settings);
  } else if (rank == 3 && decoded.components.empty()) {
    const std::vector<std::size_t> dims(decoded.dims.begin(), decoded.dims.begin() + 3);
    const grid::NdArray values = implicit::latticeValues(field, dims);
    const double tau = options.isovalues.front();
    if (options.interiorVolume && levels >= 1) {
      auto volume = std::make_shared<const mesh::TetMesh>(interiorVolume(field, dims, levels, tau, method, kInteriorVolumeEpsilon, options.surfaceTolerance));
      out.isosurface = std::make_shared<const mesh::TriMesh>(
          shrunkenTetrahedra(*volume, dims, VolumeClip{options.clipAxis, options.clipPosition}));
      out.interiorVolume = std::move(volume);
      return out;
    }
    if (options.compareMethods) {
      const MethodComparison c = compareIsosurfaceMethods(values, field, tau);
      out.isosurface = c.surfaces;
      out.methodTriangles = c.triangles;
      return out;
    }
    const implicit::IndexedSurface s = app::latticeIsosurface(field, values, tau, fullGridMethod(options.method));
    out.isosurface = std::make_shared<const mesh::TriMesh>(implicit::toTriMesh(s, tau));
  }
  return out;
}

} // namespace splinewave::ui
