// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave region IN -o OUT --tau T --side interior|exterior [--method …] [--json]`:
// interior (f > τ) or exterior regions — triangles cut along the isoline for 2-D data (paper
// Fig. 16a), tetrahedra cut along the isosurface by Table 3 for volumes (Fig. 16b).
#include "cli_commands.hpp"
#include "geometry_command.hpp"
#include "settings_options.hpp"

#include "splinewave/app/implicit_extraction.hpp"
#include "splinewave/app/terrain_meshing.hpp"
#include "splinewave/app/volume_meshing.hpp"
#include "splinewave/error.hpp"

#include <memory>
#include <sstream>

namespace splinewave::cli {

namespace {

struct RegionOptions {
  std::string input, output, constraints;
  std::size_t channels = 0;
  bool json = false;
  SettingOptions mesh, implicit;
};

void runRegion(const RegionOptions& o) {
  app::Stopwatch clock;
  app::Report report;
  const app::ImplicitSettings implicit = app::implicitSettings(o.implicit.values());
  if (implicit.isovalues.size() != 1) throw InvalidSetting("isovalues", "a region takes exactly one isovalue");
  const double tau = implicit.isovalues.front();
  if (implicit.method == implicit::Method::MarchingCubes || implicit.method == implicit::Method::BSplineCubes)
    throw InvalidSetting("method", "regions are cut on a mesh: use bspline or linear");
  const app::MeshSettings mesh = app::meshSettings(o.mesh.values());
  const app::Source source = openInput(o.input, o.channels);
  const grid::Grid& g = source.samples;
  app::checkGeometryPath(o.output, source.kind == app::DatasetKind::Volume);
  report.timings["read"] = clock.lap();
  const wavelet::BSplineField& field = source.finalField();
  report.timings["field"] = clock.lap();
  report.values = geometryReport(o.input, o.output, source);
  report.values["tau"] = tau;
  report.values["side"] = implicit.interior ? "interior" : "exterior";
  report.values["method"] = implicit::methodName(implicit.method);
  const auto [lo, hi] = g.valueRange();
  const std::string empty = "the " + std::string(implicit.interior ? "interior" : "exterior") +
                            " side is empty (data range " + std::to_string(lo) + " … " + std::to_string(hi) + ")";
  app::GeometryCounts counts;
  if (source.kind == app::DatasetKind::Terrain) {
    const mesh::TriMesh m = app::implicitTriangleMesh(source, mesh, o.constraints, report);
    report.values["mesh_triangles"] = m.n_faces();
    clock.lap();
    const implicit::Regions r = app::regions(m, field, tau, implicit.method);
    report.timings["split"] = clock.lap();
    const mesh::TriMesh& chosen = implicit.interior ? r.interior : r.exterior;
    report.values["other_side_triangles"] = (implicit.interior ? r.exterior : r.interior).n_faces();
    if (chosen.n_faces() == 0) throw InvalidSetting("isovalues", empty);
    counts = app::writeGeometry(o.output, g, {.triangles = &chosen});
  } else if (source.kind == app::DatasetKind::Volume) {
    // The octree also sees the level set at every sample.
    const mesh::TetMesh tets = app::buildVolumeMesh(source, mesh, o.constraints, report, tau);
    report.values["mesh_tetrahedra"] = tets.tetCount();
    clock.lap();
    const implicit::Volumes v = app::volumes(tets, field, tau, implicit.method, implicit.surfaceTolerance);
    report.timings["split"] = clock.lap();
    const mesh::TetMesh& chosen = implicit.interior ? v.interior : v.exterior;
    // Sample-index units (voxels): the function's sides, and the output tetrahedra's volume.
    report.values["volume"] = implicit.interior ? v.interiorVolume : v.exteriorVolume;
    report.values["other_side_volume"] = implicit.interior ? v.exteriorVolume : v.interiorVolume;
    report.values["mesh_volume"] = mesh::totalVolume(chosen);
    report.values["surface_tolerance"] = v.tolerance;
    report.values["bisected_edges"] = v.refinement.bisectedEdges;
    report.values["unresolved_tetrahedra"] = v.refinement.unresolvedTetrahedra;
    report.values["unresolved_deviation"] = v.refinement.unresolvedDeviation;
    report.values["refinement_budget_reached"] = v.refinement.budgetReached;
    if (chosen.tetCount() == 0) throw InvalidSetting("isovalues", empty);
    counts = app::writeGeometry(o.output, g, {.tetrahedra = &chosen});
  } else {
    throw InvalidArgument(o.input + ": region needs 2-D data or a volume, dims " + app::dimsString(g.dims));
  }
  report.timings["write"] = clock.lap();
  putCounts(report.values, counts);
  std::ostringstream summary;
  summary << o.input << " -> " << o.output << ": " << report.values["side"].get<std::string>() << " of τ = " << tau
          << ", " << counts.triangles << " triangles, " << counts.tetrahedra << " tetrahedra";
  finishReport(report, o.json, summary.str());
}

Registrar registerRegion([](CLI::App& app) {
  auto o = std::make_shared<RegionOptions>();
  CLI::App* cmd = app.add_subcommand("region", "Interior (f > τ) or exterior regions / volumes (paper §5, Fig. 16, Table 3)");
  cmd->add_option("input", o->input, "Input .swv stream or grid")->required();
  cmd->add_option("-o,--output", o->output, "Output (.obj, .vtu, .vtp, .ply or .stl; volumes need .vtu), world coordinates")->required();
  addSettingOptions(cmd, app::kImplicit, {"isovalues", "side", "method", "surface_tolerance"}, o->implicit);
  cmd->get_option("--tau")->required();
  cmd->add_option("--channels", o->channels, "Use only the first K channels (coarse to fine); default all");
  cmd->add_option("--constraints", o->constraints, "GeoJSON polylines kept densely in the mesh");
  addMeshOptions(cmd, o->mesh);
  cmd->add_flag("--json", o->json, "Print one JSON object with the report on stdout");
  cmd->callback([o] { runRegion(*o); });
});

} // namespace

} // namespace splinewave::cli
