// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave mesh IN(.swv|grid) -o OUT.(obj|vtu) [--epsilon E | --epsilon-rel F | --max-triangles N]
// [--channels K] [--progressive] [--constraints FILE] [--json]`: adaptive meshes by point insertion
// (paper §4) — polylines for curves (§4.1), triangles for terrain (quadtree, §4.2) and parametric
// surfaces (§4.3), tetrahedra for volumes (octree, §4.2) — with true errors against every sample.
#include "cli_commands.hpp"
#include "field_source.hpp"
#include "geometry_output.hpp"
#include "json_report.hpp"
#include "mesh_builder.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/curve_insertion.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/parametric/surface_insertion.hpp"

#include <cmath>
#include <iostream>
#include <memory>

namespace splinewave::cli {

namespace {

struct MeshOptions {
  std::string input, output;
  std::size_t channels = 0;
  bool json = false;
  MeshRequest request;
};

double thresholdFor(const MeshOptions& o, double scale) {
  if (o.request.maxElements > 0) throw InvalidArgument("--max-triangles: not available for curves and parametric surfaces");
  if (o.request.epsilon && o.request.epsilonRel) throw InvalidArgument("give one of --epsilon and --epsilon-rel");
  if (o.request.epsilon) return *o.request.epsilon;
  return o.request.epsilonRel.value_or(o.request.defaultEpsilonRel) * scale;
}

/// §4.1: a 1-D grid (non-parametric, y-distance) or dims {n, 2|3} (parametric, chord distance).
void runCurve(const MeshOptions& o, const FieldSource& source, nlohmann::json& report) {
  const grid::Grid& g = source.samples;
  const auto [lo, hi] = g.valueRange();
  const double eps = thresholdFor(o, hi - lo);
  if (!(eps >= 0)) throw InvalidArgument("--epsilon: must be ≥ 0");
  const mesh::CurveInsertion c = mesh::insertCurvePoints(g, eps);
  report["epsilon"] = eps;
  report["vertices"] = c.kept.size();
  report["segments"] = c.kept.size() - 1;
  report["triangles"] = 0;
  report["tetrahedra"] = 0;
  report["max_error"] = jsonNumber(c.maxError);
  // RMS of the same distance the insertion uses, over every sample, against its final segment.
  const std::size_t n = g.dims[0], dim = g.rank() == 1 ? 1 : g.dims[1];
  double sumSq = 0.0;
  for (std::size_t k = 0; k + 1 < c.kept.size(); ++k) {
    const std::size_t a = c.kept[k], b = c.kept[k + 1];
    for (std::size_t i = a + 1; i < b; ++i) {
      double d2 = 0.0;
      if (dim == 1) {
        const double t = double(i - a) / double(b - a);
        const double lin = (1 - t) * g.values[a] + t * g.values[b];
        d2 = (g.values[i] - lin) * (g.values[i] - lin);
      } else {
        double ab2 = 0, ap_ab = 0;
        for (std::size_t q = 0; q < dim; ++q) {
          const double ab = g.values[b + n * q] - g.values[a + n * q], ap = g.values[i + n * q] - g.values[a + n * q];
          ab2 += ab * ab;
          ap_ab += ap * ab;
        }
        const double t = ab2 > 0 ? std::clamp(ap_ab / ab2, 0.0, 1.0) : 0.0;
        for (std::size_t q = 0; q < dim; ++q) {
          const double e = g.values[i + n * q] - (g.values[a + n * q] + t * (g.values[b + n * q] - g.values[a + n * q]));
          d2 += e * e;
        }
      }
      sumSq += d2;
    }
  }
  report["rms_error"] = jsonNumber(std::sqrt(sumSq / double(n)));
  // Non-parametric curves go out as (x = i·spacing + origin, f, 0); parametric ones as points.
  std::vector<mesh::Polyline3> lines = {c.polyline};
  FieldSource world = source;
  if (dim == 1) {
    world.samples.components.clear();
  } else {
    world.samples.components = {"x", "y", "z"}; // the points already are coordinates
  }
  report["written"] = writtenReport(o.output, writeGeometry(o.output, world, nullptr, nullptr, lines));
}

/// §4.3: dims {nu, nv, 3}, components x, y, z.
void runSurface(const MeshOptions& o, const FieldSource& source, nlohmann::json& report) {
  const grid::Grid& g = source.samples;
  parametric::SurfaceInsertionSettings s;
  if (o.request.maxElements > 0) throw InvalidArgument("--max-triangles: not available for parametric surfaces");
  if (o.request.epsilon && o.request.epsilonRel) throw InvalidArgument("give one of --epsilon and --epsilon-rel");
  s.relativeToDiagonal = !o.request.epsilon.has_value();
  s.epsilon0 = o.request.epsilon ? *o.request.epsilon : o.request.epsilonRel.value_or(o.request.defaultEpsilonRel);
  const parametric::SurfaceMesh m = parametric::insertSurfacePoints(g, s);
  report["epsilon"] = m.epsilon;
  report["diagonal"] = m.diagonal;
  report["vertices"] = m.mesh.n_vertices();
  report["triangles"] = m.mesh.n_faces();
  report["tetrahedra"] = 0;
  report["full_grid_triangles"] = m.fullGridTriangles;
  report["max_error"] = jsonNumber(m.maxError);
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
  report["rms_error"] = jsonNumber(std::sqrt(sumSq));
  report["written"] = writtenReport(o.output, writeGeometry(o.output, source, &m.mesh, nullptr, {}));
}

void runMesh(const MeshOptions& o) {
  Stopwatch clock;
  nlohmann::json timings = nlohmann::json::object();
  checkGeometryExtension(o.output, false);
  const FieldSource source = openFieldSource(o.input, o.channels);
  timings["read"] = clock.lap();
  const grid::Grid& g = source.samples;

  nlohmann::json report = geometryReport(o.input, o.output, source);
  report["progressive"] = o.request.progressive;
  const bool parametric = !g.components.empty();
  if (g.rank() == 1 || (parametric && g.rank() == 2)) {
    report["kind"] = "curve";
    checkGeometryExtension(o.output, false, true);
    runCurve(o, source, report);
    timings["mesh_and_write"] = clock.lap();
  } else if (parametric && g.rank() == 3) {
    report["kind"] = "parametric surface";
    runSurface(o, source, report);
    timings["mesh_and_write"] = clock.lap();
  } else if (g.rank() == 2) {
    report["kind"] = "terrain";
    mesh::TerrainMesh terrain = buildTerrainMesh(source, o.request, report, timings);
    Stopwatch write;
    report["written"] = writtenReport(o.output, writeGeometry(o.output, source, &terrain.mesh, nullptr, {}));
    timings["write"] = write.lap();
  } else if (g.rank() == 3) {
    report["kind"] = "volume";
    checkGeometryExtension(o.output, true);
    const mesh::TetMesh tets = buildVolumeMesh(source, o.request, report, timings);
    Stopwatch write;
    report["written"] = writtenReport(o.output, writeGeometry(o.output, source, nullptr, &tets, {}));
    timings["write"] = write.lap();
  } else {
    throw InvalidArgument(o.input + ": mesh needs 1-, 2- or 3-D data (dims " + dimsString(g.dims) + ")");
  }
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
  CLI::App* cmd = app.add_subcommand(
      "mesh", "Adaptive polylines / triangles / tetrahedra by point insertion (paper §4), with true errors");
  cmd->add_option("input", o->input, "Input .swv stream or grid (GeoTIFF, NIfTI, raw + sidecar, …)")->required();
  cmd->add_option("-o,--output", o->output, "Output mesh (.obj, .vtu, .vtp, .ply or .stl; volumes: .vtu; curves: .obj, .vtu or .vtp), world coordinates, written atomically")
      ->required();
  cmd->add_option("--channels", o->channels, "Use only the first K channels (coarse to fine); default all");
  addMeshOptions(cmd, o->request);
  cmd->add_flag("--json", o->json, "Print one JSON object with the report on stdout");
  cmd->callback([o] { runMesh(*o); });
});

} // namespace

} // namespace splinewave::cli
