// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave region IN -o OUT.(obj|vtu) --tau T --side interior|exterior [--method …] [--json]`:
// interior (f > τ) or exterior regions — triangles cut along the isoline for 2-D data (paper
// Fig. 16a), tetrahedra cut along the isosurface by Table 3 for volumes (Fig. 16b).
#include "cli_commands.hpp"
#include "field_source.hpp"
#include "geometry_output.hpp"
#include "json_report.hpp"
#include "mesh_builder.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/interior_volume.hpp"
#include "splinewave/implicit/method.hpp"
#include "splinewave/implicit/regions.hpp"

#include <iostream>
#include <memory>

namespace splinewave::cli {

namespace {

struct RegionOptions {
  std::string input, output, side = "interior", method = "bspline";
  double tau = 0.0;
  double surfaceTolerance = implicit::kDefaultSurfaceTolerance;
  std::size_t channels = 0;
  bool json = false;
  MeshRequest request;
};

std::string emptySide(const RegionOptions& o, const grid::Grid& g) {
  const auto [lo, hi] = g.valueRange();
  return "--tau " + std::to_string(o.tau) + ": the " + o.side + " side is empty (data range " + std::to_string(lo) +
         " … " + std::to_string(hi) + ")";
}

void runRegion(const RegionOptions& o) {
  Stopwatch clock;
  nlohmann::json timings = nlohmann::json::object();
  const implicit::Method method = implicit::parseMethod(o.method);
  if (method == implicit::Method::MarchingCubes || method == implicit::Method::BSplineCubes)
    throw InvalidArgument("--method mc: regions are cut on a mesh; use bspline or linear");
  const bool interior = o.side == "interior";
  const FieldSource source = openFieldSource(o.input, o.channels);
  const grid::Grid& g = source.samples;
  checkGeometryExtension(o.output, g.rank() == 3);
  timings["read"] = clock.lap();
  const wavelet::BSplineField field = source.fieldAt(source.stepsUsed - 1);
  timings["field"] = clock.lap();

  nlohmann::json report = geometryReport(o.input, o.output, source);
  report["tau"] = o.tau;
  report["side"] = o.side;
  report["method"] = implicit::methodName(method);
  if (g.rank() == 2 && g.components.empty()) {
    const mesh::TriMesh m = implicitTriangleMesh(source, o.request, report, timings);
    clock.lap();
    implicit::Regions r = implicit::splitRegions(m, &field, o.tau, method);
    timings["split"] = clock.lap();
    const mesh::TriMesh& chosen = interior ? r.interior : r.exterior;
    report["mesh_triangles"] = report["triangles"];
    report["vertices"] = chosen.n_vertices();
    report["triangles"] = chosen.n_faces();
    report["other_side_triangles"] = (interior ? r.exterior : r.interior).n_faces();
    if (chosen.n_faces() == 0) throw InvalidArgument(emptySide(o, g));
    writeGeometry(o.output, source, &chosen, nullptr, {});
  } else if (g.rank() == 3 && g.components.empty()) {
    MeshRequest request = o.request;
    request.isovalue = o.tau;
    const mesh::TetMesh tets = buildVolumeMesh(source, request, report, timings);
    clock.lap();
    implicit::Volumes v = implicit::splitVolume(tets, &field, o.tau, method, o.surfaceTolerance);
    timings["split"] = clock.lap();
    const mesh::TetMesh& chosen = interior ? v.interior : v.exterior;
    report["mesh_tetrahedra"] = report["tetrahedra"];
    report["vertices"] = chosen.pointCount();
    report["tetrahedra"] = chosen.tetCount();
    // Sample-index units (voxels); the function's sides, and the output tetrahedra's volume.
    report["volume"] = interior ? v.interiorVolume : v.exteriorVolume;
    report["other_side_volume"] = interior ? v.exteriorVolume : v.interiorVolume;
    report["mesh_volume"] = mesh::totalVolume(chosen);
    report["surface_tolerance"] = v.tolerance;
    report["bisected_edges"] = v.refinement.bisectedEdges;
    report["unresolved_tetrahedra"] = v.refinement.unresolvedTetrahedra;
    report["unresolved_deviation"] = v.refinement.unresolvedDeviation;
    report["refinement_budget_reached"] = v.refinement.budgetReached;
    if (chosen.tetCount() == 0) throw InvalidArgument(emptySide(o, g));
    writeGeometry(o.output, source, nullptr, &chosen, {});
  } else {
    throw InvalidArgument(o.input + ": region needs 2-D data or a volume, dims " + dimsString(g.dims));
  }
  timings["write"] = clock.lap();
  report["timings_ms"] = timings;
  if (o.json) {
    printJson(report);
    return;
  }
  std::cout << o.input << " -> " << o.output << ": " << o.side << " of τ = " << o.tau << ", " << report["triangles"]
            << " triangles, " << report["tetrahedra"] << " tetrahedra\n";
}

Registrar registerRegion([](CLI::App& app) {
  auto o = std::make_shared<RegionOptions>();
  CLI::App* cmd = app.add_subcommand("region", "Interior (f > τ) or exterior regions / volumes (paper §5, Fig. 16, Table 3)");
  cmd->add_option("input", o->input, "Input .swv stream or grid")->required();
  cmd->add_option("-o,--output", o->output, "Output (.obj or .vtu; volumes need .vtu), world coordinates")->required();
  cmd->add_option("--tau", o->tau, "Isovalue τ")->required();
  cmd->add_option("--side", o->side, "interior (f > τ, default) or exterior (f ≤ τ)")
      ->check(CLI::IsMember({"interior", "exterior"}));
  cmd->add_option("--method", o->method, "bspline (default) or linear crossings")
      ->check(CLI::IsMember({"bspline", "linear"}));
  cmd->add_option("--surface-tolerance", o->surfaceTolerance,
                  "Volumes, bspline: refine where τ crosses until the cut is within this many samples of the "
                  "B-spline's level set, volumes exact to it (default 0.01; 0: the mesh as it is)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--channels", o->channels, "Use only the first K channels (coarse to fine); default all");
  addMeshOptions(cmd, o->request);
  cmd->add_flag("--json", o->json, "Print one JSON object with the report on stdout");
  cmd->callback([o] { runRegion(*o); });
});

} // namespace

} // namespace splinewave::cli
