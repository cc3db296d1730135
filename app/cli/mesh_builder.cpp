// SPDX-License-Identifier: AGPL-3.0-or-later
#include "mesh_builder.hpp"

#include "geometry_output.hpp"
#include "json_report.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/mesh/octree_refiner.hpp"
#include "splinewave/mesh/octree_tet_split.hpp"
#include "splinewave/mesh/progressive_refiner.hpp"
#include "splinewave/mesh/tet_mesh_error.hpp"
#include "splinewave/mesh/tetgen_tetrahedralize.hpp"

#include <cmath>
#include <ctime>

namespace splinewave::cli {

namespace {

/// The threshold options as the core's target; exactly one may be given.
std::pair<mesh::ErrorTarget, double> errorTarget(const MeshRequest& r, bool volume = false) {
  const int given = int(r.epsilon.has_value()) + int(r.epsilonRel.has_value()) + int(r.maxElements > 0);
  if (given > 1) throw InvalidArgument("give one of --epsilon, --epsilon-rel and --max-triangles");
  if (r.epsilon) {
    if (!(*r.epsilon >= 0)) throw InvalidArgument("--epsilon: must be ≥ 0");
    return {mesh::ErrorTarget::Absolute, *r.epsilon};
  }
  if (r.maxElements > 0) return {mesh::ErrorTarget::TriangleBudget, 0.0};
  const double rel = r.epsilonRel.value_or(volume ? r.defaultVolumeEpsilonRel : r.defaultEpsilonRel);
  if (!(rel >= 0)) throw InvalidArgument("--epsilon-rel: must be ≥ 0");
  return {mesh::ErrorTarget::RelativeToRange, rel};
}

/// CPU time of the calling thread in milliseconds.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

double valueRange(const grid::Grid& g) {
  const auto [lo, hi] = g.valueRange();
  return hi - lo;
}

void reportErrors(nlohmann::json& report, double maxError, double rmsError, std::size_t covered) {
  report["max_error"] = jsonNumber(maxError);
  report["rms_error"] = jsonNumber(rmsError);
  report["samples_checked"] = covered;
}

} // namespace

void addMeshOptions(CLI::App* cmd, MeshRequest& r) {
  cmd->add_option("--epsilon", r.epsilon, "Threshold ε in data units (metres for a DEM)");
  cmd->add_option("--epsilon-rel", r.epsilonRel,
                  "Threshold as a fraction of the value range (default 0.005; volumes 0.1)");
  cmd->add_option("--max-triangles", r.maxElements,
                  "Triangle budget (tetrahedron budget for a volume) instead of a threshold");
  cmd->add_flag("--progressive", r.progressive,
                "Refine channel by channel with ε(s) = ε0·e^(M−s) (eq. 9) instead of one shot on the complete function");
  cmd->add_option("--constraints", r.constraints,
                  "GeoJSON polylines (world coordinates, optional width) kept densely in the mesh");
  cmd->add_option("--split-test", r.splitTest,
                  "all: every sample of a cell vs its triangles (default, guarantees ε); paper: next-level vertices vs "
                  "the bilinear interpolant")
      ->check(CLI::IsMember({"all", "paper"}));
  cmd->add_option("--tets", r.tets, "Volumes: octree (conforming octree-cell split, default) or tetgen (Delaunay)")
      ->check(CLI::IsMember({"octree", "tetgen"}));
  cmd->add_flag("--simplify", r.simplify,
                "Terrain, one shot: afterwards remove vertices greedily while every sample stays within ε (fewer "
                "triangles, more time)");
  cmd->add_flag("--keep-no-data", r.keepNoData, "Keep triangles whose three vertices are no-data samples");
}

mesh::TerrainMesh buildTerrainMesh(const FieldSource& source, const MeshRequest& r, nlohmann::json& report,
                                   nlohmann::json& timings) {
  Stopwatch clock;
  const grid::Grid& g = source.samples;
  const std::size_t n0 = g.dims[0], n1 = g.dims[1];
  const auto [target, epsilon] = errorTarget(r);
  const wavelet::BSplineField final = source.fieldAt(source.stepsUsed - 1);
  const std::vector<constraint::Polyline> constraints = gatherConstraints(source, r.constraints, final);
  const mesh::SplitTest test = r.splitTest == "paper" ? mesh::SplitTest::NextLevelVertices : mesh::SplitTest::AllSamples;
  timings["field"] = clock.lap();

  mesh::TerrainMesh terrain;
  if (r.progressive) {
    if (r.simplify) throw InvalidArgument("--simplify: one-shot meshes only (the progressive tree must keep growing)");
    mesh::ProgressiveSettings ps;
    ps.target = target;
    ps.epsilon0 = epsilon;
    ps.maxTriangles = r.maxElements;
    ps.splitTest = test;
    ps.constraints = constraints;
    ps.noDataMask = g.noData;
    if (target == mesh::ErrorTarget::RelativeToRange) ps.valueRange = valueRange(g);
    mesh::ProgressiveRefiner refiner(source.plan, ps);
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t s = 0; s < source.stepsUsed; ++s) {
      Stopwatch step;
      const wavelet::BSplineField f = source.fieldAt(s);
      const double fieldMs = step.lap();
      // The step's refinement ends with its lattice triangles (what a viewer uploads); the
      // OpenMesh mesh is built once, after the last step. CPU time too: wall time on a shared
      // machine says little.
      const double cpu0 = threadCpuMs();
      const std::vector<mesh::LatticeTriangle>& tris = refiner.refineLattice(f, int(s));
      const double cpuMs = threadCpuMs() - cpu0;
      steps.push_back({{"step", s},
                       {"epsilon", jsonNumber(refiner.threshold(int(s)))},
                       {"triangles", tris.size()},
                       {"vertices", refiner.tree().keptCount()},
                       {"field_ms", fieldMs},
                       {"refine_ms", step.lap()},
                       {"refine_cpu_ms", cpuMs}});
    }
    Stopwatch build;
    terrain = refiner.mesh();
    timings["triangle_mesh"] = build.lap();
    report["steps"] = steps;
    report["epsilon"] = jsonNumber(refiner.threshold(int(source.stepsUsed) - 1));
  } else {
    mesh::InsertionSettings is;
    is.target = target;
    is.epsilon = epsilon;
    is.maxTriangles = r.maxElements;
    is.splitTest = test;
    is.constraints = constraints;
    is.simplify = r.simplify;
    terrain = mesh::meshTerrain(final, n0, n1, is, g.noData);
    report["removed_vertices"] = terrain.report.removedVertices;
    report["epsilon"] = jsonNumber(terrain.epsilon);
  }
  timings["insert"] = clock.lap();

  // True errors against every valid sample, before no-data triangles are dropped.
  const mesh::VerticalError err = mesh::verticalError(terrain.mesh, g.values, n0, n1, g.noData);
  reportErrors(report, err.maxError, err.rmsError, err.covered);
  timings["error"] = clock.lap();
  if (!r.keepNoData && !terrain.vertexNoData.empty())
    removeFaces(terrain.mesh, mesh::noDataFaces(terrain.mesh, terrain.vertexNoData));
  report["vertices"] = terrain.mesh.n_vertices();
  report["triangles"] = terrain.mesh.n_faces();
  report["tetrahedra"] = 0;
  report["constraint_polylines"] = constraints.size();
  report["full_grid_triangles"] = 2 * (n0 - 1) * (n1 - 1);
  return terrain;
}

mesh::TetMesh buildVolumeMesh(const FieldSource& source, const MeshRequest& r, nlohmann::json& report,
                              nlohmann::json& timings) {
  Stopwatch clock;
  const grid::Grid& g = source.samples;
  const auto [target, epsilon] = errorTarget(r, true);
  const wavelet::BSplineField final = source.fieldAt(source.stepsUsed - 1);
  const std::vector<constraint::Polyline> constraints = gatherConstraints(source, r.constraints, final);
  timings["field"] = clock.lap();

  mesh::OctreeRefineSettings os;
  os.epsilon = epsilon;
  os.relativeEpsilon = target == mesh::ErrorTarget::RelativeToRange;
  os.valueRange = valueRange(g);
  os.constraints = constraints;
  os.isovalue = r.isovalue;
  mesh::OctreeRefiner refiner(g.dims, source.plan.layout.levels, os);
  if (r.progressive) {
    if (target == mesh::ErrorTarget::TriangleBudget)
      throw InvalidArgument("--progressive with --max-triangles: a tetrahedron budget is one-shot only for volumes");
    nlohmann::json steps = nlohmann::json::array();
    for (std::size_t s = 0; s < source.stepsUsed; ++s) {
      const mesh::OctreeStepReport st = refiner.addLevel(s + 1 == source.stepsUsed ? final : source.fieldAt(s));
      steps.push_back({{"step", s},
                       {"epsilon", jsonNumber(st.epsilon)},
                       {"kept_vertices", st.keptVertices},
                       {"leaves", st.leaves},
                       {"field_ms", st.evaluateMs},
                       {"refine_ms", st.refineMs}});
    }
    report["steps"] = steps;
  } else if (target == mesh::ErrorTarget::TriangleBudget) {
    refiner.refineToBudget(final, r.maxElements);
  } else {
    // The piecewise-linear check guarantees the octree split is within ε of every sample.
    refiner.refineOneShot(final, r.tets == "octree" ? mesh::OneShotCheck::PiecewiseLinear
                                                    : mesh::OneShotCheck::AllSamples);
  }
  report["epsilon"] = jsonNumber(target == mesh::ErrorTarget::TriangleBudget ? 0.0 : refiner.epsilon(refiner.step()));
  timings["insert"] = clock.lap();

  mesh::TetMesh tets = r.tets == "tetgen" ? mesh::tetgenTetrahedralize(refiner) : mesh::octreeTetSplit(refiner);
  timings["tetrahedralize"] = clock.lap();
  const mesh::VolumeError err = mesh::volumeError(tets, g.values, g.dims, g.noData);
  reportErrors(report, err.maxError, err.rmsError, err.covered);
  timings["error"] = clock.lap();
  report["vertices"] = tets.pointCount();
  report["triangles"] = 0;
  report["tetrahedra"] = tets.tetCount();
  report["tetrahedralization"] = r.tets;
  report["kept_vertices"] = refiner.tree().keptCount();
  report["constraint_polylines"] = constraints.size();
  return tets;
}

} // namespace splinewave::cli

#include "splinewave/mesh/uniform_grid_mesh.hpp"

namespace splinewave::cli {

bool wantsAdaptiveMesh(const MeshRequest& r) {
  return r.epsilon.has_value() || r.epsilonRel.has_value() || r.maxElements > 0 || r.progressive;
}

mesh::TriMesh implicitTriangleMesh(const FieldSource& source, const MeshRequest& r, nlohmann::json& report,
                                   nlohmann::json& timings) {
  if (wantsAdaptiveMesh(r)) return buildTerrainMesh(source, r, report, timings).mesh;
  Stopwatch clock;
  const grid::Grid& g = source.samples;
  mesh::TriMesh m = mesh::uniformGridTriMesh(g.dims, g.values);
  timings["mesh"] = clock.lap();
  reportErrors(report, 0.0, 0.0, g.size() - g.noDataCount()); // every sample is a vertex
  report["epsilon"] = 0.0;
  report["vertices"] = m.n_vertices();
  report["triangles"] = m.n_faces();
  report["tetrahedra"] = 0;
  return m;
}

} // namespace splinewave::cli
