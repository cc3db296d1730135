// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A MeshContent flattened into one world-coordinate point list with index cells — the single
/// place where every exporter (OBJ, VTU, VTP, PLY, STL) applies the world transform and the
/// winding fix, so all formats carry the same coordinates.
#include "splinewave/mesh/mesh_content.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace splinewave::mesh {

/// Points in world coordinates with one value each; cells index into them. Points come in the
/// order triangles' vertices, tetrahedra's points, triangle sets' points, polylines' points.
struct WorldGeometry {
  std::vector<std::array<double, 3>> points;
  std::vector<double> values;
  std::vector<std::array<std::int64_t, 3>> triangles; ///< counter-clockwise in world space
  std::vector<std::array<std::int64_t, 4>> tetrahedra; ///< positive volume in world space
  /// One index list per polyline; a closed line repeats its first index at the end.
  std::vector<std::vector<std::int64_t>> lines;

  /// Counts of what this geometry holds (points as shared here).
  MeshCounts counts() const { return {points.size(), triangles.size(), tetrahedra.size(), lines.size()}; }
};

/// Flattens \p content through \p transform. A mirroring transform (det < 0) reverses triangle
/// winding and swaps two tetrahedron vertices. Empty polylines are skipped. Throws
/// InvalidArgument when a TetMesh has a different number of values than points.
WorldGeometry toWorldGeometry(const MeshContent& content, const WorldTransform& transform);

/// The same geometry one element at a time, for exporters that stream instead of holding a
/// WorldGeometry (its points and cells can be several times the content's size): each visitor
/// sees the elements of the vector toWorldGeometry fills, in its order, with the same indices.
using WorldPointVisitor = std::function<void(const std::array<double, 3>& point, double value)>;
using WorldTriangleVisitor = std::function<void(const std::array<std::int64_t, 3>& triangle)>;
using WorldTetrahedronVisitor = std::function<void(const std::array<std::int64_t, 4>& tetrahedron)>;
/// A polyline's point indices (a closed line repeats its first one at the end).
using WorldLineVisitor = std::function<void(std::span<const std::int64_t> ids)>;
/// WorldGeometry::points and values. Throws InvalidArgument as toWorldGeometry.
void forEachWorldPoint(const MeshContent& content, const WorldTransform& transform, const WorldPointVisitor& visit);
/// WorldGeometry::triangles (winding reversed when \p transform mirrors).
void forEachWorldTriangle(const MeshContent& content, const WorldTransform& transform, const WorldTriangleVisitor& visit);
/// WorldGeometry::tetrahedra (two vertices swapped when \p transform mirrors).
void forEachWorldTetrahedron(const MeshContent& content, const WorldTransform& transform,
                             const WorldTetrahedronVisitor& visit);
/// WorldGeometry::lines; empty polylines are skipped.
void forEachWorldLine(const MeshContent& content, const WorldLineVisitor& visit);
/// What toWorldGeometry(content, …).counts() gives, counted without building anything.
MeshCounts worldCounts(const MeshContent& content);
/// The number of indices forEachWorldLine gives \p line (0 for an empty one).
std::size_t worldLineIndexCount(const Polyline3& line);

} // namespace splinewave::mesh
