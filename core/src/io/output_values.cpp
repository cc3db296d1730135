// SPDX-License-Identifier: AGPL-3.0-or-later
// Grid checks and no-data substitution shared by the writers (see output_values.hpp).
#include "splinewave/io/output_values.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/sample_codec.hpp"

#include <cmath>
#include <limits>

namespace splinewave::io {

void checkGridForWriting(const grid::Grid& g, const std::string& path) {
  checkShapeForWriting(g, path);
  if (g.values.size() != g.size())
    throw FileError(path, "cannot write an inconsistent grid: " + std::to_string(g.values.size()) +
                              " values for " + std::to_string(g.size()) + " samples");
}

void checkShapeForWriting(const grid::Grid& g, const std::string& path) {
  std::vector<std::uint64_t> dims(g.dims.begin(), g.dims.end());
  if (!grid::checkedSampleCount(dims))
    throw FileError(path, "cannot write a grid with no axes, a zero dimension or more than 2^34 samples");
  if (!g.noData.empty() && g.noData.size() != g.size())
    throw FileError(path, "cannot write an inconsistent grid: no-data mask of " +
                              std::to_string(g.noData.size()) + " flags for " +
                              std::to_string(g.size()) + " samples");
  if (!g.spacing.empty() && g.spacing.size() != g.rank())
    throw FileError(path, "cannot write an inconsistent grid: spacing has " +
                              std::to_string(g.spacing.size()) + " entries for " +
                              std::to_string(g.rank()) + " axes");
  if (!g.origin.empty() && g.origin.size() != g.rank())
    throw FileError(path, "cannot write an inconsistent grid: origin has " +
                              std::to_string(g.origin.size()) + " entries for " +
                              std::to_string(g.rank()) + " axes");
}

double noDataSentinel(const grid::Grid& g, grid::ValueType type, bool allowNan) {
  if (g.noDataValue) {
    const double v = *g.noDataValue;
    if (std::isnan(v)) {
      if (isFloatType(type)) return v;
    } else if (storableValue(v, type) == v) {
      return v;
    }
  }
  if (allowNan && isFloatType(type)) return std::numeric_limits<double>::quiet_NaN();
  return lowestValue(type);
}

void SampleCounter::add(std::size_t count) {
  if (count > total - done)
    throw FileError(path, "more samples than the grid's " + std::to_string(total) + " were written");
  done += count;
}

void SampleCounter::checkComplete() const {
  if (done != total)
    throw FileError(path, "only " + std::to_string(done) + " of the grid's " + std::to_string(total) +
                              " samples were written");
}

std::vector<double> valuesWithSentinel(const grid::Grid& g, double sentinel) {
  std::vector<double> out(g.values);
  if (!g.noData.empty())
    for (std::size_t i = 0; i < out.size(); ++i)
      if (g.noData[i]) out[i] = sentinel;
  return out;
}

} // namespace splinewave::io
