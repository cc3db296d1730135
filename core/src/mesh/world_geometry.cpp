// SPDX-License-Identifier: AGPL-3.0-or-later
// MeshContent → world-coordinate points and index cells, shared by every mesh exporter.
#include "splinewave/mesh/world_geometry.hpp"

#include "splinewave/error.hpp"

#include <string>

namespace splinewave::mesh {

WorldGeometry toWorldGeometry(const MeshContent& content, const WorldTransform& transform) {
  WorldGeometry w;
  const bool flip = transform.mirrors();
  const auto addPoint = [&](const std::array<double, 3>& p, double value) {
    w.points.push_back(transform.apply(p));
    w.values.push_back(value);
  };
  if (content.triangles != nullptr) {
    const TriMesh& mesh = *content.triangles;
    const auto value = findValueProperty(mesh);
    const auto base = static_cast<std::int64_t>(w.points.size());
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      addPoint({p[0], p[1], p[2]}, value.is_valid() ? mesh.property(value, v) : p[2]);
    }
    for (auto f : mesh.faces()) {
      std::array<std::int64_t, 3> ids{};
      int n = 0;
      for (auto fv : mesh.fv_range(f))
        if (n < 3) ids[n++] = base + fv.idx();
      if (flip) std::swap(ids[1], ids[2]);
      w.triangles.push_back(ids);
    }
  }
  if (content.tetrahedra != nullptr) {
    const TetMesh& mesh = *content.tetrahedra;
    if (mesh.values.size() != mesh.points.size())
      throw InvalidArgument("TetMesh: " + std::to_string(mesh.values.size()) + " values for " +
                            std::to_string(mesh.points.size()) + " points");
    const auto base = static_cast<std::int64_t>(w.points.size());
    for (std::size_t i = 0; i < mesh.points.size(); ++i) addPoint(mesh.points[i], mesh.values[i]);
    for (const auto& t : mesh.tets) {
      std::array<std::int64_t, 4> ids{base + t[0], base + t[1], base + t[2], base + t[3]};
      if (flip) std::swap(ids[2], ids[3]);
      w.tetrahedra.push_back(ids);
    }
  }
  for (const TriangleSet& set : content.triangleSets) {
    const auto base = static_cast<std::int64_t>(w.points.size());
    for (const auto& p : set.points) addPoint(p, set.value);
    for (const auto& t : set.triangles) {
      std::array<std::int64_t, 3> ids{base + t[0], base + t[1], base + t[2]};
      if (flip) std::swap(ids[1], ids[2]);
      w.triangles.push_back(ids);
    }
  }
  for (const Polyline3& line : content.lines) {
    if (line.points.empty()) continue;
    const auto base = static_cast<std::int64_t>(w.points.size());
    std::vector<std::int64_t> ids;
    for (const auto& p : line.points) {
      ids.push_back(static_cast<std::int64_t>(w.points.size()));
      addPoint(p, line.value);
    }
    if (line.closed && line.points.size() > 2) ids.push_back(base);
    w.lines.push_back(std::move(ids));
  }
  return w;
}

} // namespace splinewave::mesh
