// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// 1-D point insertion for curves (paper §4.1, Figs. 12 and 14): the recursive, tree-structured
/// refinement in the spirit of Douglas–Peucker. A segment P_first P_last is compared with all
/// samples between its ends; the sample farthest from it is labelled important when its distance
/// exceeds ε, and the segment splits there into two children, each treated the same way. For
/// non-parametric data (a 1-D grid f(i)) the distance is the y-distance |f(i) − linear
/// interpolant| (Fig. 12a); for parametric curves (points in 2-D or 3-D) the Euclidean distance to
/// the chord (the segment). Every sample ends up within ε of its segment: a guarantee.
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/tri_mesh.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace splinewave::mesh {

/// One node of the segment tree (Fig. 14): samples first … last; children −1 for a leaf.
struct CurveSegment {
  std::size_t first = 0, last = 0;
  std::size_t split = 0;          ///< the inserted sample (leaves: 0)
  std::ptrdiff_t left = -1, right = -1;
};

struct CurveInsertion {
  std::vector<std::size_t> kept;     ///< kept sample indices, ascending (first and last always)
  Polyline3 polyline;                ///< the kept samples: (i, f(i), 0) non-parametric, (x, y, 0) or (x, y, z) parametric
  std::vector<CurveSegment> tree;    ///< node 0 is the root segment
  double maxError = 0.0;             ///< largest distance of any sample to its final segment
};

/// Non-parametric: \p values f(0 … n − 1), n ≥ 2, y-distance. Throws InvalidArgument for n < 2,
/// ε < 0 or NaN.
CurveInsertion insertCurvePoints(std::span<const double> values, double epsilon);

/// Parametric: \p n points of dimension \p dim (2 or 3), stored component-major as in a grid with
/// dims {n, dim}: coordinate c of point i is coords[i + n · c]. Distance to the chord. Throws
/// InvalidArgument for n < 2, dim not 2 or 3, a size mismatch, ε < 0.
CurveInsertion insertParametricCurvePoints(std::span<const double> coords, std::size_t n, std::size_t dim, double epsilon);

/// From a grid: dims {n} → non-parametric; dims {n, 2} or {n, 3} (a curve whose last axis stacks
/// the components, e.g. "components": ["x", "y"]) → parametric. Throws InvalidArgument otherwise.
CurveInsertion insertCurvePoints(const grid::Grid& grid, double epsilon);

} // namespace splinewave::mesh
