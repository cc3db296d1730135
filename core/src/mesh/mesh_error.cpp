// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 4 "true max error": vertical error of a triangle mesh against every sample (the
// quantity the §4.2 insertion bounds by ε).
#include "splinewave/mesh/mesh_error.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace splinewave::mesh {

VerticalError verticalError(const TriMesh& mesh, std::span<const double> samples, std::size_t n0, std::size_t n1,
                            std::span<const std::uint8_t> skip) {
  if (samples.size() != n0 * n1) throw InvalidArgument("verticalError: samples must have n0 · n1 values");
  if (!skip.empty() && skip.size() != n0 * n1) throw InvalidArgument("verticalError: skip must be empty or n0 · n1");
  std::vector<double> err(n0 * n1, -1.0);
  const double eps = 1e-9;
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
    const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (area == 0) continue;
    const long xa = std::max(0L, long(std::ceil(std::min({x[0], x[1], x[2]}) - eps)));
    const long xb = std::min(long(n0) - 1, long(std::floor(std::max({x[0], x[1], x[2]}) + eps)));
    const long ya = std::max(0L, long(std::ceil(std::min({y[0], y[1], y[2]}) - eps)));
    const long yb = std::min(long(n1) - 1, long(std::floor(std::max({y[0], y[1], y[2]}) + eps)));
    for (long j = ya; j <= yb; ++j)
      for (long i = xa; i <= xb; ++i) {
        double w[3];
        for (int a = 0; a < 3; ++a) {
          const int b = (a + 1) % 3, c = (a + 2) % 3;
          w[a] = ((x[c] - x[b]) * (double(j) - y[b]) - (y[c] - y[b]) * (double(i) - x[b])) / area;
        }
        if (w[0] < -eps || w[1] < -eps || w[2] < -eps) continue;
        const std::size_t s = std::size_t(i) + n0 * std::size_t(j);
        const double e = std::abs(w[0] * z[0] + w[1] * z[1] + w[2] * z[2] - samples[s]);
        err[s] = std::max(err[s], e);
      }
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

} // namespace splinewave::mesh
