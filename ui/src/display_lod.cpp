// SPDX-License-Identifier: AGPL-3.0-or-later
// Display meshes of terrain meshes within a triangle budget (screen-space level of detail).
#include "splinewave/ui/display_lod.hpp"

#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <QVector3D>

namespace splinewave::ui {

std::size_t displayTriangleBudget(double devicePixels) {
  if (!(devicePixels > 0)) return kMaxDisplayTriangles;
  return std::clamp(std::size_t(devicePixels / 4.0), kMinDisplayTriangles, kMaxDisplayTriangles);
}

namespace {

mesh::VerticalError errorAgainst(const mesh::TriMesh& m, const grid::Grid& samples) {
  std::vector<std::uint8_t> skip(samples.values.size(), 0);
  for (std::size_t i = 0; i < skip.size(); ++i)
    skip[i] = (!samples.noData.empty() && samples.noData[i]) || !std::isfinite(samples.values[i]) ? 1 : 0;
  return mesh::verticalError(m, samples.values, samples.dims[0], samples.dims[1], skip);
}

} // namespace

DisplayMesh terrainDisplayMesh(const std::shared_ptr<const mesh::TriMesh>& trueMesh, const grid::Grid& samples,
                               const std::vector<constraint::Polyline>& constraints, double exaggeration,
                               const DisplayDetail& detail) {
  DisplayMesh out;
  out.mesh = trueMesh;
  const std::size_t budget = std::max<std::size_t>(2, detail.triangleBudget);
  if (!trueMesh || trueMesh->n_faces() <= budget || samples.dims.size() != 2 || samples.dims[0] < 2 ||
      samples.dims[1] < 2)
    return out;
  // Data units per device pixel of vertical error on screen (at the focal point).
  const double pixelsPerDataUnit = detail.pixelsPerUnit * exaggeration;
  mesh::InsertionSettings settings;
  settings.constraints = constraints;
  settings.target = mesh::ErrorTarget::TriangleBudget;
  settings.maxTriangles = budget;
  mesh::TerrainMesh display = mesh::meshTerrain(samples, settings);
  mesh::VerticalError error = errorAgainst(display.mesh, samples);
  if (pixelsPerDataUnit > 0 && error.maxError * pixelsPerDataUnit < 0.5) {
    // The budget is more than the screen can show: half a pixel is enough.
    settings.target = mesh::ErrorTarget::Absolute;
    settings.epsilon = 0.5 / pixelsPerDataUnit;
    mesh::TerrainMesh coarser = mesh::meshTerrain(samples, settings);
    if (coarser.mesh.n_faces() < display.mesh.n_faces()) {
      display = std::move(coarser);
      error = errorAgainst(display.mesh, samples);
    }
  }
  out.mesh = std::make_shared<const mesh::TriMesh>(std::move(display.mesh));
  out.simplified = true;
  out.maxError = error.maxError;
  out.errorPixels = pixelsPerDataUnit > 0 ? error.maxError * pixelsPerDataUnit : 0;
  return out;
}

ClusteredSurface clusteredSurface(const mesh::TriMesh& m, const SampleFrame& frame, std::size_t budget) {
  ClusteredSurface out;
  std::vector<QVector3D> positions(m.n_vertices());
  QVector3D lo, hi;
  for (const auto v : m.vertices()) {
    const auto& p = m.point(v);
    const QVector3D q = frame.toLocal(p[0], p[1], p[2]);
    positions[std::size_t(v.idx())] = q;
    if (v.idx() == 0) lo = hi = q;
    lo = QVector3D(std::min(lo.x(), q.x()), std::min(lo.y(), q.y()), std::min(lo.z(), q.z()));
    hi = QVector3D(std::max(hi.x(), q.x()), std::max(hi.y(), q.y()), std::max(hi.z(), q.z()));
  }
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangles.reserve(m.n_faces());
  double area = 0;
  for (const auto f : m.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (const auto v : m.fv_range(f))
      if (k < 3) t[std::size_t(k++)] = std::uint32_t(v.idx());
    if (k != 3) continue;
    triangles.push_back(t);
    area += 0.5 * double(QVector3D::crossProduct(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]).length());
  }
  // About two triangles per occupied cell: cells of area / (budget / 2) to start.
  double h = std::sqrt(std::max(area, 1e-12) / (double(std::max<std::size_t>(budget, 4)) / 2.0));
  const std::size_t limit = std::max<std::size_t>(budget, 1);
  for (int attempt = 0; attempt < 12; ++attempt, h *= 1.2) {
    std::unordered_map<std::uint64_t, std::uint32_t> cellOf;
    std::vector<QVector3D> sum;
    std::vector<int> count;
    std::vector<std::uint32_t> cluster(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const QVector3D d = (positions[i] - lo) / float(h);
      const std::uint64_t key = (std::uint64_t(std::max(0.0f, d.x())) & 0x1FFFFF) |
                                (std::uint64_t(std::max(0.0f, d.y())) & 0x1FFFFF) << 21 |
                                (std::uint64_t(std::max(0.0f, d.z())) & 0x1FFFFF) << 42;
      const auto [it, added] = cellOf.try_emplace(key, std::uint32_t(sum.size()));
      if (added) {
        sum.emplace_back(0, 0, 0);
        count.push_back(0);
      }
      sum[it->second] += positions[i];
      ++count[it->second];
      cluster[i] = it->second;
    }
    std::vector<std::array<std::uint32_t, 3>> kept;
    std::unordered_set<std::uint64_t> seen;
    for (const auto& t : triangles) {
      std::array<std::uint32_t, 3> c{cluster[t[0]], cluster[t[1]], cluster[t[2]]};
      if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
      std::array<std::uint32_t, 3> sorted = c;
      std::sort(sorted.begin(), sorted.end());
      // 21 bits each are enough for the ≤ 2 M clusters a budget leaves; a collision only drops a triangle.
      const std::uint64_t key = std::uint64_t(sorted[0] & 0x1FFFFF) | std::uint64_t(sorted[1] & 0x1FFFFF) << 21 |
                                std::uint64_t(sorted[2] & 0x1FFFFF) << 42;
      if (seen.insert(key).second) kept.push_back(c);
    }
    if (kept.size() > limit && attempt + 1 < 12) continue;
    SurfaceMesh& s = out.surface;
    const QVector3D bone(0.86f, 0.8f, 0.7f);
    std::vector<QVector3D> normals(sum.size(), QVector3D(0, 0, 0));
    std::vector<QVector3D> centres(sum.size());
    for (std::size_t c = 0; c < sum.size(); ++c) centres[c] = sum[c] / float(count[c]);
    for (const auto& t : kept) {
      const QVector3D n = QVector3D::crossProduct(centres[t[1]] - centres[t[0]], centres[t[2]] - centres[t[0]]);
      for (std::uint32_t i : t) normals[i] += n;
      s.indices.insert(s.indices.end(), t.begin(), t.end());
    }
    s.vertices.resize(sum.size());
    for (std::size_t c = 0; c < sum.size(); ++c) {
      QVector3D n = normals[c].normalized();
      if (n.isNull()) n = QVector3D(0, 0, 1);
      s.vertices[c] = SurfaceVertex{{centres[c].x(), centres[c].y(), centres[c].z()}, {n.x(), n.y(), n.z()},
                                    {bone.x(), bone.y(), bone.z()}};
    }
    s.boundsMin = lo;
    s.boundsMax = hi;
    s.edges = uniqueEdges(s.indices);
    out.cellSize = h;
    break;
  }
  return out;
}

} // namespace splinewave::ui
