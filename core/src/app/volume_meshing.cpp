// SPDX-License-Identifier: AGPL-3.0-or-later
// Volumes by octree point insertion and tetrahedralisation (paper §4.2) for every front end.
#include "splinewave/app/volume_meshing.hpp"

#include "splinewave/app/geometry_output.hpp"
#include "splinewave/app/terrain_meshing.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/octree_refiner.hpp"
#include "splinewave/mesh/octree_tet_split.hpp"
#include "splinewave/mesh/tet_mesh_error.hpp"
#include "splinewave/mesh/tetgen_tetrahedralize.hpp"

#include <memory>

namespace splinewave::app {

namespace {

mesh::OctreeRefineSettings octreeSettings(const MeshSettings& s, double range,
                                          std::vector<constraint::Polyline> constraints, double isovalue) {
  mesh::OctreeRefineSettings os;
  os.isovalue = isovalue;
  os.relativeEpsilon = !s.epsilon.has_value() && s.maxTriangles == 0;
  os.epsilon = s.epsilon ? *s.epsilon : s.epsilonRel.value_or(s.defaultVolumeEpsilonRel);
  os.valueRange = range;
  os.constraints = std::move(constraints);
  return os;
}

mesh::OneShotCheck oneShotCheck(const MeshSettings& s) {
  // The piecewise-linear check guarantees the octree split is within ε of every sample.
  return s.tets == Tetrahedralization::Octree ? mesh::OneShotCheck::PiecewiseLinear : mesh::OneShotCheck::AllSamples;
}

mesh::TetMesh tetrahedralize(const mesh::OctreeRefiner& refiner, const MeshSettings& s) {
  return s.tets == Tetrahedralization::TetGen ? mesh::tetgenTetrahedralize(refiner) : mesh::octreeTetSplit(refiner);
}

} // namespace

mesh::TetMesh volumeMesh(const wavelet::BSplineField& field, const std::vector<std::size_t>& dims, int levels,
                         const MeshSettings& settings, double range, double isovalue) {
  mesh::OctreeRefiner refiner(dims, levels, octreeSettings(settings, range, {}, isovalue));
  if (settings.maxTriangles > 0) refiner.refineToBudget(field, settings.maxTriangles);
  else refiner.refineOneShot(field, oneShotCheck(settings));
  return tetrahedralize(refiner, settings);
}

mesh::TetMesh buildVolumeMesh(const Source& source, const MeshSettings& settings, const std::string& geojsonPath,
                              Report& report, double isovalue) {
  Stopwatch clock;
  const grid::Grid& g = source.samples;
  const wavelet::BSplineField& final = source.finalField();
  const std::vector<constraint::Polyline> constraints = gatherConstraints(source, geojsonPath, final);
  report.timings["field"] = clock.lap();

  const std::vector<std::size_t> dims(g.dims.begin(), g.dims.begin() + 3);
  // Freed once the tetrahedra are built: its values hold 8 bytes a sample.
  auto owner = std::make_unique<mesh::OctreeRefiner>(dims, source.plan.layout.levels,
                                                     octreeSettings(settings, valueRange(source), constraints, isovalue));
  mesh::OctreeRefiner& refiner = *owner;
  if (settings.progressive) {
    if (settings.maxTriangles > 0)
      throw InvalidSetting("max_triangles", "a tetrahedron budget is one-shot only: drop progressive refinement");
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
    report.values["steps"] = steps;
  } else if (settings.maxTriangles > 0) {
    refiner.refineToBudget(final, settings.maxTriangles);
  } else {
    refiner.refineOneShot(final, oneShotCheck(settings));
  }
  report.values["epsilon"] = jsonNumber(settings.maxTriangles > 0 ? 0.0 : refiner.epsilon(refiner.step()));
  report.timings["insert"] = clock.lap();

  mesh::TetMesh tets = tetrahedralize(refiner, settings);
  report.timings["tetrahedralize"] = clock.lap();
  report.values["kept_vertices"] = refiner.tree().keptCount();
  owner.reset();
  const mesh::VolumeError err = mesh::volumeError(tets, g.values, dims, g.noData);
  report.values["max_error"] = jsonNumber(err.maxError);
  report.values["rms_error"] = jsonNumber(err.rmsError);
  report.values["samples_checked"] = err.covered;
  report.timings["error"] = clock.lap();
  report.values["tetrahedralization"] = settings.tets == Tetrahedralization::TetGen ? "tetgen" : "octree";
  report.values["constraint_polylines"] = constraints.size();
  return tets;
}

} // namespace splinewave::app
