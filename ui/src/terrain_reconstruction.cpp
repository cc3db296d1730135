// SPDX-License-Identifier: AGPL-3.0-or-later
// Per-channel adaptive terrain meshes for the studio (paper §4.2, eq. 9) via the core's refiner.
#include "splinewave/ui/terrain_reconstruction.hpp"

#include "splinewave/app/geometry_output.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"
#include "splinewave/mesh/quadtree_triangulation.hpp"
#include "splinewave/ui/display_lod.hpp"
#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/mesh_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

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

namespace {

/// The OpenMesh mesh of the refiner's last lattice triangles, written in place (no copy), the
/// faces on no-data dropped unless \p keepNoData.
std::shared_ptr<const mesh::TriMesh> latticeTriMesh(const mesh::ProgressiveRefiner& refiner,
                                                    const std::vector<std::uint8_t>& noDataMask, bool keepNoData) {
  std::vector<std::int32_t> sampleOf;
  const std::shared_ptr<mesh::TriMesh> m = latticeHeightMesh(refiner.triangles(), refiner.values(), &sampleOf);
  if (!keepNoData && !noDataMask.empty()) {
    std::vector<std::uint8_t> vertexNoData(sampleOf.size());
    for (std::size_t v = 0; v < sampleOf.size(); ++v) vertexNoData[v] = noDataMask[std::size_t(sampleOf[v])];
    app::removeFaces(*m, mesh::noDataFaces(*m, vertexNoData));
  }
  return m;
}

} // namespace

std::shared_ptr<const mesh::TriMesh> TerrainReconstructor::meshAt(const stream::StreamDecoder& decoder,
                                                                  int channels) {
  if (!m_meshing.enabled || channels < 1) return nullptr;
  refine(decoder, channels);
  return buildMesh();
}

std::size_t TerrainReconstructor::refine(const stream::StreamDecoder& decoder, int channels,
                                         const wavelet::BSplineField* channelField) {
  m_cost = {};
  m_refinerMesh = nullptr;
  if (!m_meshing.enabled || channels < 1) return 0;
  const stream::StreamHeader& h = decoder.header();
  if (!m_mesher) {
    const auto dims = h.activeDims();
    m_mesher = std::make_unique<app::TerrainMesher>(meshSettingsOf(m_meshing), dims[0], dims[1], decoder.plan(),
                                                    h.valueMax - h.valueMin, m_meshing.constraints,
                                                    decoder.noDataMask());
    m_noData = decoder.noDataMask();
  }
  m_cost.channels = channels;
  m_lattice = false;
  // A step at or before one kept was refined again from the start (fewer channels than before).
  while (!m_earlier.empty() && m_earlier.back().first >= channels) m_earlier.pop_back();
  WorkClock clock;
  const std::optional<wavelet::BSplineField> made =
      channelField ? std::nullopt : std::optional(decoder.field(std::size_t(channels)));
  const wavelet::BSplineField& field = channelField ? *channelField : *made;
  std::size_t known = 0;
  if (m_meshing.progressive && m_meshing.constraints.empty()) {
    // The refinement alone; buildMesh writes one mesh from its lattice triangles.
    known = m_mesher->refineLattice(field, channels - 1).size();
    const bool dropsNoData = !m_mesher->settings().keepNoData &&
                             std::any_of(m_noData.begin(), m_noData.end(), [](std::uint8_t f) { return f != 0; });
    if (dropsNoData) known = 0;
    // Drawn from the triangles themselves: only where the mesh would drop nothing and the
    // viewport hides no no-data (buildTriMeshSurface), i.e. a stream without no-data.
    m_lattice = std::none_of(m_noData.begin(), m_noData.end(), [](std::uint8_t f) { return f != 0; });
  } else {
    m_refinerMesh = &m_mesher->meshAt(field, channels - 1);
  }
  m_cost.refine = clock.lap();
  return known;
}

std::shared_ptr<const LatticeTerrain> TerrainReconstructor::latticeTerrain() {
  if (!m_lattice || !m_mesher || m_cost.channels < 1) return nullptr;
  WorkClock clock;
  const mesh::ProgressiveRefiner& refiner = *m_mesher->refiner();
  const mesh::LatticeValues& values = refiner.values();
  auto triangles = std::make_shared<const LatticeTriangles>(refiner.triangles(), values.n0 * values.n1);
  auto out = std::make_shared<const LatticeTerrain>(triangles, values);
  if (triangles->size() <= kMaxDisplayTriangles) m_earlier.emplace_back(m_cost.channels, std::move(triangles));
  m_cost.mesh = clock.lap();
  m_cost.triangles = out->faceCount();
  return out;
}

std::shared_ptr<const LatticeTriangles> TerrainReconstructor::earlierTriangles(std::size_t budget) const {
  for (auto at = m_earlier.rbegin(); at != m_earlier.rend(); ++at)
    if (at->first < m_cost.channels && at->second->size() <= budget) return at->second;
  return nullptr;
}

std::shared_ptr<const mesh::TriMesh> TerrainReconstructor::buildMesh() {
  if (!m_mesher || m_cost.channels < 1) return nullptr;
  WorkClock clock;
  std::shared_ptr<const mesh::TriMesh> out =
      m_refinerMesh ? std::make_shared<const mesh::TriMesh>(app::dropNoData(*m_refinerMesh, m_mesher->settings()))
                    : latticeTriMesh(*m_mesher->refiner(), m_noData, m_mesher->settings().keepNoData);
  m_cost.mesh = clock.lap();
  m_cost.triangles = out->n_faces();
  ++m_meshesBuilt;
  return out;
}

} // namespace splinewave::ui
