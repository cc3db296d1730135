// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Internal: lattice triangles in row order (a stable counting sort on each triangle's lowest
// sample's row), so that walking a mesh touches nearby memory; half-edge twins follow.
#include "splinewave/mesh/quadtree_triangulation.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace splinewave::mesh::detail {

/// Reorders \p tris (samples of an n0 × n1 lattice) by row; \p twins (optional, 3 per triangle,
/// half-edge 3t + k, −1 on the border) is renumbered to match.
inline void sortTrianglesByRow(std::vector<LatticeTriangle>& tris, std::size_t n0, std::size_t n1,
                               std::vector<std::int32_t>* twins = nullptr) {
  auto rowOf = [n0](const LatticeTriangle& t) { return std::size_t(std::min({t.v[0], t.v[1], t.v[2]})) / n0; };
  std::vector<std::int32_t> first(n1 + 1, 0), slotOf(tris.size());
  for (const LatticeTriangle& t : tris) ++first[rowOf(t) + 1];
  for (std::size_t r = 1; r < first.size(); ++r) first[r] += first[r - 1];
  for (std::size_t t = 0; t < tris.size(); ++t) slotOf[t] = first[rowOf(tris[t])]++;
  std::vector<LatticeTriangle> sorted(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t) sorted[std::size_t(slotOf[t])] = tris[t];
  tris.swap(sorted);
  if (!twins) return;
  std::vector<std::int32_t> moved(twins->size());
  for (std::size_t t = 0; t < slotOf.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::int32_t f = (*twins)[3 * t + k];
      moved[3 * std::size_t(slotOf[t]) + k] = f < 0 ? -1 : 3 * slotOf[std::size_t(f / 3)] + f % 3;
    }
  twins->swap(moved);
}

} // namespace splinewave::mesh::detail
