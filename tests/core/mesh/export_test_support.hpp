// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Shared by the export tests: a small terrain mesh with values.
#include "splinewave/mesh/tri_mesh.hpp"

#include <vector>

namespace splinewave::test {

/// A 3×3-sample height field triangulated into 8 counter-clockwise triangles, z = value =
/// 100 + i + 10 j.
inline mesh::TriMesh smallTerrain() {
  using mesh::TriMesh;
  TriMesh m;
  auto value = valueProperty(m);
  std::vector<OpenMesh::VertexHandle> v;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const double f = 100.0 + i + 10.0 * j;
      v.push_back(m.add_vertex(TriMesh::Point(i, j, f)));
      m.property(value, v.back()) = f;
    }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int a = i + 3 * j;
      addTriangle(m, v[a], v[a + 1], v[a + 4]);
      addTriangle(m, v[a], v[a + 4], v[a + 3]);
    }
  return m;
}

} // namespace splinewave::test
