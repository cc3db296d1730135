// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Internal: deviations of lattice values from the piecewise-linear approximations that 2-D point
// insertion builds (bilinear interpolant of a cell's corners, its two triangulations, any
// lattice triangle). Errors are weighted per component (weight = 1/ε_c), so "> 1" means
// "exceeds the threshold" and a multi-component field (a parametric surface) is the Boolean OR
// of its components (paper §4.3).
#include "splinewave/mesh/lattice_values.hpp"
#include "splinewave/mesh/quadtree.hpp"

#include <algorithm>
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

/// Calls f(x, y, e0, e1, e2, area) for every available sample (x, y) inside or on the lattice
/// triangle \p vtx (linear indices in an n0-wide grid): e_a / area are its barycentric weights
/// (exact integer edge functions, area signed like the triangle). Nothing for a degenerate one.
template <class F> inline void forEachSampleInTriangle(const std::int32_t vtx[3], std::size_t n0, std::int32_t stride, F&& f) {
  std::int64_t px[3], py[3];
  for (int a = 0; a < 3; ++a) {
    px[a] = vtx[a] % std::int64_t(n0);
    py[a] = vtx[a] / std::int64_t(n0);
  }
  const std::int64_t area = (px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]);
  if (area == 0) return;
  const std::int64_t sign = area > 0 ? 1 : -1;
  const std::int32_t xmin = std::int32_t(std::min({px[0], px[1], px[2]})), xmax = std::int32_t(std::max({px[0], px[1], px[2]}));
  const std::int32_t ymin = std::int32_t(std::min({py[0], py[1], py[2]})), ymax = std::int32_t(std::max({py[0], py[1], py[2]}));
  forAvailable(ymin, ymax, stride, [&](std::int32_t y) {
    forAvailable(xmin, xmax, stride, [&](std::int32_t x) {
      const std::int64_t e0 = (px[2] - px[1]) * (y - py[1]) - (py[2] - py[1]) * (x - px[1]);
      const std::int64_t e1 = (px[0] - px[2]) * (y - py[2]) - (py[0] - py[2]) * (x - px[2]);
      const std::int64_t e2 = (px[1] - px[0]) * (y - py[0]) - (py[1] - py[0]) * (x - px[0]);
      if (sign * e0 < 0 || sign * e1 < 0 || sign * e2 < 0) return;
      f(x, y, double(e0), double(e1), double(e2), double(area));
    });
  });
}

} // namespace splinewave::mesh::detail
