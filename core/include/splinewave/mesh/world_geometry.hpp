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

} // namespace splinewave::mesh
