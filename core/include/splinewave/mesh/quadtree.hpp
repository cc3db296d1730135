// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The cell tree of 2-D point insertion (paper §4.2, Figs. 13–14): a quadtree over the vertex
/// lattice of an N0 × N1 sample grid. Roots are cells of 2^M × 2^M sample intervals tiling the
/// grid; a cell of level l has nominal size h = 2^(M − l) and covers [x0, x1] × [y0, y1] with
/// x1 = min(x0 + h, N0 − 1), y1 = min(y0 + h, N1 − 1): grids of any size (403 × 344, not
/// 2^m + 1) are handled by clipping cells to the grid. Splitting a cell at x0 + h/2, y0 + h/2
/// creates its 2–4 non-empty children. A cell whose clipped extent fits into half its nominal
/// size on both axes is stored at the deeper level directly (same extent), so every cell larger
/// than one sample interval has at least one split line. The tree grows and never shrinks.
/// The corners of every cell are the kept vertices (the paper's labels).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace splinewave::mesh {

/// One quadtree cell (sample-index coordinates, corners inclusive).
struct QuadCell {
  std::int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::int32_t firstChild = -1; ///< index of the first child in Quadtree::cells(); −1 for a leaf
  std::uint8_t childCount = 0;
  std::uint8_t level = 0; ///< nominal size 2^(M − level)
  bool isLeaf() const { return firstChild < 0; }
};

class Quadtree {
public:
  /// An empty tree (no cells) of a 0 × 0 grid.
  Quadtree() : m_n0(0), m_n1(0), m_levels(0) {}
  /// Roots of 2^\p levels sample intervals tiling an \p n0 × \p n1 grid (both ≥ 2, levels
  /// 0 … 30). Throws InvalidArgument naming the parameter otherwise.
  Quadtree(std::size_t n0, std::size_t n1, int levels);

  /// Reserves room for \p count cells and writes it once, so that growing to that many cells
  /// later neither reallocates nor faults in fresh pages (for refiners with a per-step time
  /// budget, called before the first step). No-op when the room is already there.
  void reserveCells(std::size_t count);

  std::size_t n0() const { return m_n0; }
  std::size_t n1() const { return m_n1; }
  /// M: roots are level 0, cells of one sample interval are level ≤ M.
  int levels() const { return m_levels; }

  const std::vector<QuadCell>& cells() const { return m_cells; }
  const QuadCell& cell(std::int32_t c) const { return m_cells[std::size_t(c)]; }
  /// Indices of the leaves, in creation order.
  std::vector<std::int32_t> leaves() const;
  std::size_t leafCount() const { return m_leafCount; }

  /// Nominal size of cell \p c, 2^(M − level).
  std::int32_t nominalSize(std::int32_t c) const { return std::int32_t(1) << (m_levels - cell(c).level); }
  /// x where the children of \p c meet, or −1 if \p c does not split along x; same for y.
  std::int32_t splitX(std::int32_t c) const { return splitLine(c, 0); }
  std::int32_t splitY(std::int32_t c) const { return splitLine(c, 1); }
  /// Calls f(x, y) for each vertex a split of \p c adds at the next level: the midpoints of its
  /// sides crossed by a split line and, when both lines exist, the centre.
  template <class F> void forEachSplitVertex(std::int32_t c, F&& f) const {
    const QuadCell& q = cell(c);
    const std::int32_t sx = splitX(c), sy = splitY(c);
    if (sx >= 0) {
      f(sx, q.y0);
      f(sx, q.y1);
    }
    if (sy >= 0) {
      f(q.x0, sy);
      f(q.x1, sy);
    }
    if (sx >= 0 && sy >= 0) f(sx, sy);
  }
  /// True for a leaf wider than one sample interval on some axis.
  bool canSplit(std::int32_t c) const;
  /// Number of kept vertices split(c) would add (0 … 5).
  std::size_t newVertexCount(std::int32_t c) const;
  /// Splits leaf \p c into its children (precondition canSplit(c)); returns the index of the
  /// first child (children are contiguous, cell(c).childCount of them).
  std::int32_t split(std::int32_t c);
  /// The leaf containing sample (x, y) (ties go to the cell with the larger corner index,
  /// except on the grid's upper border).
  std::int32_t leafAt(std::int32_t x, std::int32_t y) const;

  /// Kept-vertex labels per sample (n0 · n1, index x + n0 · y): 1 at every cell corner.
  const std::vector<std::uint8_t>& kept() const { return m_kept; }
  std::size_t keptCount() const { return m_keptCount; }
  /// Kept vertices on the grid border.
  std::size_t keptBorderCount() const { return m_keptBorder; }
  /// Triangles of any crack-free triangulation of the leaves using exactly the kept vertices
  /// (Euler: 2V − B − 2).
  std::size_t triangleCount() const { return 2 * m_keptCount - m_keptBorder - 2; }

private:
  std::int32_t splitLine(std::int32_t c, int axis) const;
  std::int32_t addCell(std::int32_t x0, std::int32_t y0, int level);
  void keep(std::int32_t x, std::int32_t y);

  std::size_t m_n0, m_n1;
  int m_levels;
  std::vector<QuadCell> m_cells;
  std::vector<std::int32_t> m_roots; ///< row-major root grid (rootsX × rootsY)
  std::int32_t m_rootsX = 0;
  std::vector<std::uint8_t> m_kept;
  std::size_t m_keptCount = 0, m_keptBorder = 0, m_leafCount = 0;
};

} // namespace splinewave::mesh
