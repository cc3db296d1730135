// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave mesh IN(.swv|grid) -o OUT.(obj|vtu) [--epsilon E | --epsilon-rel F | --max-triangles N]
// [--channels K] [--progressive] [--constraints FILE] [--json]`: adaptive meshes by point insertion
// (paper §4): triangles for terrain (quadtree), with the true vertical error against every sample.
#include "cli_commands.hpp"
#include "field_source.hpp"
#include "geometry_output.hpp"
#include "json_report.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/mesh/progressive_refiner.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

namespace splinewave::cli {

namespace {

struct MeshOptions {
  std::string input, output, constraints, splitTest = "all";
  std::optional<double> epsilon, epsilonRel;
  std::size_t maxTriangles = 0, channels = 0;
  bool progressive = false, json = false, keepNoData = false;
};

/// The threshold options as the core's target; exactly one may be given (default: 0.5 % of the range).
std::pair<mesh::ErrorTarget, double> errorTarget(const MeshOptions& o) {
  const int given = int(o.epsilon.has_value()) + int(o.epsilonRel.has_value()) + int(o.maxTriangles > 0);
  if (given > 1) throw InvalidArgument("give one of --epsilon, --epsilon-rel and --max-triangles");
  if (o.epsilon) {
    if (!(*o.epsilon >= 0)) throw InvalidArgument("--epsilon: must be ≥ 0");
    return {mesh::ErrorTarget::Absolute, *o.epsilon};
  }
  if (o.maxTriangles > 0) return {mesh::ErrorTarget::TriangleBudget, 0.0};
  const double rel = o.epsilonRel.value_or(0.005);
  if (!(rel >= 0)) throw InvalidArgument("--epsilon-rel: must be ≥ 0");
  return {mesh::ErrorTarget::RelativeToRange, rel};
}

nlohmann::json errorJson(const mesh::VerticalError& e) {
  return {{"max_error", jsonNumber(e.maxError)}, {"rms_error", jsonNumber(e.rmsError)}, {"samples_checked", e.covered}};
}

void runTerrain(const MeshOptions& o, const FieldSource& source, nlohmann::json& report, nlohmann::json& timings,
                Stopwatch& clock) {
  const grid::Grid& g = source.samples;
  const std::size_t n0 = g.dims[0], n1 = g.dims[1];
  const auto [target, epsilon] = errorTarget(o);
  const wavelet::BSplineField final = source.fieldAt(source.stepsUsed - 1);
  const std::vector<constraint::Polyline> constraints = gatherConstraints(source, o.constraints, final);
  const mesh::SplitTest test = o.splitTest == "paper" ? mesh::SplitTest::NextLevelVertices : mesh::SplitTest::AllSamples;
  timings["field"] = clock.lap();

  mesh::TerrainMesh terrain;
  if (o.progressive) {
    mesh::ProgressiveSettings ps;
    ps.target = target;
    ps.epsilon0 = epsilon;
    ps.maxTriangles = o.maxTriangles;
    ps.splitTest = test;
    ps.constraints = constraints;
    ps.noDataMask = g.noData;
    if (target == mesh::ErrorTarget::RelativeToRange) {
      const auto [lo, hi] = g.valueRange();
      ps.valueRange = hi - lo;
    }
    mesh::ProgressiveRefiner refiner(source.plan, ps);
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t s = 0; s < source.stepsUsed; ++s) {
      Stopwatch step;
      const wavelet::BSplineField f = source.fieldAt(s);
      const double evalMs = step.lap();
      const mesh::TerrainMesh& m = refiner.refine(f, int(s));
      steps.push_back({{"step", s},
                       {"epsilon", jsonNumber(refiner.threshold(int(s)))},
                       {"triangles", m.mesh.n_faces()},
                       {"vertices", m.mesh.n_vertices()},
                       {"field_ms", evalMs},
                       {"refine_ms", step.lap()}});
    }
    terrain = refiner.mesh();
    report["steps"] = steps;
    report["epsilon"] = jsonNumber(refiner.threshold(int(source.stepsUsed) - 1));
  } else {
    mesh::InsertionSettings is;
    is.target = target;
    is.epsilon = epsilon;
    is.maxTriangles = o.maxTriangles;
    is.splitTest = test;
    is.constraints = constraints;
    terrain = mesh::meshTerrain(final, n0, n1, is, g.noData);
    report["epsilon"] = jsonNumber(terrain.epsilon);
  }
  timings["insert"] = clock.lap();

  // True errors against every valid sample, before no-data triangles are dropped.
  const mesh::VerticalError err = mesh::verticalError(terrain.mesh, g.values, n0, n1, g.noData);
  report.update(errorJson(err));
  timings["error"] = clock.lap();
  if (!o.keepNoData && !terrain.vertexNoData.empty())
    removeFaces(terrain.mesh, mesh::noDataFaces(terrain.mesh, terrain.vertexNoData));
  report["vertices"] = terrain.mesh.n_vertices();
  report["triangles"] = terrain.mesh.n_faces();
  report["tetrahedra"] = 0;
  report["constraint_polylines"] = constraints.size();
  report["full_grid_triangles"] = 2 * (n0 - 1) * (n1 - 1);
  writeGeometry(o.output, source, &terrain.mesh, nullptr, {});
  timings["write"] = clock.lap();
}

void runMesh(const MeshOptions& o) {
  Stopwatch clock;
  nlohmann::json timings = nlohmann::json::object();
  checkGeometryExtension(o.output, false);
  const FieldSource source = openFieldSource(o.input, o.channels);
  timings["read"] = clock.lap();
  const grid::Grid& g = source.samples;

  nlohmann::json report;
  report["input"] = o.input;
  report["output"] = o.output;
  report["dims"] = g.dims;
  report["channels_used"] = source.stepsUsed;
  report["channels_total"] = source.stepsAvailable;
  report["progressive"] = o.progressive;
  if (g.rank() == 2 && g.components.empty()) runTerrain(o, source, report, timings, clock);
  else
    throw InvalidArgument(o.input + ": mesh supports 2-D height fields so far (dims " + dimsString(g.dims) + ")");
  report["timings_ms"] = timings;
  if (o.json) {
    printJson(report);
    return;
  }
  std::cout << o.input << " -> " << o.output << ": " << report["vertices"] << " vertices, " << report["triangles"]
            << " triangles, " << report["tetrahedra"] << " tetrahedra; true max error " << report["max_error"]
            << ", RMS " << report["rms_error"] << "\n";
}

Registrar registerMesh([](CLI::App& app) {
  auto o = std::make_shared<MeshOptions>();
  CLI::App* cmd = app.add_subcommand("mesh", "Adaptive triangles / tetrahedra by point insertion (paper §4)");
  cmd->add_option("input", o->input, "Input .swv stream or grid (GeoTIFF, NIfTI, raw + sidecar, …)")->required();
  cmd->add_option("-o,--output", o->output, "Output mesh (.obj or .vtu), world coordinates, written atomically")
      ->required();
  cmd->add_option("--epsilon", o->epsilon, "Threshold ε in data units (metres for a DEM)");
  cmd->add_option("--epsilon-rel", o->epsilonRel, "Threshold as a fraction of the value range (default 0.005)");
  cmd->add_option("--max-triangles", o->maxTriangles, "Triangle (or tetrahedron) budget instead of a threshold");
  cmd->add_option("--channels", o->channels, "Use only the first K channels (coarse to fine); default all");
  cmd->add_flag("--progressive", o->progressive,
                "Refine channel by channel with ε(s) = ε0·e^(M−s) (eq. 9) instead of one shot on the complete function");
  cmd->add_option("--constraints", o->constraints,
                  "GeoJSON polylines (world coordinates, optional width) kept densely in the mesh");
  cmd->add_option("--split-test", o->splitTest,
                  "all: every sample of a cell vs its triangles (default); paper: next-level vertices vs bilinear")
      ->check(CLI::IsMember({"all", "paper"}));
  cmd->add_flag("--keep-no-data", o->keepNoData, "Keep triangles whose three vertices are no-data samples");
  cmd->add_flag("--json", o->json, "Print one JSON object with the report on stdout");
  cmd->callback([o] { runMesh(*o); });
});

} // namespace

} // namespace splinewave::cli
