// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// The adaptive meshes behind `mesh`, `iso` and `region` (paper §4): one set of options, one
// builder per kind of data — quadtree triangles for height fields, octree tetrahedra (conforming
// octree split or TetGen) for volumes — each scored by its true error against every sample.
#include "field_source.hpp"

#include "splinewave/mesh/quadtree_insertion.hpp"
#include "splinewave/mesh/tet_mesh.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <limits>
#include <optional>
#include <string>

namespace splinewave::cli {

struct MeshRequest {
  std::optional<double> epsilon, epsilonRel;
  std::size_t maxElements = 0;   ///< --max-triangles (terrain) / tetrahedron budget (volume)
  bool progressive = false;
  bool keepNoData = false;
  bool simplify = false;         ///< terrain, one-shot: guaranteed greedy vertex removal afterwards
  std::string constraints;       ///< GeoJSON path
  std::string splitTest = "all"; ///< all | paper
  std::string tets = "octree";   ///< octree | tetgen
  double defaultEpsilonRel = 0.005;       ///< height fields, curves, surfaces
  double defaultVolumeEpsilonRel = 0.1;  ///< volumes (paper Fig. 19: ε0 = 0.1); MRI noise makes small ε costly
  /// Volumes, one-shot octree: refine until the mesh sees the level set f = τ at every sample
  /// (OctreeRefineSettings::isovalue); NaN: off.
  double isovalue = std::numeric_limits<double>::quiet_NaN();
};

/// Adds the mesh options to \p cmd, storing into \p r (which must outlive the parse).
void addMeshOptions(CLI::App* cmd, MeshRequest& r);

/// The adaptive terrain mesh of a 2-D source; fills report keys (epsilon, steps, max_error,
/// rms_error, vertices, triangles, …) and timings. No-data triangles are dropped unless kept.
mesh::TerrainMesh buildTerrainMesh(const FieldSource& source, const MeshRequest& r, nlohmann::json& report,
                                   nlohmann::json& timings);

/// The adaptive tetrahedral mesh of a 3-D source (same report keys, tetrahedra instead of
/// triangles).
mesh::TetMesh buildVolumeMesh(const FieldSource& source, const MeshRequest& r, nlohmann::json& report,
                              nlohmann::json& timings);

} // namespace splinewave::cli

namespace splinewave::cli {

/// True when any of --epsilon, --epsilon-rel, --max-triangles was given (an adaptive mesh was
/// asked for); the implicit commands otherwise work on the full-resolution lattice.
bool wantsAdaptiveMesh(const MeshRequest& r);

/// The triangle mesh the 2-D implicit commands work on: the full lattice (every sample a vertex,
/// 2 triangles per cell) unless an adaptive mesh was asked for. Fills the same report keys.
mesh::TriMesh implicitTriangleMesh(const FieldSource& source, const MeshRequest& r, nlohmann::json& report,
                                   nlohmann::json& timings);

} // namespace splinewave::cli
