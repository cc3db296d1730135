// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Conformity checks of tetrahedral meshes: how many tetrahedra use each triangular face.
#include "splinewave/mesh/tet_mesh.hpp"

#include <algorithm>
#include <array>
#include <map>

namespace splinewave::test {

/// Face (sorted point indices) → number of tetrahedra of \p mesh having it. In a conforming
/// mesh every count is 1 (boundary) or 2.
inline std::map<std::array<std::uint32_t, 3>, int> faceUseCounts(const mesh::TetMesh& mesh) {
  std::map<std::array<std::uint32_t, 3>, int> faces;
  for (const auto& t : mesh.tets)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> f{};
      for (int i = 0, n = 0; i < 4; ++i)
        if (i != skip) f[std::size_t(n++)] = t[std::size_t(i)];
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  return faces;
}

} // namespace splinewave::test
