// SPDX-License-Identifier: AGPL-3.0-or-later
// Isolines, isosurfaces and regions (paper §5) assembled once for the command line and the studio.
#include "splinewave/app/implicit_extraction.hpp"

#include "splinewave/app/geometry_output.hpp"
#include "splinewave/app/terrain_meshing.hpp"
#include "splinewave/app/volume_meshing.hpp"
#include "splinewave/error.hpp"
#include "splinewave/implicit/edge_crossing.hpp"
#include "splinewave/implicit/grid_isosurface.hpp"
#include "splinewave/implicit/isolines.hpp"
#include "splinewave/implicit/lattice_isolines.hpp"
#include "splinewave/implicit/marching_tetrahedra.hpp"
#include "splinewave/mesh/mesh_format.hpp"
#include "splinewave/mesh/obj_writer.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace splinewave::app {

namespace {

double pointDistance(const wavelet::BSplineField& field, const std::array<double, 3>& p, std::size_t rank, double tau) {
  std::array<double, 3> gradient{0, 0, 0};
  const double f = field.valueAndGradient(std::span<const double>(p.data(), rank), std::span<double>(gradient.data(), rank));
  double g2 = 0;
  for (std::size_t a = 0; a < rank; ++a) g2 += gradient[a] * gradient[a];
  const double d = std::abs(f - tau);
  return g2 > 0 ? d / std::sqrt(g2) : (d > 0 ? INFINITY : 0.0);
}

/// isInterior(sample, τ) of every sample for each τ of \p taus, from the decoder of a source
/// opened without its samples: one pass of slabs, 1 byte a sample per isovalue. Builds the
/// source's finalField() on the way (Source::readSamplesOnce: from the same synthesis, the
/// decoded channels released, when the source owns its decoder).
std::vector<std::vector<std::uint8_t>> interiorFlags(const Source& source, std::span<const double> taus) {
  const std::size_t n = source.samples.size();
  std::vector<std::vector<std::uint8_t>> flags(taus.size(), std::vector<std::uint8_t>(n));
  source.readSamplesOnce([&](std::size_t first, std::span<const double> values) {
    for (std::size_t t = 0; t < taus.size(); ++t)
      for (std::size_t i = 0; i < values.size(); ++i) flags[t][first + i] = implicit::isInterior(values[i], taus[t]);
  });
  return flags;
}

/// Whether isosurfaces() takes the interior flags of a source opened without its samples (the
/// crossings on the function, the samples only say which side they are on).
bool isosurfacesFromFlags(const Source& source, const MeshSettings& mesh, const ImplicitSettings& implicit) {
  const implicit::Method method = implicit.fullGridMethod();
  return !mesh.adaptive() && !source.samplesDecoded && !source.samples.hasNoData() &&
         (method == implicit::Method::BSpline || method == implicit::Method::BSplineCubes);
}

/// The source's samples: its own, or decoded into \p holder when it was opened without them.
const grid::Grid& samplesOf(const Source& source, std::optional<grid::Grid>& holder) {
  if (source.samplesDecoded) return source.samples;
  holder = source.decoder->grid(source.stepsUsed);
  return *holder;
}

} // namespace

std::vector<mesh::Polyline3> isolines(const mesh::TriMesh& m, const wavelet::BSplineField& field,
                                      const ImplicitSettings& implicit) {
  if (implicit.method == implicit::Method::BSplineCubes)
    throw InvalidSetting("method", "bspline-mc is for volumes; isolines take bspline or linear");
  return implicit::extractIsolines(m, &field, implicit.isovalues, implicit.method);
}

std::vector<mesh::Polyline3> terrainIsolines(const Source& source, const MeshSettings& mesh, const std::string& geojsonPath,
                                             const ImplicitSettings& implicit, Report& report) {
  if (mesh.adaptive()) {
    const wavelet::BSplineField& field = source.finalField();
    const mesh::TriMesh m = implicitTriangleMesh(source, mesh, geojsonPath, report);
    report.values["mesh_vertices"] = m.n_vertices();
    report.values["mesh_triangles"] = m.n_faces();
    Stopwatch clock;
    std::vector<mesh::Polyline3> lines = isolines(m, field, implicit);
    report.timings["isolines"] = clock.lap();
    return lines;
  }
  if (implicit.method == implicit::Method::BSplineCubes)
    throw InvalidSetting("method", "bspline-mc is for volumes; isolines take bspline or linear");
  const std::size_t nx = source.samples.dims[0], ny = source.samples.dims[1];
  report.values["epsilon"] = 0.0; // every sample is a vertex: the lattice itself
  report.values["mesh_vertices"] = nx * ny;
  report.values["mesh_triangles"] = 2 * (nx - 1) * (ny - 1);
  Stopwatch clock;
  std::vector<mesh::Polyline3> lines;
  if (!source.samplesDecoded && implicit.method == implicit::Method::BSpline) {
    // Crossings on the function: the samples only say which side they are on.
    auto flags = interiorFlags(source, implicit.isovalues);
    const wavelet::BSplineField& field = source.finalField();
    lines = implicit::latticeIsolines({nx, ny}, std::move(flags), field, implicit.isovalues);
  } else {
    std::optional<grid::Grid> holder;
    const grid::Grid& g = samplesOf(source, holder);
    lines = implicit::latticeIsolines({nx, ny}, g.values, &source.finalField(), implicit.isovalues, implicit.method);
  }
  report.timings["isolines"] = clock.lap();
  return lines;
}

implicit::IndexedSurface latticeIsosurface(const wavelet::BSplineField& field, const grid::NdArray& lattice, double tau,
                                           implicit::Method method) {
  return implicit::gridIsosurface(lattice, &field, tau, method);
}

std::vector<implicit::IndexedSurface> isosurfaces(const Source& source, const MeshSettings& mesh,
                                                  const std::string& geojsonPath, const ImplicitSettings& implicit,
                                                  Report& report) {
  const grid::Grid& g = source.samples;
  std::vector<implicit::IndexedSurface> surfaces;
  if (mesh.adaptive()) {
    const wavelet::BSplineField& field = source.finalField();
    if (implicit.method == implicit::Method::MarchingCubes || implicit.method == implicit::Method::BSplineCubes)
      throw InvalidSetting("method", "marching cubes runs on the full grid: give no threshold, or use bspline / linear");
    const mesh::TetMesh tets = buildVolumeMesh(source, mesh, geojsonPath, report);
    report.values["mesh_tetrahedra"] = tets.tetCount();
    report.values["surface_tolerance"] = implicit.method == implicit::Method::BSpline ? implicit.surfaceTolerance : 0.0;
    Stopwatch clock;
    for (double tau : implicit.isovalues)
      surfaces.push_back(implicit::marchingTetrahedra(tets, &field, tau, implicit.method, implicit.surfaceTolerance));
    report.timings["isosurface"] = clock.lap();
    return surfaces;
  }
  Stopwatch clock;
  const std::vector<std::size_t> dims(g.dims.begin(), g.dims.begin() + 3);
  if (isosurfacesFromFlags(source, mesh, implicit)) {
    // Crossings on the function: the samples only say which side they are on (1 byte each).
    const auto flags = interiorFlags(source, implicit.isovalues);
    const wavelet::BSplineField& field = source.finalField();
    for (std::size_t t = 0; t < implicit.isovalues.size(); ++t)
      surfaces.push_back(implicit::gridIsosurface(flags[t], {dims[0], dims[1], dims[2]}, field, implicit.isovalues[t],
                                                  implicit.fullGridMethod()));
    report.timings["isosurface"] = clock.lap();
    return surfaces;
  }
  std::optional<grid::Grid> holder;
  const grid::Grid& samples = g.hasNoData() ? g : samplesOf(source, holder);
  const wavelet::BSplineField& field = source.finalField();
  // With no-data the samples hold the smooth fill's holes: the lattice comes from the function.
  // Otherwise the samples are the lattice, used in place (no copy of the grid).
  const grid::NdArray filled = g.hasNoData() ? implicit::latticeValues(field, dims) : grid::NdArray();
  const std::span<const double> lattice = g.hasNoData() ? std::span<const double>(filled.data) : std::span<const double>(samples.values);
  for (double tau : implicit.isovalues)
    surfaces.push_back(implicit::gridIsosurface(lattice, {dims[0], dims[1], dims[2]}, &field, tau, implicit.fullGridMethod()));
  report.timings["isosurface"] = clock.lap();
  return surfaces;
}

IsosurfaceFile writeIsosurfaces(const std::string& path, const Source& source, const MeshSettings& mesh,
                                const std::string& geojsonPath, const ImplicitSettings& implicit, Report& report) {
  IsosurfaceFile result;
  const grid::Grid& g = source.samples;
  if (isosurfacesFromFlags(source, mesh, implicit) && mesh::meshFormatOf(path) == mesh::MeshFormat::Obj) {
    // Streamed: each chunk of cube layers goes to the file (points) and its temporary (faces)
    // as soon as it is extracted, its level-set distance measured on the way.
    Stopwatch clock;
    const std::array<std::size_t, 3> dims{g.dims[0], g.dims[1], g.dims[2]};
    const auto flags = interiorFlags(source, implicit.isovalues);
    const wavelet::BSplineField& field = source.finalField();
    mesh::ObjStreamWriter out(path, mesh::WorldTransform::forGrid(g));
    for (std::size_t t = 0; t < implicit.isovalues.size(); ++t) {
      const double tau = implicit.isovalues[t];
      out.beginSet();
      implicit::gridIsosurface(flags[t], dims, field, tau, implicit.fullGridMethod(),
                               [&](std::span<const std::array<double, 3>> points,
                                   std::span<const std::array<std::uint32_t, 3>> triangles) {
                                 for (const auto& p : points)
                                   result.levelSetDistance = std::max(result.levelSetDistance, pointDistance(field, p, 3, tau));
                                 out.points(points);
                                 out.triangles(triangles);
                               });
    }
    report.timings["isosurface"] = clock.lap(); // with the distance and the streamed writes
    source.finalCache->reset();
    result.counts.vertices = out.counts().points;
    result.counts.triangles = out.counts().triangles;
    result.counts.format = "obj";
    if (result.counts.triangles == 0) return result; // nothing written (the temporaries go)
    const mesh::MeshCounts written = out.commit();
    result.counts.vertices = written.points;
    result.counts.triangles = written.triangles;
    report.timings["write"] = clock.lap();
    return result;
  }
  Stopwatch clock;
  const std::vector<implicit::IndexedSurface> surfaces = isosurfaces(source, mesh, geojsonPath, implicit, report);
  clock.lap(); // isosurfaces() reports its own time
  const wavelet::BSplineField& field = source.finalField();
  std::vector<mesh::TriangleSet> sets;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    sets.push_back({surfaces[i].points, surfaces[i].triangles, implicit.isovalues[i]});
    result.levelSetDistance = std::max(result.levelSetDistance, levelSetDistance(surfaces[i], field, implicit.isovalues[i]));
  }
  report.timings["distance"] = clock.lap();
  source.finalCache->reset(); // the writer does not need the field: its coefficients go first
  result.counts = countGeometry({.triangleSets = sets});
  if (result.counts.triangles == 0) return result;
  clock.lap();
  result.counts = writeGeometry(path, g, {.triangleSets = sets});
  report.timings["write"] = clock.lap();
  return result;
}

double levelSetDistance(const implicit::IndexedSurface& surface, const wavelet::BSplineField& field, double tau) {
  double worst = 0;
  for (const auto& p : surface.points) worst = std::max(worst, pointDistance(field, p, 3, tau));
  return worst;
}

double levelSetDistance(const std::vector<mesh::Polyline3>& lines, const wavelet::BSplineField& field, double tau) {
  double worst = 0;
  for (const auto& l : lines) {
    if (l.value != tau) continue;
    for (const auto& p : l.points) worst = std::max(worst, pointDistance(field, {p[0], p[1], 0.0}, 2, tau));
  }
  return worst;
}

implicit::Regions regions(const mesh::TriMesh& m, const wavelet::BSplineField& field, double tau, implicit::Method method) {
  if (method == implicit::Method::MarchingCubes || method == implicit::Method::BSplineCubes)
    throw InvalidSetting("method", "regions are cut on a mesh: use bspline or linear");
  return implicit::splitRegions(m, &field, tau, method);
}

implicit::Volumes volumes(const mesh::TetMesh& tets, const wavelet::BSplineField& field, double tau,
                          implicit::Method method, double tolerance) {
  if (method == implicit::Method::MarchingCubes || method == implicit::Method::BSplineCubes)
    throw InvalidSetting("method", "regions are cut on a mesh: use bspline or linear");
  return implicit::splitVolume(tets, &field, tau, method, tolerance);
}

} // namespace splinewave::app
