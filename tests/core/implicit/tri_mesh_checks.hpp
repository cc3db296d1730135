// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Area checks of terrain meshes for the region tests.
#include "splinewave/mesh/tri_mesh.hpp"

#include <vector>

namespace splinewave::test {

/// Σ of the (x, y)-projected signed triangle areas of \p m (counter-clockwise positive).
inline double projectedArea(const mesh::TriMesh& m) {
  double area = 0.0;
  for (const auto f : m.faces()) {
    std::vector<mesh::TriMesh::Point> p;
    for (const auto v : m.fv_range(f)) p.push_back(m.point(v));
    area += 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
  }
  return area;
}

} // namespace splinewave::test
