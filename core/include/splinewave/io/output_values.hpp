// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// What every writer does before encoding: check that a grid is self-consistent and produce the
/// values to store, with no-data cells replaced by the no-data sentinel.
#include "splinewave/grid/grid.hpp"
#include "splinewave/io/grid_writer.hpp"

#include <memory>

#include <string>
#include <vector>

namespace splinewave::io {

/// Throws FileError(\p path, ...) unless g.dims is non-empty with no zero, g.values.size() ==
/// g.size(), g.noData is empty or of that size, and spacing/origin are empty or of size rank().
void checkGridForWriting(const grid::Grid& g, const std::string& path);
/// checkGridForWriting() without the values (a GridWriter's shape).
void checkShapeForWriting(const grid::Grid& g, const std::string& path);

/// A streaming writer W(shape, mask, path) for \p shape, checked (checkShapeForWriting against
/// \p checkedPath, the name errors give) and with the no-data mask moved into the writer.
template <class W>
std::unique_ptr<GridWriter> makeStreamingWriter(grid::Grid shape, const std::string& path, const std::string& checkedPath) {
  checkShapeForWriting(shape, checkedPath);
  std::vector<std::uint8_t> noData = std::move(shape.noData);
  shape.noData.clear();
  return std::make_unique<W>(shape, std::move(noData), path);
}

/// A streaming writer's count of the samples received against the grid's size.
struct SampleCounter {
  std::string path;
  std::size_t total = 0, done = 0;
  /// Throws FileError(path) when \p count more samples exceed total.
  void add(std::size_t count);
  /// Throws FileError(path) unless done == total.
  void checkComplete() const;
};

/// The sentinel a writer stores for no-data cells of \p g as \p type: g.noDataValue when set
/// (and representable after rounding/clamping), else NaN for float types when \p allowNan, else
/// lowestValue(type).
double noDataSentinel(const grid::Grid& g, grid::ValueType type, bool allowNan);

/// g.values with every no-data cell set to \p sentinel (size g.size()).
std::vector<double> valuesWithSentinel(const grid::Grid& g, double sentinel);

} // namespace splinewave::io
