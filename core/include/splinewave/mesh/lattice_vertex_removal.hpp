// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Guaranteed vertex removal on a lattice triangulation in flat arrays (the fast counterpart of
/// guaranteed_simplification.hpp, for triangles whose corners are lattice samples, e.g. greedy
/// insertion's): each vertex in turn is taken out and its hole re-triangulated — by Delaunay ear
/// clipping, else by a fan from one of the hole's corners — and the removal is kept only if
/// every sample inside the hole stays within ε of the new triangles. The border stays the grid's
/// rectangle (a border vertex goes only when its two border neighbours are on its side; the four
/// corners stay), every triangle stays counter-clockwise, and the max vertical error over the
/// lattice stays ≤ ε when it was before.
#include "splinewave/mesh/lattice_values.hpp"
#include "splinewave/mesh/quadtree_triangulation.hpp"

#include <cstdint>
#include <vector>

namespace splinewave::mesh {

/// Removes vertices of \p triangles (over linear sample indices of \p heights, 1 component, a
/// crack-free counter-clockwise triangulation of the grid's rectangle, cell ignored) while every
/// sample stays within \p epsilon (≥ 0) of the triangle covering it; \p passes sweeps over the
/// vertices in increasing sample index (stops early when a sweep removes nothing). Rewrites
/// \p triangles (cell = −1); returns the number of vertices removed. \p twins (optional, e.g.
/// GreedyTriangulation::twins) gives each half-edge's opposite, 3 per triangle (half-edge 3t + k
/// runs from v[k] to v[k + 1]), −1 on the border; it is consumed (left empty); without it they
/// are found here. \p seamColumn ≥ 0: no triangle crosses that column (tiles meshed apart,
/// greedyInsertion's split); the two sides are then swept on their own — on two threads unless
/// \p threads is 1 (0: when a core is idle) — and the vertices on or next to the seam after them (the first sweep; later
/// ones run in one piece). Deterministic: the same result for any thread count.
/// Throws InvalidArgument for ε < 0, heights of the wrong size, a grid side above 2^20 or twins
/// of the wrong size.
std::size_t removeLatticeVertices(std::vector<LatticeTriangle>& triangles, const LatticeValues& heights, double epsilon,
                                  int passes = 1, std::vector<std::int32_t>* twins = nullptr,
                                  std::int32_t seamColumn = -1, unsigned threads = 0);

/// A closed window of the lattice: columns x0 … x1, rows y0 … y1.
struct LatticeWindow {
  std::int32_t x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

/// One removal sweep over a triangulation of \p window (its corners lie in it; e.g. one tile of
/// greedyInsertion) with its \p twins (3 per triangle, −1 on the border; required): every vertex
/// in increasing sample order except those on a side of the window that lies inside the grid (a
/// side shared with a neighbouring window, whose vertices must stay for the windows to meet).
/// Rewrites \p triangles (compacted, cell = −1) and \p twins to match; returns the number of
/// vertices removed. The time and memory grow with the window, not the grid. Throws
/// InvalidArgument as removeLatticeVertices does, for an empty window or one outside the grid,
/// a corner outside the window, or a \p keep of the wrong size. \p keep (optional, per sample of
/// the grid): 1 = the vertex stays (e.g. a constraint's, latticeNearPolylines).
std::size_t removeLatticeVerticesInWindow(std::vector<LatticeTriangle>& triangles, std::vector<std::int32_t>& twins,
                                          const LatticeValues& heights, double epsilon, const LatticeWindow& window,
                                          const std::vector<std::uint8_t>* keep = nullptr);

/// One removal sweep like removeLatticeVerticesInWindow over the whole grid, trying only the
/// vertices on the given \p columns or \p rows (e.g. the shared window sides, after each window
/// was swept on its own). Throws InvalidArgument also for a column or row outside the grid.
std::size_t removeLatticeVerticesOnLines(std::vector<LatticeTriangle>& triangles, std::vector<std::int32_t>& twins,
                                         const LatticeValues& heights, double epsilon,
                                         const std::vector<std::int32_t>& columns, const std::vector<std::int32_t>& rows,
                                         const std::vector<std::uint8_t>* keep = nullptr);

} // namespace splinewave::mesh
