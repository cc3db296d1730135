// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// The input of the geometry commands (mesh, iso, region): a .swv stream (decoded progressively)
// or any grid the readers know (transformed losslessly), as a sequence of continuous B-spline
// functions, one per progressive step (level), plus the samples errors are measured against.
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/wavelet/bspline_field.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <functional>
#include <string>
#include <vector>

namespace splinewave::cli {

struct FieldSource {
  std::string path;
  bool fromStream = false;
  /// Reference samples with the input's metadata (world transform, no-data): the grid itself,
  /// or for a stream the decode of the channels used.
  grid::Grid samples;
  /// Progressive steps available (M + 1 levels); steps used (≤ available, from --channels).
  std::size_t stepsAvailable = 0, stepsUsed = 0;
  /// The function after step s = 0 … stepsUsed − 1, in data units.
  std::function<wavelet::BSplineField(std::size_t step)> fieldAt;
  /// The transform plan (levels, padded sizes) of the function.
  wavelet::TransformPlan plan;
  /// Constraint polylines carried by the stream (empty for a grid).
  std::vector<constraint::Polyline> constraints;
};

/// Opens \p path (.swv or a grid); \p channels = 0 uses every step. Throws FileError /
/// InvalidArgument naming the file or the option.
FieldSource openFieldSource(const std::string& path, std::size_t channels);

} // namespace splinewave::cli
