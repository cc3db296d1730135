// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 14 (paper §5.2's interior volumes, exact to the spline): the height of the level set
// above a cut triangle, by Newton steps along the normal, integrated with the edge-midpoint rule.
#include "splinewave/implicit/cut_surface_volume.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::implicit {

double levelSetHeightIntegral(const wavelet::BSplineField& field, double tau, const std::array<double, 3>& a,
                              const std::array<double, 3>& b, const std::array<double, 3>& c,
                              const std::array<double, 3>& towardExterior) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0)) return 0.0;
  const double sign = (n[0] * towardExterior[0] + n[1] * towardExterior[1] + n[2] * towardExterior[2]) < 0 ? -1.0 : 1.0;
  for (double& x : n) x *= sign / len;
  const double area = 0.5 * len;
  auto d2 = [](const std::array<double, 3>& p, const std::array<double, 3>& q) {
    return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
  };
  const double limit = std::sqrt(std::max({d2(a, b), d2(b, c), d2(c, a)}));
  auto height = [&](const std::array<double, 3>& p, const std::array<double, 3>& q) {
    const double m[3] = {0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])};
    double delta = 0.0, g[3], x[3];
    for (int it = 0; it < 4; ++it) {
      for (int k = 0; k < 3; ++k) x[k] = m[k] + delta * n[k];
      const double f = field.valueAndGradient(x, g) - tau;
      const double slope = g[0] * n[0] + g[1] * n[1] + g[2] * n[2]; // < 0 toward the exterior
      if (!(slope < 0)) break;
      const double step = -f / slope;
      delta = std::clamp(delta + step, -limit, limit);
      if (std::abs(step) < 1e-12 * (1.0 + limit)) break;
    }
    return delta;
  };
  return area * (height(a, b) + height(b, c) + height(c, a)) / 3.0;
}

} // namespace splinewave::implicit
