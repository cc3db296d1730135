// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The multiresolution B-spline function of a grid's samples, without compression: samples
/// (no-data filled smoothly first) → interpolating finest-level spline → pyramid, and the
/// continuous function of any level in data units. The lossless counterpart of what
/// stream::StreamDecoder::field() gives for a .swv stream — used where a mesh or an isosurface
/// is built straight from a raster or volume.
#include "splinewave/grid/grid.hpp"
#include "splinewave/wavelet/bspline_field.hpp"
#include "splinewave/wavelet/pyramid.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

namespace splinewave::wavelet {

class GridFunction {
public:
  /// Transforms \p grid (every axis ≥ 2 samples; rank 1–3 or more) with order k = \p order and
  /// M = \p levels (−1: defaultLevels). Throws InvalidArgument as planTransform does, or when
  /// every sample is no-data.
  explicit GridFunction(const grid::Grid& grid, int order = 4, int levels = -1);

  const TransformPlan& plan() const { return m_plan; }
  /// M: levels run 0 (coarsest) … M (finest, interpolating the samples).
  int finestLevel() const { return m_plan.layout.levels; }
  /// The function of level \p level (0 … M) in data units, sample-index coordinates.
  BSplineField field(int level) const;
  /// field(finestLevel()).
  BSplineField finest() const { return field(finestLevel()); }

private:
  TransformPlan m_plan;
  Pyramid m_pyramid;
};

} // namespace splinewave::wavelet
