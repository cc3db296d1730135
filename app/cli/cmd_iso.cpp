// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave iso IN -o OUT --tau T[,T2,…] [--method bspline|linear|mc] [--epsilon …] [--json]`:
// isolines of 2-D data (paper §5.1) and isosurfaces of volumes (§5.2), crossings found on the
// continuous B-spline (or, for comparison, by linear interpolation / marching cubes). Without a
// mesh option the full-resolution lattice is used; with one, the adaptive mesh of `mesh`.
#include "cli_commands.hpp"
#include "geometry_command.hpp"
#include "settings_options.hpp"

#include "splinewave/app/implicit_extraction.hpp"
#include "splinewave/app/terrain_meshing.hpp"
#include "splinewave/error.hpp"

#include <algorithm>
#include <memory>
#include <sstream>

namespace splinewave::cli {

namespace {

struct IsoOptions {
  std::string input, output, constraints;
  std::size_t channels = 0;
  bool json = false;
  SettingOptions mesh, implicit;
};

[[noreturn]] void nothingFound(const app::Source& source, const char* what) {
  // Opened without its samples: the stream's header has their range.
  const auto [lo, hi] = source.samplesDecoded ? source.samples.valueRange()
                                              : std::pair(source.decoder->header().valueMin, source.decoder->header().valueMax);
  throw InvalidSetting("isovalues", std::string("no ") + what + " at any of the isovalues (data range " +
                                        std::to_string(lo) + " … " + std::to_string(hi) + ")");
}

void runIso(const IsoOptions& o) {
  app::Stopwatch clock;
  app::Report report;
  const app::ImplicitSettings implicit = app::implicitSettings(o.implicit.values());
  if (implicit.isovalues.empty()) throw InvalidSetting("isovalues", "give at least one isovalue");
  const app::MeshSettings mesh = app::meshSettings(o.mesh.values());
  app::checkGeometryPath(o.output, false);
  // On the full lattice the samples are read once, slab by slab: a stream is opened without them.
  const app::Source source = openInput(o.input, o.channels, mesh.adaptive());
  app::checkGeometryPath(o.output, false, source.kind == app::DatasetKind::Terrain); // isolines are polylines
  report.timings["read"] = clock.lap();
  const grid::Grid& g = source.samples;
  // The field is built inside the extraction (after the samples' pass when they were not decoded).
  report.values = geometryReport(o.input, o.output, source);
  report.values["tau"] = implicit.isovalues;
  const bool fullGridVolume = source.kind != app::DatasetKind::Terrain && !mesh.adaptive();
  report.values["method"] = implicit::methodName(fullGridVolume ? implicit.fullGridMethod() : implicit.method);
  report.values["adaptive_mesh"] = mesh.adaptive();
  app::GeometryCounts counts;
  double distance = 0;
  if (source.kind == app::DatasetKind::Terrain) {
    const std::vector<mesh::Polyline3> lines = app::terrainIsolines(source, mesh, o.constraints, implicit, report);
    clock.lap();
    const wavelet::BSplineField& field = source.finalField();
    if (lines.empty()) nothingFound(source, "isoline");
    std::size_t closed = 0;
    for (const auto& l : lines) closed += l.closed ? 1 : 0;
    report.values["closed_isolines"] = closed;
    report.values["isolines"] = lines.size();
    for (double tau : implicit.isovalues) distance = std::max(distance, app::levelSetDistance(lines, field, tau));
    source.finalCache->reset(); // the writer does not need the field: its coefficients go first
    counts = app::writeGeometry(o.output, g, {.lines = lines});
    report.timings["write"] = clock.lap();
  } else if (source.kind == app::DatasetKind::Volume) {
    const app::IsosurfaceFile file = app::writeIsosurfaces(o.output, source, mesh, o.constraints, implicit, report);
    if (file.counts.triangles == 0) nothingFound(source, "isosurface");
    counts = file.counts;
    distance = file.levelSetDistance;
  } else {
    throw InvalidArgument(o.input + ": iso needs 2-D data (isolines) or a volume (isosurfaces), dims " +
                          app::dimsString(g.dims));
  }
  putCounts(report.values, counts);
  // How far the extracted vertices lie from the continuous function's level set, in samples
  // (|f(v) − τ| / |∇f(v)| on the B-spline; the baselines' vertices are off by their method's error).
  report.values["level_set_distance_max"] = app::jsonNumber(distance);
  // Errors against the samples describe a mesh, not an isoline or isosurface: not reported.
  report.values.erase("max_error");
  report.values.erase("rms_error");
  report.values.erase("samples_checked");
  std::ostringstream summary;
  summary << o.input << " -> " << o.output << ": ";
  if (source.kind == app::DatasetKind::Terrain)
    summary << counts.polylines << " isolines (" << report.values["closed_isolines"] << " closed), " << counts.vertices
            << " points";
  else
    summary << counts.triangles << " triangles, " << counts.vertices << " vertices";
  finishReport(report, o.json, summary.str());
}

Registrar registerIso([](CLI::App& app) {
  auto o = std::make_shared<IsoOptions>();
  CLI::App* cmd = app.add_subcommand("iso", "Isolines (2-D) or isosurfaces (3-D) on the continuous B-spline (paper §5)");
  cmd->add_option("input", o->input, "Input .swv stream or grid")->required();
  cmd->add_option("-o,--output", o->output, "Output (.obj, .vtu, .vtp, .ply or .stl; isolines: .obj, .vtu or .vtp), world coordinates, written atomically")->required();
  addSettingOptions(cmd, app::kImplicit, {"isovalues", "method", "surface_tolerance"}, o->implicit);
  cmd->get_option("--tau")->required();
  cmd->add_option("--channels", o->channels, "Use only the first K channels (coarse to fine); default all");
  cmd->add_option("--constraints", o->constraints, "GeoJSON polylines kept densely in an adaptive mesh");
  addMeshOptions(cmd, o->mesh);
  cmd->add_flag("--json", o->json, "Print one JSON object with the report on stdout");
  cmd->callback([o] { runIso(*o); });
});

} // namespace

} // namespace splinewave::cli
