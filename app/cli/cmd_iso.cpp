// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave iso IN -o OUT.(obj|vtu) --tau T[,T2,…] [--method bspline|linear|mc] [--epsilon …] [--json]`:
// isolines of 2-D data (paper §5.1) and isosurfaces of volumes (§5.2), crossings found on the
// continuous B-spline (or, for comparison, by linear interpolation / marching cubes). Without a
// mesh option the full-resolution lattice is used; with one, the adaptive mesh of `mesh`.
#include "cli_commands.hpp"
#include "field_source.hpp"
#include "geometry_output.hpp"
#include "json_report.hpp"
#include "mesh_builder.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/grid_isosurface.hpp"
#include "splinewave/implicit/isolines.hpp"
#include "splinewave/implicit/marching_tetrahedra.hpp"
#include "splinewave/implicit/method.hpp"

#include <iostream>
#include <memory>

namespace splinewave::cli {

namespace {

struct IsoOptions {
  std::string input, output, method = "bspline";
  std::vector<double> taus;
  std::size_t channels = 0;
  bool json = false;
  double surfaceTolerance = implicit::kDefaultSurfaceTolerance;
  MeshRequest request;
};

void runIso(const IsoOptions& o) {
  Stopwatch clock;
  nlohmann::json timings = nlohmann::json::object();
  if (o.taus.empty()) throw InvalidArgument("--tau: give at least one isovalue");
  const implicit::Method method = implicit::parseMethod(o.method);
  checkGeometryExtension(o.output, false);
  const FieldSource source = openFieldSource(o.input, o.channels);
  timings["read"] = clock.lap();
  const grid::Grid& g = source.samples;
  const wavelet::BSplineField field = source.fieldAt(source.stepsUsed - 1);
  timings["field"] = clock.lap();

  nlohmann::json report = geometryReport(o.input, o.output, source);
  report["tau"] = o.taus;
  report["method"] = implicit::methodName(method);
  if (g.rank() == 2 && g.components.empty()) {
    if (method == implicit::Method::BSplineCubes) throw InvalidArgument("--method bspline-mc: volumes only");
    const mesh::TriMesh m = implicitTriangleMesh(source, o.request, report, timings);
    clock.lap();
    const std::vector<mesh::Polyline3> lines = implicit::extractIsolines(m, &field, o.taus, method);
    timings["isolines"] = clock.lap();
    std::size_t points = 0, closed = 0;
    for (const auto& l : lines) {
      points += l.points.size();
      closed += l.closed ? 1 : 0;
    }
    report["mesh_vertices"] = report["vertices"];
    report["mesh_triangles"] = report["triangles"];
    report["isolines"] = lines.size();
    report["closed_isolines"] = closed;
    report["isoline_points"] = points;
    if (lines.empty()) {
      const auto [lo, hi] = g.valueRange();
      throw InvalidArgument("--tau: no isoline at any of the isovalues (data range " + std::to_string(lo) + " … " +
                            std::to_string(hi) + ")");
    }
    writeGeometry(o.output, source, nullptr, nullptr, lines);
  } else if (g.rank() == 3 && g.components.empty()) {
    // One plain triangle set per τ, written straight out (no OpenMesh TriMesh for millions of
    // triangles).
    std::vector<implicit::IndexedSurface> surfaces;
    if (wantsAdaptiveMesh(o.request)) {
      if (method == implicit::Method::MarchingCubes || method == implicit::Method::BSplineCubes)
        throw InvalidArgument("--method " + o.method +
                              " runs on the full grid: drop --epsilon / --epsilon-rel / --max-triangles");
      const mesh::TetMesh tets = buildVolumeMesh(source, o.request, report, timings);
      clock.lap();
      report["surface_tolerance"] = method == implicit::Method::BSpline ? o.surfaceTolerance : 0.0;
      for (double tau : o.taus) surfaces.push_back(implicit::marchingTetrahedra(tets, &field, tau, method, o.surfaceTolerance));
    } else {
      report["vertices"] = g.size();
      report["tetrahedra"] = 0;
      report["max_error"] = 0.0; // the lattice itself: every sample is a vertex
      report["rms_error"] = 0.0;
      grid::NdArray values(g.dims);
      values.data = g.hasNoData() ? implicit::latticeValues(field, g.dims).data : g.values;
      for (double tau : o.taus) surfaces.push_back(implicit::gridIsosurface(values, &field, tau, method));
    }
    timings["isosurface"] = clock.lap();
    std::vector<mesh::TriangleSet> sets;
    std::size_t points = 0, triangles = 0;
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      sets.push_back({surfaces[i].points, surfaces[i].triangles, o.taus[i]});
      points += surfaces[i].points.size();
      triangles += surfaces[i].triangles.size();
    }
    report["mesh_vertices"] = report["vertices"];
    report["surface_vertices"] = points;
    report["triangles"] = triangles;
    if (triangles == 0) {
      const auto [lo, hi] = g.valueRange();
      throw InvalidArgument("--tau: no isosurface at any of the isovalues (data range " + std::to_string(lo) + " … " +
                            std::to_string(hi) + ")");
    }
    writeGeometry(o.output, source, nullptr, nullptr, {}, sets);
  } else {
    throw InvalidArgument(o.input + ": iso needs 2-D data (isolines) or a volume (isosurfaces), dims " +
                          dimsString(g.dims));
  }
  timings["write"] = clock.lap();
  report["timings_ms"] = timings;
  if (o.json) {
    printJson(report);
    return;
  }
  std::cout << o.input << " -> " << o.output << ": ";
  if (report.contains("isolines"))
    std::cout << report["isolines"] << " isolines (" << report["closed_isolines"] << " closed), "
              << report["isoline_points"] << " points\n";
  else
    std::cout << report["triangles"] << " triangles, " << report["surface_vertices"] << " vertices\n";
}

Registrar registerIso([](CLI::App& app) {
  auto o = std::make_shared<IsoOptions>();
  CLI::App* cmd = app.add_subcommand("iso", "Isolines (2-D) or isosurfaces (3-D) on the continuous B-spline (paper §5)");
  cmd->add_option("input", o->input, "Input .swv stream or grid")->required();
  cmd->add_option("-o,--output", o->output, "Output (.obj or .vtu), world coordinates, written atomically")->required();
  cmd->add_option("--tau", o->taus, "Isovalue(s), comma separated")->required()->delimiter(',');
  cmd->add_option("--method", o->method,
                  "bspline: crossings by bracketed search on the B-spline (default); linear: linear interpolation; "
                  "mc: marching cubes (volumes, full grid); bspline-mc: marching cubes with the B-spline crossings "
                  "(volumes, full grid: a third of the vertices of bspline's tetrahedra, the fastest)")
      ->check(CLI::IsMember({"bspline", "linear", "mc", "bspline-mc"}));
  cmd->add_option("--surface-tolerance", o->surfaceTolerance,
                  "Adaptive volume meshes, bspline: refine where τ crosses until the triangles are within this many "
                  "samples of the B-spline's level set (default 0.01; 0: the mesh as it is)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--channels", o->channels, "Use only the first K channels (coarse to fine); default all");
  addMeshOptions(cmd, o->request);
  cmd->add_flag("--json", o->json, "Print one JSON object with the report on stdout");
  cmd->callback([o] { runIso(*o); });
});

} // namespace

} // namespace splinewave::cli
