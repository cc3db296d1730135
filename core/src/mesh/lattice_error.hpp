// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Internal: deviations of lattice values from the piecewise-linear approximations that 2-D point
// insertion builds (bilinear interpolant of a cell's corners, its two triangulations, any
// lattice triangle). Errors are weighted per component (weight = 1/ε_c), so "> 1" means
// "exceeds the threshold" and a multi-component field (a parametric surface) is the Boolean OR
// of its components (paper §4.3).
#include "splinewave/mesh/lattice_values.hpp"
#include "splinewave/mesh/quadtree.hpp"

#include <cstdint>
#include <vector>

namespace splinewave::mesh::detail {

struct ErrorModel {
  const LatticeValues* values = nullptr;
  std::vector<double> weight; ///< per component
  std::int32_t stride = 1;    ///< available samples: multiples of stride, plus the last row/column
};

/// Paper §4.2: weighted max deviation of the vertices a split of \p c adds (edge midpoints and
/// centre of the next level) from the bilinear interpolant of its corners.
double nextLevelError(const Quadtree& tree, std::int32_t c, const ErrorModel& model);

/// Weighted max deviation of every available sample of the closed cell \p c from the better of
/// the cell's two 2-triangle triangulations; \p mainDiagonal (if given) receives whether the
/// diagonal (x0, y0)–(x1, y1) is the better one.
double cellSampleError(const Quadtree& tree, std::int32_t c, const ErrorModel& model, bool* mainDiagonal = nullptr);

/// Weighted max deviation of the available samples inside the lattice triangle with vertices at
/// linear sample indices \p v (any orientation) from its linear interpolant.
double triangleError(const std::int32_t v[3], const ErrorModel& model);

/// Calls f(x) for the available coordinates of [a, b] (a on the lattice or b, b = a allowed).
template <class F> inline void forAvailable(std::int32_t a, std::int32_t b, std::int32_t stride, F&& f) {
  std::int32_t x = a;
  for (; x < b; x += stride) f(x);
  f(b);
}

} // namespace splinewave::mesh::detail
