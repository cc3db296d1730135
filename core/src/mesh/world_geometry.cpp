// SPDX-License-Identifier: AGPL-3.0-or-later
// MeshContent → world-coordinate points and index cells, visited element by element, shared by
// every mesh exporter.
#include "splinewave/mesh/world_geometry.hpp"

#include "splinewave/error.hpp"

#include <string>
#include <utility>

namespace splinewave::mesh {

namespace {

std::int64_t tetPointBase(const MeshContent& content) {
  return content.triangles != nullptr ? std::int64_t(content.triangles->n_vertices()) : 0;
}

std::int64_t setPointBase(const MeshContent& content) {
  return tetPointBase(content) + (content.tetrahedra != nullptr ? std::int64_t(content.tetrahedra->points.size()) : 0);
}

std::int64_t linePointBase(const MeshContent& content) {
  std::int64_t base = setPointBase(content);
  for (const TriangleSet& set : content.triangleSets) base += std::int64_t(set.points.size());
  return base;
}

} // namespace

void forEachWorldPoint(const MeshContent& content, const WorldTransform& transform, const WorldPointVisitor& visit) {
  if (content.triangles != nullptr) {
    const TriMesh& mesh = *content.triangles;
    const auto value = findValueProperty(mesh);
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      visit(transform.apply({p[0], p[1], p[2]}), value.is_valid() ? mesh.property(value, v) : p[2]);
    }
  }
  if (content.tetrahedra != nullptr) {
    const TetMesh& mesh = *content.tetrahedra;
    if (mesh.values.size() != mesh.points.size())
      throw InvalidArgument("TetMesh: " + std::to_string(mesh.values.size()) + " values for " +
                            std::to_string(mesh.points.size()) + " points");
    for (std::size_t i = 0; i < mesh.points.size(); ++i) visit(transform.apply(mesh.points[i]), mesh.values[i]);
  }
  for (const TriangleSet& set : content.triangleSets)
    for (const auto& p : set.points) visit(transform.apply(p), set.value);
  for (const Polyline3& line : content.lines)
    for (const auto& p : line.points) visit(transform.apply(p), line.value);
}

void forEachWorldTriangle(const MeshContent& content, const WorldTransform& transform, const WorldTriangleVisitor& visit) {
  const bool flip = transform.mirrors();
  if (content.triangles != nullptr) {
    const TriMesh& mesh = *content.triangles;
    for (auto f : mesh.faces()) {
      std::array<std::int64_t, 3> ids{};
      int n = 0;
      for (auto fv : mesh.fv_range(f))
        if (n < 3) ids[n++] = fv.idx();
      if (flip) std::swap(ids[1], ids[2]);
      visit(ids);
    }
  }
  std::int64_t base = setPointBase(content);
  for (const TriangleSet& set : content.triangleSets) {
    for (const auto& t : set.triangles) {
      std::array<std::int64_t, 3> ids{base + t[0], base + t[1], base + t[2]};
      if (flip) std::swap(ids[1], ids[2]);
      visit(ids);
    }
    base += std::int64_t(set.points.size());
  }
}

void forEachWorldTetrahedron(const MeshContent& content, const WorldTransform& transform,
                             const WorldTetrahedronVisitor& visit) {
  if (content.tetrahedra == nullptr) return;
  const bool flip = transform.mirrors();
  const auto base = tetPointBase(content);
  for (const auto& t : content.tetrahedra->tets) {
    std::array<std::int64_t, 4> ids{base + t[0], base + t[1], base + t[2], base + t[3]};
    if (flip) std::swap(ids[2], ids[3]);
    visit(ids);
  }
}

MeshCounts worldCounts(const MeshContent& content) {
  MeshCounts c;
  c.points = std::size_t(linePointBase(content));
  if (content.triangles != nullptr) c.triangles += content.triangles->n_faces();
  for (const TriangleSet& set : content.triangleSets) c.triangles += set.triangles.size();
  if (content.tetrahedra != nullptr) c.tetrahedra = content.tetrahedra->tets.size();
  for (const Polyline3& line : content.lines) {
    c.points += line.points.size();
    c.polylines += line.points.empty() ? 0 : 1;
  }
  return c;
}

std::size_t worldLineIndexCount(const Polyline3& line) {
  return line.points.size() + (line.closed && line.points.size() > 2 ? 1 : 0);
}

void forEachWorldLine(const MeshContent& content, const WorldLineVisitor& visit) {
  std::int64_t base = linePointBase(content);
  std::vector<std::int64_t> ids;
  for (const Polyline3& line : content.lines) {
    if (line.points.empty()) continue;
    ids.clear();
    for (std::size_t i = 0; i < line.points.size(); ++i) ids.push_back(base + std::int64_t(i));
    if (worldLineIndexCount(line) > line.points.size()) ids.push_back(base); // closed: back to the first
    visit(ids);
    base += std::int64_t(line.points.size());
  }
}

} // namespace splinewave::mesh
