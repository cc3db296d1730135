// SPDX-License-Identifier: AGPL-3.0-or-later
// Adaptive terrain meshes for every front end (paper §4.2, eq. 9): thresholds from the settings,
// progressive refinement or one-shot insertion (greedy or quadtree, + guaranteed simplification),
// true errors.
#include "splinewave/app/terrain_meshing.hpp"

#include "splinewave/app/geometry_output.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/greedy_insertion.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"

#include <ctime>

namespace splinewave::app {

namespace {

/// CPU time of the whole process (all threads), ms.
double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

constexpr const char* kProgressiveFallback =
    "progressive refinement grows the quadtree channel by channel (greedy insertion is one-shot)";

/// The threshold settings as the core's target and value.
std::pair<mesh::ErrorTarget, double> errorTarget(const MeshSettings& s) {
  if (s.epsilon) return {mesh::ErrorTarget::Absolute, *s.epsilon};
  if (s.maxTriangles > 0) return {mesh::ErrorTarget::TriangleBudget, 0.0};
  return {mesh::ErrorTarget::RelativeToRange, s.epsilonRel.value_or(s.defaultEpsilonRel)};
}

} // namespace

double valueRange(const Source& source) {
  // A stream's samples are its decode; the range thresholds refer to is the original data's.
  if (source.range) return *source.range;
  const auto [lo, hi] = source.samples.valueRange();
  return hi - lo;
}

TerrainMesher::TerrainMesher(const MeshSettings& settings, std::size_t n0, std::size_t n1, wavelet::TransformPlan plan,
                             double range, std::vector<constraint::Polyline> constraints,
                             std::vector<std::uint8_t> noDataMask)
    : m_settings(settings), m_n0(n0), m_n1(n1), m_plan(std::move(plan)), m_range(range),
      m_constraints(std::move(constraints)), m_noData(std::move(noDataMask)) {}

TerrainMesher::~TerrainMesher() = default;

const mesh::TerrainMesh& TerrainMesher::meshAt(const wavelet::BSplineField& field, int step, nlohmann::json* stepReport) {
  Stopwatch clock;
  const auto [target, epsilon] = errorTarget(m_settings);
  const mesh::TerrainMesh* result = nullptr;
  m_fallback.clear();
  if (m_settings.progressive) {
    prepareRefiner(step);
    result = &m_refiner->refine(field, step);
    m_epsilon = m_refiner->threshold(step);
    m_mesherUsed = "quadtree_progressive";
    if (m_settings.mesher == TerrainMethod::Greedy)
      m_fallback = kProgressiveFallback;
  } else if (m_settings.mesher == TerrainMethod::Greedy) {
    mesh::InsertionSettings is;
    is.target = target;
    is.epsilon = epsilon;
    is.maxTriangles = m_settings.maxTriangles;
    is.simplify = m_settings.simplify;
    is.constraints = m_constraints;
    mesh::LatticeValues heights;
    mesh::evaluateOnLattice(field, m_n0, m_n1, 1, heights);
    m_oneShot.reset(); // new T(prvalue) initialises it in place: an OpenMesh mesh has no move
    m_oneShot.reset(new mesh::TerrainMesh(mesh::meshTerrainGreedy(heights, is, m_noData)));
    m_epsilon = m_oneShot->epsilon;
    m_mesherUsed = "greedy";
    result = m_oneShot.get();
  } else {
    m_mesherUsed = "quadtree";
    mesh::InsertionSettings is;
    is.target = target;
    is.epsilon = epsilon;
    is.maxTriangles = m_settings.maxTriangles;
    is.splitTest = m_settings.splitTest;
    is.constraints = m_constraints;
    is.simplify = m_settings.simplify;
    m_oneShot.reset();
    m_oneShot.reset(new mesh::TerrainMesh(mesh::meshTerrain(field, m_n0, m_n1, is, m_noData)));
    m_epsilon = m_oneShot->epsilon;
    result = m_oneShot.get();
  }
  if (stepReport)
    *stepReport = {{"step", step},
                   {"epsilon", jsonNumber(m_epsilon)},
                   {"triangles", result->mesh.n_faces()},
                   {"vertices", result->mesh.n_vertices()},
                   {"refine_ms", clock.lap()}};
  return *result;
}

void TerrainMesher::prepareRefiner(int step) {
  if (m_refiner && m_refiner->step() <= step) return;
  const auto [target, epsilon] = errorTarget(m_settings);
  mesh::ProgressiveSettings ps;
  ps.target = target;
  ps.epsilon0 = epsilon;
  ps.maxTriangles = m_settings.maxTriangles;
  ps.splitTest = m_settings.splitTest;
  ps.constraints = m_constraints;
  ps.noDataMask = m_noData;
  if (target == mesh::ErrorTarget::RelativeToRange) ps.valueRange = m_range > 0 ? m_range : 0.0;
  m_refiner = std::make_unique<mesh::ProgressiveRefiner>(m_plan, std::move(ps));
}

const std::vector<mesh::LatticeTriangle>& TerrainMesher::refineLattice(const wavelet::BSplineField& field, int step,
                                                                      nlohmann::json* stepReport) {
  Stopwatch clock;
  prepareRefiner(step);
  m_mesherUsed = "quadtree_progressive";
  m_fallback = m_settings.mesher == TerrainMethod::Greedy ? kProgressiveFallback : "";
  // CPU time too: wall time on a shared machine says little.
  timespec t0{}, t1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
  const std::vector<mesh::LatticeTriangle>& tris = m_refiner->refineLattice(field, step);
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
  m_epsilon = m_refiner->threshold(step);
  if (stepReport)
    *stepReport = {{"step", step},
                   {"epsilon", jsonNumber(m_epsilon)},
                   {"triangles", tris.size()},
                   {"vertices", m_refiner->tree().keptCount()},
                   {"refine_ms", clock.lap()},
                   {"refine_cpu_ms", double(t1.tv_sec - t0.tv_sec) * 1e3 + double(t1.tv_nsec - t0.tv_nsec) * 1e-6}};
  return tris;
}

const mesh::TerrainMesh& TerrainMesher::finalMesh() {
  if (m_settings.progressive) return m_refiner->mesh();
  if (!m_oneShot) m_oneShot = std::make_unique<mesh::TerrainMesh>();
  return *m_oneShot;
}

mesh::TriMesh dropNoData(const mesh::TerrainMesh& terrain, const MeshSettings& settings) {
  mesh::TriMesh m = terrain.mesh;
  if (!settings.keepNoData && !terrain.vertexNoData.empty())
    removeFaces(m, mesh::noDataFaces(m, terrain.vertexNoData));
  return m;
}

mesh::TriMesh buildTerrainMesh(const Source& source, const MeshSettings& settings, const std::string& geojsonPath,
                               Report& report) {
  Stopwatch clock;
  const grid::Grid& g = source.samples;
  const std::size_t n0 = g.dims[0], n1 = g.dims[1];
  const wavelet::BSplineField& final = source.finalField();
  std::vector<constraint::Polyline> constraints = gatherConstraints(source, geojsonPath, final);
  report.timings["field"] = clock.lap();

  TerrainMesher mesher(settings, n0, n1, source.plan, valueRange(source), constraints, g.noData);
  const mesh::TerrainMesh* terrain = nullptr;
  const double cpu0 = processCpuMs();
  if (settings.progressive) {
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t s = 0; s < source.stepsUsed; ++s) {
      Stopwatch step;
      const wavelet::BSplineField f = s + 1 == source.stepsUsed ? final : source.fieldAt(s);
      const double fieldMs = step.lap();
      nlohmann::json st;
      // The step's refinement ends with its lattice triangles; the mesh is built once, after the last.
      mesher.refineLattice(f, int(s), &st);
      st["field_ms"] = fieldMs;
      steps.push_back(st);
    }
    Stopwatch build;
    terrain = &mesher.finalMesh();
    report.timings["triangle_mesh"] = build.lap();
    report.values["steps"] = steps;
  } else {
    terrain = &mesher.meshAt(final, int(source.stepsUsed) - 1);
    report.values["removed_vertices"] = terrain->report.removedVertices;
  }
  report.values["epsilon"] = jsonNumber(mesher.epsilon());
  report.values["simplified"] = settings.simplify && !settings.progressive;
  report.values["mesher"] = mesher.mesherUsed();
  if (!mesher.mesherFallback().empty()) report.values["mesher_fallback"] = mesher.mesherFallback();
  report.timings["insert"] = clock.lap();
  report.timings["insert_cpu"] = processCpuMs() - cpu0; // every thread's CPU time

  // True errors against every valid sample, before no-data triangles are dropped.
  const mesh::VerticalError err = mesh::verticalError(terrain->mesh, g.values, n0, n1, g.noData);
  report.values["max_error"] = jsonNumber(err.maxError);
  report.values["rms_error"] = jsonNumber(err.rmsError);
  report.values["samples_checked"] = err.covered;
  report.timings["error"] = clock.lap();
  mesh::TriMesh out = dropNoData(*terrain, settings);
  report.values["constraint_polylines"] = constraints.size();
  report.values["full_grid_triangles"] = 2 * (n0 - 1) * (n1 - 1);
  return out;
}

mesh::TriMesh implicitTriangleMesh(const Source& source, const MeshSettings& settings, const std::string& geojsonPath,
                                   Report& report) {
  if (settings.adaptive()) return buildTerrainMesh(source, settings, geojsonPath, report);
  Stopwatch clock;
  const grid::Grid& g = source.samples;
  mesh::TriMesh m = mesh::uniformGridTriMesh({g.dims[0], g.dims[1]}, g.values);
  report.timings["mesh"] = clock.lap();
  report.values["epsilon"] = 0.0; // every sample is a vertex: the lattice itself
  return m;
}

} // namespace splinewave::app
