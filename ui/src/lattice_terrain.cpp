// SPDX-License-Identifier: AGPL-3.0-or-later
// A progressive terrain step's lattice triangles (paper §4.2) and the OpenMesh mesh of them, built
// on demand.
#include "splinewave/ui/lattice_terrain.hpp"

namespace splinewave::ui {

std::shared_ptr<mesh::TriMesh> latticeHeightMesh(const std::vector<mesh::LatticeTriangle>& triangles,
                                                 const mesh::LatticeValues& values,
                                                 std::vector<std::int32_t>* sampleOf) {
  const std::vector<std::int32_t> twins = mesh::latticeTwins(triangles, values.n0 * values.n1);
  auto m = std::make_shared<mesh::TriMesh>();
  mesh::latticeMesh(*m, triangles, values, mesh::LatticeEmbedding::HeightField, sampleOf, {},
                    twins.empty() ? nullptr : &twins);
  return m;
}

LatticeTriangles::LatticeTriangles(std::vector<mesh::LatticeTriangle> triangles, std::size_t latticeSize)
    : m_triangles(std::move(triangles)), m_latticeSize(latticeSize) {}

const LatticeSurfaceTopology& LatticeTriangles::topology() const {
  std::call_once(m_once, [this] { m_topology = latticeSurfaceTopology(m_triangles, m_latticeSize); });
  return m_topology;
}

LatticeTerrain::LatticeTerrain(std::shared_ptr<const LatticeTriangles> triangles, mesh::LatticeValues values)
    : m_triangles(std::move(triangles)), m_values(std::move(values)) {}

const std::shared_ptr<const mesh::TriMesh>& LatticeTerrain::mesh() const {
  std::call_once(m_once, [this] {
    m_mesh = latticeHeightMesh(m_triangles->triangles(), m_values);
    m_built.store(true);
  });
  return m_mesh;
}

} // namespace splinewave::ui
