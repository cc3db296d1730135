// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave mesh IN(.swv|grid) -o OUT [--epsilon E | --epsilon-rel F | --max-triangles N]
// [--channels K] [--progressive] [--constraints FILE] [--json]`: adaptive meshes by point insertion
// (paper §4) — polylines for curves (§4.1), triangles for terrain (quadtree, §4.2) and parametric
// surfaces (§4.3), tetrahedra for volumes (octree, §4.2) — with true errors against every sample.
// The pipeline is the application layer's; this file maps options and prints.
#include "cli_commands.hpp"
#include "geometry_command.hpp"
#include "settings_options.hpp"

#include "splinewave/app/curve_meshing.hpp"
#include "splinewave/app/surface_meshing.hpp"
#include "splinewave/app/terrain_meshing.hpp"
#include "splinewave/app/volume_meshing.hpp"
#include "splinewave/error.hpp"

#include <memory>
#include <sstream>

namespace splinewave::cli {

namespace {

struct MeshOptions {
  std::string input, output, constraints;
  std::size_t channels = 0;
  bool json = false;
  SettingOptions mesh;
};

void runMesh(const MeshOptions& o) {
  app::Stopwatch clock;
  app::Report report;
  app::checkGeometryPath(o.output, false);
  const app::MeshSettings settings = app::meshSettings(o.mesh.values());
  const app::Source source = openInput(o.input, o.channels);
  app::checkGeometryPath(o.output, false,
                         source.kind == app::DatasetKind::Curve || source.kind == app::DatasetKind::ParametricCurve);
  report.timings["read"] = clock.lap();
  const grid::Grid& g = source.samples;
  report.values = geometryReport(o.input, o.output, source);
  report.values["progressive"] = settings.progressive;
  app::GeometryCounts counts;
  switch (source.kind) {
  case app::DatasetKind::Curve:
  case app::DatasetKind::ParametricCurve: {
    counts = app::writeCurve(o.output, g, app::meshCurve(g, settings, report));
    break;
  }
  case app::DatasetKind::ParametricSurface: {
    const parametric::SurfaceMesh m = app::meshSurface(g, settings, report);
    counts = app::writeGeometry(o.output, g, {.triangles = &m.mesh});
    break;
  }
  case app::DatasetKind::Terrain: {
    const mesh::TriMesh m = app::buildTerrainMesh(source, settings, o.constraints, report);
    clock.lap();
    counts = app::writeGeometry(o.output, g, {.triangles = &m});
    break;
  }
  case app::DatasetKind::Volume: {
    app::checkGeometryPath(o.output, true);
    const mesh::TetMesh tets = app::buildVolumeMesh(source, settings, o.constraints, report);
    clock.lap();
    counts = app::writeGeometry(o.output, g, {.tetrahedra = &tets});
    break;
  }
  case app::DatasetKind::Unsupported:
    throw InvalidArgument(o.input + ": mesh needs a curve, terrain, a parametric surface or a volume (dims " +
                          app::dimsString(g.dims) + ")");
  }
  report.timings["write"] = clock.lap();
  putCounts(report.values, counts);
  std::ostringstream summary;
  summary << o.input << " -> " << o.output << ": " << counts.vertices << " vertices, " << counts.triangles
          << " triangles, " << counts.tetrahedra << " tetrahedra, " << counts.segments << " segments; true max error "
          << report.values["max_error"] << ", RMS " << report.values["rms_error"];
  finishReport(report, o.json, summary.str());
}

Registrar registerMesh([](CLI::App& app) {
  auto o = std::make_shared<MeshOptions>();
  CLI::App* cmd = app.add_subcommand(
      "mesh", "Adaptive polylines / triangles / tetrahedra by point insertion (paper §4), with true errors");
  cmd->add_option("input", o->input, "Input .swv stream or grid (GeoTIFF, NIfTI, raw + sidecar, …)")->required();
  cmd->add_option("-o,--output", o->output, "Output mesh (.obj, .vtu, .vtp, .ply or .stl; volumes: .vtu; curves: .obj, .vtu or .vtp), world coordinates, written atomically")
      ->required();
  cmd->add_option("--channels", o->channels, "Use only the first K channels (coarse to fine); default all");
  cmd->add_option("--constraints", o->constraints,
                  "GeoJSON polylines (world coordinates, optional width) kept densely in the mesh");
  addMeshOptions(cmd, o->mesh);
  cmd->add_flag("--json", o->json, "Print one JSON object with the report on stdout");
  cmd->callback([o] { runMesh(*o); });
});

} // namespace

} // namespace splinewave::cli
