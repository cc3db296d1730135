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
        markCorners(n);
      }
  m_leafCount = m_nodes.size();
  // Split the border cells whose midpoint is not inside the domain.
  for (std::size_t i = 0, roots = m_nodes.size(); i < roots; ++i)
    if (!wellPlaced(m_nodes[i])) split(i);
}

bool Octree::wellPlaced(const OctreeNode& n) const {
  const std::size_t h = cellSize(n);
  for (std::size_t a = 0; a < 3; ++a)
    if (n.lo[a] + h > m_dims[a] - 1 && n.lo[a] + h / 2 >= m_dims[a] - 1) return false;
  return true;
}

void Octree::markCorners(const OctreeNode& n) {
  const auto hi = upper(n);
  for (int c = 0; c < 8; ++c) {
    std::uint8_t& k = m_kept[sampleIndex(c & 1 ? hi[0] : n.lo[0], c & 2 ? hi[1] : n.lo[1], c & 4 ? hi[2] : n.lo[2])];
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
  m_leafCount += std::size_t(std::popcount(mask));
  --m_leafCount;
  const std::size_t end = m_nodes.size();
  for (std::size_t i = std::size_t(first); i < end; ++i) markCorners(m_nodes[i]);
  for (std::size_t i = std::size_t(first); i < end; ++i)
    if (!wellPlaced(m_nodes[i])) split(i); // its midpoint is on or past the border: recursion ≤ M deep
  return true;
}

bool Octree::split(std::size_t index, std::vector<std::size_t>& newLeaves) {
  const std::size_t before = m_nodes.size();
  if (!split(index)) return false;
  for (std::size_t i = before; i < m_nodes.size(); ++i)
    if (m_nodes[i].isLeaf()) newLeaves.push_back(i);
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
    // Upper half along axis a when p is at or past the midpoint and that half is inside the
    // domain (at the border x_a = N_a − 1 the upper half may be absent).
    unsigned c = 0;
    for (std::size_t a = 0; a < 3; ++a)
      if (p[a] >= n.lo[a] + half && n.lo[a] + half < m_dims[a] - 1) c |= 1u << a;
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
    if (m_nodes[i].isLeaf()) out.push_back(i);
  return out;
}

} // namespace splinewave::mesh
