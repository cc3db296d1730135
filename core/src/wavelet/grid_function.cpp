// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §2.1 / eqs. (10)–(12): the B-spline MR function of a grid, losslessly (no oracle, no
// quantisation) — the samples are filled where no-data, interpolated and decomposed.
#include "splinewave/wavelet/grid_function.hpp"

#include "splinewave/error.hpp"
#include "splinewave/grid/fill_no_data.hpp"

#include <cmath>

namespace splinewave::wavelet {

GridFunction::GridFunction(const grid::Grid& input, int order, int levels) {
  grid::Grid work = input;
  for (std::size_t i = 0; i < work.values.size(); ++i)
    if (!std::isfinite(work.values[i])) {
      if (work.noData.empty()) work.noData.assign(work.values.size(), 0);
      work.noData[i] = 1;
    }
  if (work.size() == 0 || work.noDataCount() == work.size())
    throw InvalidArgument("grid function: every sample is no-data");
  if (work.hasNoData()) grid::fillNoData(work);
  m_plan = planTransform(work.dims, order, levels);
  grid::NdArray samples(work.dims);
  samples.data = std::move(work.values);
  m_pyramid = forwardTransform(samples, m_plan);
}

BSplineField GridFunction::field(int level) const {
  if (level < 0 || level > finestLevel())
    throw InvalidArgument("grid function: level " + std::to_string(level) + " outside 0…" +
                          std::to_string(finestLevel()));
  return fieldAtLevel(m_pyramid, m_plan, level);
}

} // namespace splinewave::wavelet
