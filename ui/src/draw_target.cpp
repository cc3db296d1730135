// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/ui/draw_target.hpp"

#include "splinewave/implicit/regions.hpp"
#include "splinewave/ui/color_map.hpp"
#include "splinewave/ui/curve_view.hpp"
#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/implicit_reconstruction.hpp"
#include "splinewave/ui/isosurface_display.hpp"
#include "splinewave/ui/lattice_terrain.hpp"

#include <algorithm>
#include <optional>

namespace splinewave::ui {

namespace {

/// Interior / exterior of \p mesh at the first isovalue if the Implicit panel asks for colouring.
std::optional<implicit::Regions> regionsFor(const ImplicitOptions& o, const mesh::TriMesh* mesh,
                                            const wavelet::BSplineField& field, bool heightField) {
  if (!mesh || !heightField || o.isovalues.empty() || !(o.showInterior || o.showExterior)) return std::nullopt;
  return implicit::splitRegions(*mesh, &field, o.isovalues.front(), implicitMethod(o.method));
}

} // namespace

std::shared_ptr<const PreparedSurface> DrawTarget::prepare(const std::shared_ptr<const mesh::TriMesh>& m,
                                                           const grid::Grid& samples,
                                                           const std::vector<constraint::Polyline>& constraints,
                                                           const ImplicitOptions& implicit,
                                                           const wavelet::BSplineField& field) const {
  if (!m) return nullptr;
  DisplayMesh shown;
  shown.mesh = m;
  if (frame.heightField) shown = terrainDisplayMesh(m, samples, constraints, frame.exaggeration, detail);
  else if (displayRank(samples) == 3 && samples.components.empty() && !implicit.isovalues.empty() &&
           !implicit.interiorVolume && !implicit.compareMethods)
    shown = isosurfaceDisplayMesh(m, field, {samples.dims[0], samples.dims[1], samples.dims[2]}, implicit.isovalues.front(),
                                  detail);
  return prepare(m, samples, implicit, field, std::move(shown));
}

std::shared_ptr<const PreparedSurface> DrawTarget::prepare(const std::shared_ptr<const mesh::TriMesh>& m,
                                                           const grid::Grid& samples, const ImplicitOptions& implicit,
                                                           const wavelet::BSplineField& field, DisplayMesh shown) const {
  if (!m) return nullptr;
  if (!shown.mesh) shown.mesh = m;
  auto p = std::make_shared<PreparedSurface>();
  p->source = m.get();
  p->frame = frame;
  p->low = range.first;
  p->high = range.second;
  p->simplified = shown.simplified;
  p->drawn = shown.simplified ? PreparedSurface::Drawn::Simplified : PreparedSurface::Drawn::Source;
  p->maxError = shown.maxError;
  p->pixelsPerDataUnit = detail.pixelsPerUnit * frame.exaggeration;
  const auto regions = regionsFor(implicit, shown.mesh.get(), field, frame.heightField);
  if (!regions) {
    p->surface = buildDisplaySurface(*shown.mesh, frame, range.first, range.second, &samples);
    return p;
  }
  const ColorMap warm({{0.0, QVector3D(0.75f, 0.25f, 0.15f)}, {1.0, QVector3D(1.0f, 0.8f, 0.55f)}});
  const ColorMap cool({{0.0, QVector3D(0.1f, 0.25f, 0.6f)}, {1.0, QVector3D(0.6f, 0.8f, 1.0f)}});
  const ColorMap tints = ColorMap::named(frame.colorMap, range.first, range.second);
  const SurfaceMesh in = buildTriMeshSurface(regions->interior, frame, range.first, range.second,
                                             implicit.showInterior ? warm : tints, &samples);
  const SurfaceMesh out = buildTriMeshSurface(regions->exterior, frame, range.first, range.second,
                                              implicit.showExterior ? cool : tints, &samples);
  p->surface = in;
  const auto offset = std::uint32_t(in.vertices.size());
  p->surface.vertices.insert(p->surface.vertices.end(), out.vertices.begin(), out.vertices.end());
  for (std::uint32_t i : out.indices) p->surface.indices.push_back(i + offset);
  for (std::uint32_t i : out.edges) p->surface.edges.push_back(i + offset);
  if (!in.empty() && !out.empty()) {
    p->surface.boundsMin = QVector3D(std::min(in.boundsMin.x(), out.boundsMin.x()), std::min(in.boundsMin.y(), out.boundsMin.y()),
                                     std::min(in.boundsMin.z(), out.boundsMin.z()));
    p->surface.boundsMax = QVector3D(std::max(in.boundsMax.x(), out.boundsMax.x()), std::max(in.boundsMax.y(), out.boundsMax.y()),
                                     std::max(in.boundsMax.z(), out.boundsMax.z()));
  } else if (in.empty()) {
    p->surface.boundsMin = out.boundsMin;
    p->surface.boundsMax = out.boundsMax;
  }
  return p;
}

std::shared_ptr<const PreparedSurface> DrawTarget::prepare(const std::shared_ptr<const LatticeTerrain>& terrain,
                                                           const grid::Grid& samples,
                                                           const std::vector<constraint::Polyline>& constraints,
                                                           const ImplicitOptions& implicit, const wavelet::BSplineField& field,
                                                           const LatticeTriangles* earlier) const {
  if (!terrain) return nullptr;
  const bool tinted = frame.heightField && !implicit.isovalues.empty() && (implicit.showInterior || implicit.showExterior);
  if (tinted) { // the interior / exterior split needs the mesh
    auto p = std::make_shared<PreparedSurface>(*prepare(terrain->mesh(), samples, constraints, implicit, field));
    p->source = terrain.get();
    return p;
  }
  auto p = std::make_shared<PreparedSurface>();
  p->source = terrain.get();
  p->frame = frame;
  p->low = range.first;
  p->high = range.second;
  p->pixelsPerDataUnit = detail.pixelsPerUnit * frame.exaggeration;
  const ColorMap colors = ColorMap::named(frame.colorMap, range.first, range.second);
  const std::size_t budget = std::max<std::size_t>(2, detail.triangleBudget);
  const mesh::LatticeValues& heights = terrain->values();
  const bool fits = !frame.heightField || terrain->faceCount() <= budget;
  const bool sameLattice = samples.dims == std::vector<std::size_t>{heights.n0, heights.n1};
  const bool reuse = !fits && earlier && earlier->size() > 0 && earlier->size() <= budget && sameLattice;
  const DisplayMesh oneShot =
      fits || reuse ? DisplayMesh{}
                    : terrainDisplayMesh(terrain->faceCount(), samples, constraints, frame.exaggeration, detail);
  if (reuse) { // an earlier step's triangles at this channel's heights: what is drawn moves with the data
    p->surface = buildLatticeSurface(earlier->topology(), heights, frame, range.first, range.second, colors);
    p->drawn = PreparedSurface::Drawn::EarlierStep;
    p->simplified = true;
    p->maxError = latticeDisplayError(earlier->triangles(), heights, samples);
  } else if (oneShot.mesh) { // the one-shot display mesh of the samples
    p->surface = buildDisplaySurface(*oneShot.mesh, frame, range.first, range.second, &samples);
    p->drawn = PreparedSurface::Drawn::Simplified;
    p->simplified = true;
    p->maxError = oneShot.maxError;
  } else {
    p->surface = buildLatticeSurface(terrain->topology(), heights, frame, range.first, range.second, colors);
  }
  return p;
}

} // namespace splinewave::ui
