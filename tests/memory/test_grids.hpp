// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// The grids splinewave_memory_tests measures: generated, smooth with some texture, compressing
// like the sample data do (a few bits a sample).
#include "splinewave/grid/grid.hpp"

#include <cmath>

namespace splinewave::testing {

/// An int16 volume of nx × ny × nz voxels (by default 150 × 140 × 130 = 2.73 M).
inline grid::Grid testVolume(std::size_t nx = 150, std::size_t ny = 140, std::size_t nz = 130) {
  grid::Grid g = grid::Grid::filled({nx, ny, nz});
  g.sourceType = grid::ValueType::Int16;
  for (std::size_t z = 0, i = 0; z < g.dims[2]; ++z)
    for (std::size_t y = 0; y < g.dims[1]; ++y)
      for (std::size_t x = 0; x < g.dims[0]; ++x, ++i) {
        const double r = std::hypot(double(x) - 0.5 * double(nx), double(y) - 0.5 * double(ny), double(z) - 0.46 * double(nz));
        g.values[i] = std::round(800.0 * std::exp(-r * r / 2500.0) + 40.0 * std::sin(0.3 * double(x)) * std::cos(0.2 * double(y + z)));
      }
  return g;
}
inline constexpr std::size_t kVolumeSamples = 150 * 140 * 130;

/// An int16 terrain of nx × ny samples (heights in metres, like the sample DEM).
inline grid::Grid testTerrain(std::size_t nx, std::size_t ny) {
  grid::Grid g = grid::Grid::filled({nx, ny});
  g.sourceType = grid::ValueType::Int16;
  for (std::size_t y = 0, i = 0; y < g.dims[1]; ++y)
    for (std::size_t x = 0; x < g.dims[0]; ++x, ++i)
      g.values[i] = std::round(300.0 + 120.0 * std::sin(0.004 * double(x)) * std::cos(0.003 * double(y)) +
                               15.0 * std::sin(0.05 * double(x + 2 * y)));
  return g;
}

} // namespace splinewave::testing
