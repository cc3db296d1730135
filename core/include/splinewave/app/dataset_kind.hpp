// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// What a grid is, decided in one place for the command line and the studio: a curve (one long
/// axis), a parametric curve (dims {n, 2|3}, components), terrain (2-D), a parametric surface
/// (dims {nu, nv, 3}, components x, y, z), a volume (3-D), or none of these.
#include "splinewave/grid/grid.hpp"

#include <cstddef>
#include <string_view>
#include <vector>

namespace splinewave::app {

enum class DatasetKind { Curve, ParametricCurve, Terrain, ParametricSurface, Volume, Unsupported };

/// The kind of \p g. Trailing axes of size 1 do not count (a 2-D image stored as n × m × 1 is
/// terrain).
DatasetKind classify(const grid::Grid& g);
/// classify() of a grid's shape (dims and components) alone, whether it holds its values or not
/// (a stream's gridShape()).
DatasetKind classifyShape(const grid::Grid& g);

/// Axes up to the last one longer than 1 (dims {n, m, 1} → 2).
std::size_t displayRank(const std::vector<std::size_t>& dims);

/// "curve", "parametric curve", "terrain", "parametric surface", "volume", "unsupported".
std::string_view kindName(DatasetKind kind);

} // namespace splinewave::app
