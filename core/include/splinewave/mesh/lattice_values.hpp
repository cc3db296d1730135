// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Values on the sample lattice of an N0 × N1 grid that point insertion (paper §4.2–4.3) works
/// on: one component for a height field, three (x, y, z) for a parametric surface. The layout is
/// grid::Grid's for dims {N0, N1} or {N0, N1, C}: value(c, x, y) = values[x + N0 · (y + N1 · c)].
/// In progressive mode only the lattice of the current step (every 2^(M − s)-th sample and the
/// grid's last row and column) holds meaningful values.
#include <cstddef>
#include <vector>

namespace splinewave::mesh {

struct LatticeValues {
  std::size_t n0 = 0, n1 = 0;
  std::size_t components = 1;
  std::vector<double> values; ///< components · n0 · n1

  double at(std::size_t c, std::size_t x, std::size_t y) const { return values[x + n0 * (y + n1 * c)]; }
  double& at(std::size_t c, std::size_t x, std::size_t y) { return values[x + n0 * (y + n1 * c)]; }
  /// Value of component \p c at linear sample index \p i = x + n0 · y.
  double atIndex(std::size_t c, std::size_t i) const { return values[i + n0 * n1 * c]; }
};

} // namespace splinewave::mesh
