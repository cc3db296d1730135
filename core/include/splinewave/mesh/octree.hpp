// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The octree of paper §4.2 (Fig. 14 in 3-D): cubic cells over the vertex lattice of a 3-D
/// sample grid, in integer sample-index coordinates. Level l cells have size 2^(M−l) samples;
/// the level-0 cells (size 2^M) tile [0, n_0 · 2^M]³ as in the transform's level-0 lattice.
/// Arbitrary sizes: a cell is part of the domain when its lower corner lies below N_a − 1 on
/// every axis; a cell that straddles the upper border x_a = N_a − 1 is clipped there (its box
/// is [lo, min(lo + h, N − 1)], so boxes tile the domain exactly and every corner is a sample).
/// A straddling cell is kept *well placed* — its midpoint lo_a + h/2 strictly inside the
/// domain — by splitting it at once otherwise (its lower half then has the same clipped
/// extent), so that the midpoints of every leaf are distinct samples strictly inside its box.
/// The tree only grows: cells split into their (up to 8) children, never merge. A sample is
/// *kept* when it is a (clipped) corner of some cell of the tree.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace splinewave::mesh {

/// One cell. Children are stored contiguously from firstChild in increasing child-bit order
/// (bit a of the child number set = upper half along axis a), only those inside the domain.
struct OctreeNode {
  std::array<std::uint32_t, 3> lo{};  ///< lower corner (sample-index coordinates)
  std::uint8_t level = 0;             ///< 0 = root; size = rootSize >> level
  std::uint8_t childMask = 0;         ///< bit c set: child c exists
  std::int32_t firstChild = -1;       ///< −1 for a leaf
  bool isLeaf() const { return firstChild < 0; }
};

class Octree {
public:
  Octree() = default;
  /// The level-0 cells of a grid of \p dims samples (each ≥ 2) with root size 2^\p levels,
  /// split where they straddle the border. Throws InvalidArgument for dims < 2 or levels
  /// outside 0…20.
  Octree(std::array<std::size_t, 3> dims, int levels);

  const std::array<std::size_t, 3>& dims() const { return m_dims; }
  /// M: the finest level (cells of size 1).
  int levels() const { return m_levels; }
  std::uint32_t rootSize() const { return std::uint32_t(1) << m_levels; }
  /// Lattice size h of a cell (its box may be clipped at the border, see upper()).
  std::uint32_t cellSize(const OctreeNode& n) const { return rootSize() >> n.level; }
  /// min(x, N_a − 1): a lattice coordinate clipped to the domain.
  std::uint32_t clip(std::size_t axis, std::uint64_t x) const {
    return std::uint32_t(std::min<std::uint64_t>(x, m_dims[axis] - 1));
  }
  /// Upper corner of the cell's (clipped) box.
  std::array<std::uint32_t, 3> upper(const OctreeNode& n) const {
    const std::uint64_t h = cellSize(n);
    return {clip(0, n.lo[0] + h), clip(1, n.lo[1] + h), clip(2, n.lo[2] + h)};
  }

  const std::vector<OctreeNode>& nodes() const { return m_nodes; }
  const OctreeNode& node(std::size_t i) const { return m_nodes[i]; }
  std::size_t leafCount() const { return m_leafCount; }
  /// Number of kept vertices (distinct corners of all cells inside the domain).
  std::size_t keptCount() const { return m_keptCount; }

  /// Linear sample index of (x, y, z), x fastest.
  std::size_t sampleIndex(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
    return x + m_dims[0] * (y + m_dims[1] * std::size_t(z));
  }
  /// True when sample (x, y, z) is a corner of some cell.
  bool isKept(std::uint32_t x, std::uint32_t y, std::uint32_t z) const { return m_kept[sampleIndex(x, y, z)] != 0; }
  /// One byte per sample (x fastest): 1 where kept.
  const std::vector<std::uint8_t>& keptMask() const { return m_kept; }

  /// Splits leaf \p index into its children inside the domain (no-op returning false for a
  /// cell of size 1 or a non-leaf), and any child that is not well placed at once. New corners
  /// become kept. Invalidates node references.
  bool split(std::size_t index);
  /// split(), appending the indices of the new leaves (the children, or the descendants of a
  /// child that had to be split at once) to \p newLeaves.
  bool split(std::size_t index, std::vector<std::size_t>& newLeaves);

  /// The leaf whose box contains sample point \p p (each coordinate in [0, N_a − 1]); on a
  /// shared face the upper cell (half-open boxes), on the upper border the last cell.
  std::size_t leafContaining(const std::array<std::uint32_t, 3>& p) const;

  /// Splits the leaves containing \p p until \p p is a corner of a leaf (kept). Returns the
  /// number of splits.
  std::size_t insertVertex(const std::array<std::uint32_t, 3>& p);

  /// Indices of all leaves, in node order.
  std::vector<std::size_t> leaves() const;

private:
  void markCorners(const OctreeNode& n);
  bool wellPlaced(const OctreeNode& n) const; ///< inside, or straddling with lo + h/2 < N − 1

  std::array<std::size_t, 3> m_dims{};
  int m_levels = 0;
  std::array<std::size_t, 3> m_roots{}; ///< level-0 cells per axis
  std::vector<OctreeNode> m_nodes;      ///< roots first, x fastest
  std::vector<std::uint8_t> m_kept;
  std::size_t m_leafCount = 0, m_keptCount = 0;
};

} // namespace splinewave::mesh
