// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §4.2, Figs. 13–14: the quadtree of cells over the vertex lattice, clipped to grids of any
// size; the tree grows by splits and never shrinks.
#include "splinewave/mesh/quadtree.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <string>

namespace splinewave::mesh {

Quadtree::Quadtree(std::size_t n0, std::size_t n1, int levels) : m_n0(n0), m_n1(n1), m_levels(levels) {
  if (n0 < 2 || n1 < 2)
    throw InvalidArgument("Quadtree: dims must be at least 2 × 2 samples, got " + std::to_string(n0) + " × " +
                          std::to_string(n1));
  if (n0 > (std::size_t(1) << 30) || n1 > (std::size_t(1) << 30))
    throw InvalidArgument("Quadtree: dims must be below 2^30 samples per axis");
  if (levels < 0 || levels > 30) throw InvalidArgument("Quadtree: levels must be 0 … 30, got " + std::to_string(levels));
  m_kept.assign(n0 * n1, 0);
  const std::int64_t h = std::int64_t(1) << levels;
  const std::int64_t last0 = std::int64_t(n0) - 1, last1 = std::int64_t(n1) - 1;
  m_rootsX = std::int32_t((last0 + h - 1) / h);
  const std::int32_t rootsY = std::int32_t((last1 + h - 1) / h);
  m_cells.reserve(std::size_t(m_rootsX) * std::size_t(rootsY) * 4);
  for (std::int32_t b = 0; b < rootsY; ++b)
    for (std::int32_t a = 0; a < m_rootsX; ++a)
      m_roots.push_back(addCell(std::int32_t(a * h), std::int32_t(b * h), 0));
}

void Quadtree::reserveCells(std::size_t count) {
  if (count <= m_cells.capacity()) return;
  const std::size_t used = m_cells.size();
  m_cells.reserve(count);
  m_cells.resize(count); // touch every page now
  m_cells.resize(used);
}

void Quadtree::keep(std::int32_t x, std::int32_t y) {
  std::uint8_t& k = m_kept[std::size_t(x) + m_n0 * std::size_t(y)];
  if (k) return;
  k = 1;
  ++m_keptCount;
  if (x == 0 || y == 0 || std::size_t(x) == m_n0 - 1 || std::size_t(y) == m_n1 - 1) ++m_keptBorder;
}

std::int32_t Quadtree::addCell(std::int32_t x0, std::int32_t y0, int level) {
  QuadCell c;
  c.x0 = x0;
  c.y0 = y0;
  const std::int64_t h0 = std::int64_t(1) << (m_levels - level);
  c.x1 = std::int32_t(std::min<std::int64_t>(x0 + h0, std::int64_t(m_n0) - 1));
  c.y1 = std::int32_t(std::min<std::int64_t>(y0 + h0, std::int64_t(m_n1) - 1));
  // Store the cell at the deepest level whose nominal size still has a split line inside it.
  while (level < m_levels) {
    const std::int64_t half = (std::int64_t(1) << (m_levels - level)) / 2;
    if (c.x1 - c.x0 > half || c.y1 - c.y0 > half) break;
    ++level;
  }
  c.level = std::uint8_t(level);
  m_cells.push_back(c);
  ++m_leafCount;
  keep(c.x0, c.y0);
  keep(c.x1, c.y0);
  keep(c.x0, c.y1);
  keep(c.x1, c.y1);
  return std::int32_t(m_cells.size() - 1);
}

std::vector<std::int32_t> Quadtree::leaves() const {
  std::vector<std::int32_t> out;
  out.reserve(m_leafCount);
  for (std::size_t i = 0; i < m_cells.size(); ++i)
    if (m_cells[i].isLeaf()) out.push_back(std::int32_t(i));
  return out;
}

std::int32_t Quadtree::splitLine(std::int32_t c, int axis) const {
  const QuadCell& q = cell(c);
  const std::int32_t half = nominalSize(c) / 2;
  if (half == 0) return -1;
  const std::int32_t lo = axis == 0 ? q.x0 : q.y0, hi = axis == 0 ? q.x1 : q.y1;
  return lo + half < hi ? lo + half : -1;
}

bool Quadtree::canSplit(std::int32_t c) const {
  const QuadCell& q = cell(c);
  return q.isLeaf() && (q.x1 - q.x0 > 1 || q.y1 - q.y0 > 1);
}

std::size_t Quadtree::newVertexCount(std::int32_t c) const {
  std::size_t n = 0;
  forEachSplitVertex(c, [&](std::int32_t x, std::int32_t y) { n += m_kept[std::size_t(x) + m_n0 * std::size_t(y)] ? 0 : 1; });
  return n;
}

std::int32_t Quadtree::split(std::int32_t c) {
  const std::int32_t sx = splitX(c), sy = splitY(c);
  const int level = cell(c).level + 1;
  const QuadCell q = cell(c);
  const std::int32_t first = std::int32_t(m_cells.size());
  std::int32_t xs[2] = {q.x0, sx}, ys[2] = {q.y0, sy};
  const int nx = sx >= 0 ? 2 : 1, ny = sy >= 0 ? 2 : 1;
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) addCell(xs[a], ys[b], level);
  QuadCell& parent = m_cells[std::size_t(c)];
  parent.firstChild = first;
  parent.childCount = std::uint8_t(nx * ny);
  --m_leafCount;
  return first;
}

std::int32_t Quadtree::leafAt(std::int32_t x, std::int32_t y) const {
  const std::int32_t a = std::min<std::int32_t>(x >> m_levels, m_rootsX - 1);
  const std::int32_t rootsY = std::int32_t(m_roots.size()) / m_rootsX;
  const std::int32_t b = std::min<std::int32_t>(y >> m_levels, rootsY - 1);
  std::int32_t c = m_roots[std::size_t(a + m_rootsX * b)];
  while (!cell(c).isLeaf()) {
    const QuadCell& q = cell(c);
    const std::int32_t sx = splitX(c), sy = splitY(c);
    const int nx = sx >= 0 ? 2 : 1;
    const int ia = (sx >= 0 && x >= sx) ? 1 : 0;
    const int ib = (sy >= 0 && y >= sy) ? 1 : 0;
    c = q.firstChild + ia + nx * ib;
  }
  return c;
}

} // namespace splinewave::mesh
