// SPDX-License-Identifier: AGPL-3.0-or-later
// Parametric surfaces by point insertion (paper §4.3) with thresholds from the settings.
#include "splinewave/app/surface_meshing.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_error.hpp"

#include <cmath>

namespace splinewave::app {

parametric::SurfaceMesh meshSurface(const grid::Grid& g, const MeshSettings& settings, Report& report) {
  Stopwatch clock;
  if (settings.maxTriangles > 0)
    throw InvalidSetting("max_triangles", "parametric surfaces take a threshold, not an element budget");
  parametric::SurfaceInsertionSettings s;
  s.relativeToDiagonal = !settings.epsilon.has_value();
  s.epsilon0 = settings.epsilon ? *settings.epsilon : settings.epsilonRel.value_or(settings.defaultEpsilonRel);
  s.splitTest = settings.splitTest;
  parametric::SurfaceMesh m = parametric::insertSurfacePoints(g, s);
  report.timings["insert"] = clock.lap();
  report.values["epsilon"] = m.epsilon;
  report.values["diagonal"] = m.diagonal;
  report.values["full_grid_triangles"] = m.fullGridTriangles;
  report.values["max_error"] = jsonNumber(m.maxError);
  // RMS of the 3-D distance at every (u, v) sample: per coordinate, the mesh in parameter space
  // with that coordinate as height, scored like a terrain.
  const std::size_t nu = g.dims[0], nv = g.dims[1];
  double sumSq = 0.0;
  for (std::size_t c = 0; c < 3; ++c) {
    mesh::TriMesh param = m.mesh;
    for (auto v : param.vertices()) {
      const auto sample = std::size_t(m.vertexSample[std::size_t(v.idx())]);
      param.set_point(v, mesh::TriMesh::Point(double(sample % nu), double(sample / nu), g.values[sample + nu * nv * c]));
    }
    const auto e = mesh::verticalError(param, std::span<const double>(g.values).subspan(nu * nv * c, nu * nv), nu, nv);
    sumSq += e.rmsError * e.rmsError;
  }
  report.values["rms_error"] = jsonNumber(std::sqrt(sumSq));
  report.timings["error"] = clock.lap();
  return m;
}

} // namespace splinewave::app
