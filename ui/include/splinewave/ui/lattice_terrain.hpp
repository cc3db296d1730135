// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A progressive terrain step as the studio shows it (issue 14 item 2): the refiner's lattice
/// triangles of that step and its lattice heights, kept as a snapshot (the refiner goes on with
/// the next channel), with the OpenMesh mesh of them built only when something asks for it — an
/// export, the isolines, the interior / exterior colouring — once, on whichever thread asks
/// first. The viewport draws the triangles (buildLatticeSurface) and the statistics count them
/// without that mesh, so no full-resolution mesh is on an arriving channel's critical path.
#include "splinewave/mesh/lattice_values.hpp"
#include "splinewave/mesh/quadtree_triangulation.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/ui/mesh_geometry.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace splinewave::ui {

/// The OpenMesh mesh of lattice triangles at the lattice heights (LatticeEmbedding::HeightField:
/// vertices the samples used, in sample order, face i triangle i, the connectivity from the
/// half-edge twins, mesh::latticeTwins), written in place; \p sampleOf (optional) receives each
/// vertex's sample index.
std::shared_ptr<mesh::TriMesh> latticeHeightMesh(const std::vector<mesh::LatticeTriangle>& triangles,
                                                 const mesh::LatticeValues& values,
                                                 std::vector<std::int32_t>* sampleOf = nullptr);

/// Lattice triangles of one progressive step and, computed once on demand, how a SurfaceMesh draws
/// them (LatticeSurfaceTopology): shared by the step's LatticeTerrain and, within the display
/// budget, by the later channels drawn with them.
class LatticeTriangles {
public:
  LatticeTriangles(std::vector<mesh::LatticeTriangle> triangles, std::size_t latticeSize);
  const std::vector<mesh::LatticeTriangle>& triangles() const { return m_triangles; }
  std::size_t size() const { return m_triangles.size(); }
  /// latticeSurfaceTopology of the triangles: made on the first call (thread-safe).
  const LatticeSurfaceTopology& topology() const;

private:
  std::vector<mesh::LatticeTriangle> m_triangles;
  std::size_t m_latticeSize;
  mutable std::once_flag m_once;
  mutable LatticeSurfaceTopology m_topology;
};

/// One progressive terrain step's triangles and heights; its mesh built on demand.
class LatticeTerrain {
public:
  /// \p triangles on the lattice of \p values (one component, n0 · n1 heights).
  LatticeTerrain(std::shared_ptr<const LatticeTriangles> triangles, mesh::LatticeValues values);

  const std::vector<mesh::LatticeTriangle>& triangles() const { return m_triangles->triangles(); }
  const LatticeSurfaceTopology& topology() const { return m_triangles->topology(); }
  const mesh::LatticeValues& values() const { return m_values; }
  /// The mesh's face count, without building it.
  std::size_t faceCount() const { return m_triangles->size(); }
  /// latticeHeightMesh of the triangles: built on the first call (thread-safe), the same
  /// object afterwards.
  const std::shared_ptr<const mesh::TriMesh>& mesh() const;
  /// True once mesh() has built it (tests check that showing a channel does not).
  bool meshBuilt() const { return m_built.load(); }

private:
  std::shared_ptr<const LatticeTriangles> m_triangles;
  mesh::LatticeValues m_values;
  mutable std::once_flag m_once;
  mutable std::shared_ptr<const mesh::TriMesh> m_mesh;
  mutable std::atomic<bool> m_built{false};
};

} // namespace splinewave::ui
