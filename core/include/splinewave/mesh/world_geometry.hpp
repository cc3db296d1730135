// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A MeshContent as one world-coordinate point list with index cells, visited element by element
/// — the single place where every exporter (OBJ, VTU, VTP, PLY, STL) applies the world transform
/// and the winding fix, so all formats carry the same coordinates. The exporters stream: nothing
/// here holds a copy of the geometry.
#include "splinewave/mesh/mesh_content.hpp"
#include "splinewave/mesh/world_transform.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <span>

namespace splinewave::mesh {

/// Points come in the order triangles' vertices, tetrahedra's points, triangle sets' points,
/// polylines' points, each with one value (the TriMesh's value property or its z, the TetMesh's
/// values, the set's or polyline's value); cells index into that list.
using WorldPointVisitor = std::function<void(const std::array<double, 3>& point, double value)>;
/// A triangle, counter-clockwise in world space.
using WorldTriangleVisitor = std::function<void(const std::array<std::int64_t, 3>& triangle)>;
/// A tetrahedron, of positive volume in world space.
using WorldTetrahedronVisitor = std::function<void(const std::array<std::int64_t, 4>& tetrahedron)>;
/// A polyline's point indices (a closed line repeats its first one at the end).
using WorldLineVisitor = std::function<void(std::span<const std::int64_t> ids)>;
/// Every point of \p content through \p transform, with its value. Throws InvalidArgument when a
/// TetMesh has a different number of values than points.
void forEachWorldPoint(const MeshContent& content, const WorldTransform& transform, const WorldPointVisitor& visit);
/// Every triangle (the TriMesh's faces, then the triangle sets'), winding reversed when
/// \p transform mirrors (det < 0).
void forEachWorldTriangle(const MeshContent& content, const WorldTransform& transform, const WorldTriangleVisitor& visit);
/// Every tetrahedron, two vertices swapped when \p transform mirrors.
void forEachWorldTetrahedron(const MeshContent& content, const WorldTransform& transform,
                             const WorldTetrahedronVisitor& visit);
/// Every polyline; empty polylines are skipped.
void forEachWorldLine(const MeshContent& content, const WorldLineVisitor& visit);
/// What the visitors give: points, triangles, tetrahedra and (non-empty) polylines.
MeshCounts worldCounts(const MeshContent& content);
/// The number of indices forEachWorldLine gives \p line (0 for an empty one).
std::size_t worldLineIndexCount(const Polyline3& line);

} // namespace splinewave::mesh
