// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Adaptive terrain meshes: progressive per arriving channel (paper §4.2, quadtree point
/// insertion, eq. 9, the tree never shrinks) or one shot on the current function — by greedy
/// insertion (the default) or the quadtree — with optional guaranteed simplification — for the command line's `mesh`, `iso`, `region` and the studio's
/// stream player alike.
#include "splinewave/app/report.hpp"
#include "splinewave/app/settings.hpp"
#include "splinewave/app/source.hpp"
#include "splinewave/mesh/progressive_refiner.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"

#include <memory>

namespace splinewave::app {

/// The value range relative thresholds refer to: the original data's (a stream header's
/// min / max, a grid's valid samples), the same for every channel.
double valueRange(const Source& source);

/// Meshes successive steps of one 2-D source.
class TerrainMesher {
public:
  /// For grids of \p n0 × \p n1 samples with the transform \p plan; \p range the value range
  /// relative thresholds refer to; \p constraints with their vertex values; \p noDataMask empty
  /// or n0·n1 flags. Throws InvalidSetting for inconsistent thresholds.
  TerrainMesher(const MeshSettings& settings, std::size_t n0, std::size_t n1, wavelet::TransformPlan plan,
                double range, std::vector<constraint::Polyline> constraints, std::vector<std::uint8_t> noDataMask);
  ~TerrainMesher();

  /// The mesh after step \p step with the function \p field of that step. Progressive: refines
  /// up to \p step (a smaller step than before restarts the tree); one shot: meshes \p field.
  /// Fills \p stepReport (step, epsilon, triangles, vertices, refine_ms) when given. The mesh
  /// still holds no-data triangles (see dropNoData).
  const mesh::TerrainMesh& meshAt(const wavelet::BSplineField& field, int step, nlohmann::json* stepReport = nullptr);
  /// Progressive only: refines to \p step and returns its lattice triangles (what a viewer
  /// uploads) without building the OpenMesh mesh; \p stepReport as meshAt's plus refine_cpu_ms.
  /// finalMesh() builds the mesh of the last step once.
  const std::vector<mesh::LatticeTriangle>& refineLattice(const wavelet::BSplineField& field, int step,
                                                         nlohmann::json* stepReport = nullptr);
  const mesh::TerrainMesh& finalMesh();
  /// ε of the last mesh in data units.
  double epsilon() const { return m_epsilon; }
  /// The method of the last mesh: "greedy", "quadtree" or "quadtree_progressive".
  const std::string& mesherUsed() const { return m_mesherUsed; }
  /// Why the settings' mesher was not used (empty when it was): greedy insertion does not refine
  /// progressively, the quadtree does (constraint polylines both take).
  const std::string& mesherFallback() const { return m_fallback; }
  const MeshSettings& settings() const { return m_settings; }
  /// The progressive refiner (null before the first progressive step): its lattice values and
  /// triangles after refineLattice, for viewers that build their own geometry.
  const mesh::ProgressiveRefiner* refiner() const { return m_refiner.get(); }

private:
  MeshSettings m_settings;
  std::size_t m_n0, m_n1;
  wavelet::TransformPlan m_plan;
  double m_range;
  std::vector<constraint::Polyline> m_constraints;
  std::vector<std::uint8_t> m_noData;
  std::unique_ptr<mesh::ProgressiveRefiner> m_refiner;
  void prepareRefiner(int step);
  std::unique_ptr<mesh::TerrainMesh> m_oneShot; ///< the last meshAt() of a one-shot mesher
  double m_epsilon = 0;
  std::string m_mesherUsed, m_fallback;
};

/// \p terrain's mesh without the triangles whose three vertices are no-data samples (unless
/// \p settings keep them).
mesh::TriMesh dropNoData(const mesh::TerrainMesh& terrain, const MeshSettings& settings);

/// The adaptive terrain mesh of a 2-D source after all its steps used, constraints from the
/// stream plus \p geojsonPath; fills report keys (epsilon, steps, max_error, rms_error,
/// samples_checked — true errors against every valid sample —, removed_vertices, mesher,
/// mesher_fallback (when the settings' mesher could not be used), timings insert and insert_cpu
/// (the process's CPU time over it, all threads),
/// constraint_polylines, full_grid_triangles) and timings. No-data triangles are dropped unless
/// kept.
mesh::TriMesh buildTerrainMesh(const Source& source, const MeshSettings& settings, const std::string& geojsonPath,
                               Report& report);

/// The triangle mesh the 2-D implicit extractions work on: the full lattice (every sample a
/// vertex, 2 triangles per cell) unless settings.adaptive(), else buildTerrainMesh.
mesh::TriMesh implicitTriangleMesh(const Source& source, const MeshSettings& settings, const std::string& geojsonPath,
                                   Report& report);

} // namespace splinewave::app
