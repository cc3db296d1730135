// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// What every writer does before encoding: check that a grid is self-consistent and produce the
/// values to store, with no-data cells replaced by the no-data sentinel.
#include "splinewave/grid/grid.hpp"

#include <string>
#include <vector>

namespace splinewave::io {

/// Throws FileError(\p path, ...) unless g.dims is non-empty with no zero, g.values.size() ==
/// g.size(), g.noData is empty or of that size, and spacing/origin are empty or of size rank().
void checkGridForWriting(const grid::Grid& g, const std::string& path);

/// The sentinel a writer stores for no-data cells of \p g as \p type: g.noDataValue when set
/// (and representable after rounding/clamping), else NaN for float types when \p allowNan, else
/// lowestValue(type).
double noDataSentinel(const grid::Grid& g, grid::ValueType type, bool allowNan);

/// g.values with every no-data cell set to \p sentinel (size g.size()).
std::vector<double> valuesWithSentinel(const grid::Grid& g, double sentinel);

} // namespace splinewave::io
