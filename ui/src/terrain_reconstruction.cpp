// SPDX-License-Identifier: AGPL-3.0-or-later
// Per-channel adaptive terrain meshes for the studio (paper §4.2, eq. 9) via the core's refiner.
#include "splinewave/ui/terrain_reconstruction.hpp"

#include "splinewave/mesh/quadtree_insertion.hpp"
#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/mesh_geometry.hpp"

#include <cmath>

namespace splinewave::ui {

TerrainMeshing terrainMeshing(const Project& project, const grid::Grid& dataset,
                              const std::vector<constraint::Polyline>& decoded) {
  TerrainMeshing m;
  m.enabled = displayRank(dataset) == 2 && dataset.components.empty() &&
              project.reconstruction.triangulation == "adaptive";
  m.progressive = project.reconstruction.progressive;
  m.epsilon0 = project.reconstruction.epsilon0;
  m.mesh = app::meshSettings(schemaSettings(project, app::kReconstruction));
  const compress::CompressSettings settings = compressSettings(project);
  m.constraints = settings.constraints;
  const bool lossless = decoded.size() == m.constraints.size();
  for (std::size_t i = 0; i < m.constraints.size(); ++i) {
    constraint::Polyline& p = m.constraints[i];
    if (lossless && decoded[i].coords == p.coords) {
      p.values = decoded[i].values;
      continue;
    }
    for (std::size_t v = 0; v < p.vertexCount(); ++v) {
      const double value = bilinearValue(dataset, p.coords[2 * v], p.coords[2 * v + 1]);
      p.values[v] = std::isfinite(value) ? value : dataset.valueRange().first;
    }
  }
  return m;
}

TerrainReconstructor::TerrainReconstructor(TerrainMeshing meshing) : m_meshing(std::move(meshing)) {}
TerrainReconstructor::~TerrainReconstructor() = default;

app::MeshSettings meshSettingsOf(const TerrainMeshing& meshing) {
  app::MeshSettings s = meshing.mesh;
  if (!s.epsilon && s.maxTriangles == 0) s.epsilonRel = meshing.epsilon0;
  s.progressive = meshing.progressive;
  return s;
}

std::shared_ptr<const mesh::TriMesh> TerrainReconstructor::meshAt(const stream::StreamDecoder& decoder,
                                                                  int channels) {
  if (!m_meshing.enabled || channels < 1) return nullptr;
  const stream::StreamHeader& h = decoder.header();
  if (!m_mesher) {
    const auto dims = h.activeDims();
    m_mesher = std::make_unique<app::TerrainMesher>(meshSettingsOf(m_meshing), dims[0], dims[1], decoder.plan(),
                                                    h.valueMax - h.valueMin, m_meshing.constraints,
                                                    decoder.noDataMask());
  }
  const mesh::TerrainMesh& t = m_mesher->meshAt(decoder.field(std::size_t(channels)), channels - 1);
  return std::make_shared<const mesh::TriMesh>(app::dropNoData(t, m_mesher->settings()));
}

} // namespace splinewave::ui
