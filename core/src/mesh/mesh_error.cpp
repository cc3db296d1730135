// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 4 "true max error": vertical error of a triangle mesh against every sample (the
// quantity the §4.2 insertion bounds by ε).
#include "splinewave/mesh/mesh_error.hpp"

#include "splinewave/error.hpp"
#include "triangle_raster.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace splinewave::mesh {

VerticalError verticalError(const TriMesh& mesh, std::span<const double> samples, std::size_t n0, std::size_t n1,
                            std::span<const std::uint8_t> skip) {
  if (samples.size() != n0 * n1) throw InvalidArgument("verticalError: samples must have n0 · n1 values");
  if (!skip.empty() && skip.size() != n0 * n1) throw InvalidArgument("verticalError: skip must be empty or n0 · n1");
  std::vector<double> err(n0 * n1, -1.0);
  for (const auto f : mesh.faces()) {
    double x[3], y[3], z[3];
    int k = 0;
    for (const auto v : mesh.fv_range(f)) {
      const auto& p = mesh.point(v);
      x[k] = p[0];
      y[k] = p[1];
      z[k] = p[2];
      ++k;
    }
    detail::forEachSampleIn(x, y, n0, n1, [&](std::size_t i, std::size_t j, double w0, double w1, double w2) {
      const std::size_t s = i + n0 * j;
      err[s] = std::max(err[s], std::abs(w0 * z[0] + w1 * z[1] + w2 * z[2] - samples[s]));
      return true;
    });
  }
  VerticalError out;
  double sum = 0.0;
  for (std::size_t s = 0; s < err.size(); ++s) {
    if (!skip.empty() && skip[s]) continue;
    if (err[s] < 0) {
      ++out.uncovered;
      continue;
    }
    ++out.covered;
    sum += err[s] * err[s];
    if (err[s] > out.maxError) {
      out.maxError = err[s];
      out.worstSample = s;
    }
  }
  out.rmsError = out.covered ? std::sqrt(sum / double(out.covered)) : 0.0;
  return out;
}

double maxVerticalError(const std::vector<LatticeTriangle>& triangles, std::span<const double> heights,
                        std::span<const double> samples, std::size_t n0, std::size_t n1,
                        std::span<const std::uint8_t> skip) {
  if (samples.size() != n0 * n1 || heights.size() != n0 * n1)
    throw InvalidArgument("maxVerticalError: samples and heights must have n0 · n1 values");
  if (!skip.empty() && skip.size() != n0 * n1) throw InvalidArgument("maxVerticalError: skip must be empty or n0 · n1");
  double worst = 0.0;
  for (const LatticeTriangle& t : triangles) {
    double x[3], y[3], z[3];
    for (std::size_t k = 0; k < 3; ++k) {
      const auto v = std::size_t(t.v[k]);
      if (t.v[k] < 0 || v >= n0 * n1)
        throw InvalidArgument("maxVerticalError: lattice vertex " + std::to_string(t.v[k]) + " outside the " +
                              std::to_string(n0) + " × " + std::to_string(n1) + " lattice");
      x[k] = double(v % n0);
      y[k] = double(v / n0);
      z[k] = heights[v];
    }
    detail::forEachSampleIn(x, y, n0, n1, [&](std::size_t i, std::size_t j, double w0, double w1, double w2) {
      const std::size_t s = i + n0 * j;
      if (skip.empty() || !skip[s]) worst = std::max(worst, std::abs(w0 * z[0] + w1 * z[1] + w2 * z[2] - samples[s]));
      return true;
    });
  }
  return worst;
}

} // namespace splinewave::mesh
