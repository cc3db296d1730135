// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A tetrahedral mesh as plain data (paper §4.2 "tetrahedra", §5.2): points in sample-index
/// coordinates (sample (i, j, k) at (i, j, k)), the data value at each point, and tetrahedra
/// as four point indices with positive orientation: det[p1−p0, p2−p0, p3−p0] > 0.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace splinewave::mesh {

struct TetMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<double> values;                      ///< f at each point (same size as points)
  std::vector<std::array<std::uint32_t, 4>> tets;  ///< positively oriented

  std::size_t pointCount() const { return points.size(); }
  std::size_t tetCount() const { return tets.size(); }
};

/// Signed volume of tetrahedron \p t of \p mesh (positive for the orientation above).
double signedVolume(const TetMesh& mesh, std::size_t t);
/// Sum of the tetrahedra's signed volumes.
double totalVolume(const TetMesh& mesh);

} // namespace splinewave::mesh
