// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// NdArray: a dense N-D array of doubles, axis 0 varying fastest — the container for B-spline
/// coefficients and wavelet sub-bands (samples live in grid::Grid, which adds metadata).
#include <cstddef>
#include <functional>
#include <numeric>
#include <vector>

namespace splinewave::grid {

struct NdArray {
  std::vector<std::size_t> dims; ///< extent per axis, axis 0 fastest
  std::vector<double> data;      ///< product(dims) values

  NdArray() = default;
  explicit NdArray(std::vector<std::size_t> d, double value = 0.0)
      : dims(std::move(d)), data(count(dims), value) {}

  /// Product of \p d (0 for an empty vector).
  static std::size_t count(const std::vector<std::size_t>& d) {
    if (d.empty()) return 0;
    return std::accumulate(d.begin(), d.end(), std::size_t(1), std::multiplies<>());
  }
  std::size_t size() const { return data.size(); }
  std::size_t rank() const { return dims.size(); }
  /// Product of the extents of axes before \p axis (the stride of \p axis).
  std::size_t stride(std::size_t axis) const {
    std::size_t s = 1;
    for (std::size_t a = 0; a < axis; ++a) s *= dims[a];
    return s;
  }
};

} // namespace splinewave::grid
