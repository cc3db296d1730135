// SPDX-License-Identifier: AGPL-3.0-or-later
// The octree cell structure of paper §4.2 / Fig. 14 (in 3-D): cells split into 8 and the tree
// grows as progression proceeds; its leaves are the remaining cells.
#include "splinewave/mesh/octree.hpp"

#include "splinewave/error.hpp"

#include <bit>
#include <string>

namespace splinewave::mesh {

Octree::Octree(std::array<std::size_t, 3> dims, int levels) : m_dims(dims), m_levels(levels) {
  if (levels < 0 || levels > 20)
    throw InvalidArgument("levels: the octree takes 0…20 levels, got " + std::to_string(levels));
  for (std::size_t a = 0; a < 3; ++a)
    if (dims[a] < 2 || dims[a] > (std::size_t(1) << 24))
      throw InvalidArgument("dims: axis " + std::to_string(a) + " needs 2…2^24 samples, got " + std::to_string(dims[a]));
  const std::size_t h = rootSize();
  for (std::size_t a = 0; a < 3; ++a) m_roots[a] = (dims[a] - 1 + h - 1) / h;
  m_kept.assign(dims[0] * dims[1] * dims[2], 0);
  for (std::size_t k = 0; k < m_roots[2]; ++k)
    for (std::size_t j = 0; j < m_roots[1]; ++j)
      for (std::size_t i = 0; i < m_roots[0]; ++i) {
        OctreeNode n;
        n.lo = {std::uint32_t(i * h), std::uint32_t(j * h), std::uint32_t(k * h)};
        m_nodes.push_back(n);
        if (insideDomain(n)) markCorners(n);
      }
  m_leafCount = m_nodes.size();
  // Split every cell that straddles the upper border until the leaves tile the domain.
  for (std::size_t i = 0; i < m_nodes.size(); ++i)
    if (m_nodes[i].isLeaf() && !insideDomain(m_nodes[i])) split(i);
}

bool Octree::insideDomain(const OctreeNode& n) const {
  const std::size_t h = cellSize(n);
  for (std::size_t a = 0; a < 3; ++a)
    if (n.lo[a] + h > m_dims[a] - 1) return false;
  return true;
}

void Octree::markCorners(const OctreeNode& n) {
  const std::uint32_t h = cellSize(n);
  for (int c = 0; c < 8; ++c) {
    std::uint8_t& k = m_kept[sampleIndex(n.lo[0] + (c & 1 ? h : 0), n.lo[1] + (c & 2 ? h : 0), n.lo[2] + (c & 4 ? h : 0))];
    if (!k) k = 1, ++m_keptCount;
  }
}

bool Octree::split(std::size_t index) {
  if (!m_nodes[index].isLeaf() || cellSize(m_nodes[index]) < 2) return false;
  const OctreeNode parent = m_nodes[index];
  const std::uint32_t half = cellSize(parent) / 2;
  const auto first = std::int32_t(m_nodes.size());
  std::uint8_t mask = 0;
  for (int c = 0; c < 8; ++c) {
    OctreeNode child;
    child.level = std::uint8_t(parent.level + 1);
    bool inside = true;
    for (std::size_t a = 0; a < 3; ++a) {
      child.lo[a] = parent.lo[a] + ((c >> a) & 1 ? half : 0);
      if (child.lo[a] >= m_dims[a] - 1) inside = false;
    }
    if (!inside) continue;
    mask |= std::uint8_t(1u << c);
    m_nodes.push_back(child);
  }
  m_nodes[index].firstChild = first;
  m_nodes[index].childMask = mask;
  // A straddling cell was never counted as a leaf of the domain's tiling once split.
  m_leafCount += std::size_t(std::popcount(mask));
  --m_leafCount;
  for (std::size_t i = std::size_t(first); i < m_nodes.size(); ++i) {
    if (insideDomain(m_nodes[i]))
      markCorners(m_nodes[i]);
    else
      split(i); // straddles the border: only during construction (roots); recursion depth ≤ M
  }
  return true;
}

std::size_t Octree::leafContaining(const std::array<std::uint32_t, 3>& p) const {
  const std::size_t h = rootSize();
  std::size_t r[3];
  for (std::size_t a = 0; a < 3; ++a) r[a] = std::min<std::size_t>(p[a] / h, m_roots[a] - 1);
  std::size_t idx = r[0] + m_roots[0] * (r[1] + m_roots[1] * r[2]);
  while (!m_nodes[idx].isLeaf()) {
    const OctreeNode& n = m_nodes[idx];
    const std::uint32_t half = cellSize(n) / 2;
    unsigned c = 0;
    for (std::size_t a = 0; a < 3; ++a) {
      const unsigned bit = 1u << a;
      // Upper half when p is at or beyond the midpoint and that child exists.
      if (p[a] >= n.lo[a] + half) {
        // Pick the child with bit set only if some child with that bit exists.
        c |= bit;
      }
    }
    // Fall back to a lower child along axes whose upper child is absent (border).
    while (!((n.childMask >> c) & 1u)) {
      unsigned fixed = 0;
      for (std::size_t a = 0; a < 3 && !fixed; ++a)
        if ((c >> a) & 1u) {
          const unsigned lower = c & ~(1u << a);
          // Only drop an axis bit whose upper half lies outside the domain.
          if (n.lo[a] + half >= m_dims[a] - 1) c = lower, fixed = 1;
        }
      if (!fixed) break;
    }
    const unsigned before = std::popcount(unsigned(n.childMask) & ((1u << c) - 1u));
    idx = std::size_t(n.firstChild) + before;
  }
  return idx;
}

std::size_t Octree::insertVertex(const std::array<std::uint32_t, 3>& p) {
  std::size_t splits = 0;
  while (!isKept(p[0], p[1], p[2])) {
    const std::size_t leaf = leafContaining(p);
    if (!split(leaf)) break; // size 1: every point of it is a corner already
    ++splits;
  }
  return splits;
}

std::vector<std::size_t> Octree::leaves() const {
  std::vector<std::size_t> out;
  out.reserve(m_leafCount);
  for (std::size_t i = 0; i < m_nodes.size(); ++i)
    if (m_nodes[i].isLeaf() && insideDomain(m_nodes[i])) out.push_back(i);
  return out;
}

} // namespace splinewave::mesh
