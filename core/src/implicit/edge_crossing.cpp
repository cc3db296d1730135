// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.1/§5.2: the intersection of the implicit curve or surface f = τ (eqs. 11, 12) with an
// edge, "calculated using a binary search along the edge" — here a bisection bracket accelerated
// by Newton steps on the B-spline's directional derivative.
#include "splinewave/implicit/edge_crossing.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/bracketed_root.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::implicit {

double linearCrossing(double f0, double f1, double tau) {
  if (f0 == f1) return 0.5;
  return std::clamp((tau - f0) / (f1 - f0), 0.0, 1.0);
}

double bsplineCrossing(const wavelet::BSplineField& field, std::span<const double> p0,
                       std::span<const double> p1, bool interior0, double tau) {
  const std::size_t rank = field.rank();
  constexpr std::size_t kMaxRank = 8;
  if (rank == 0 || rank > kMaxRank || p0.size() != rank || p1.size() != rank)
    throw InvalidArgument("p0, p1: expected points of the field's rank");
  const double sign = interior0 ? 1.0 : -1.0; // h = sign (f − τ): h(0) > 0 ≥ h(1)
  double dir[kMaxRank], x[kMaxRank], grad[kMaxRank];
  for (std::size_t a = 0; a < rank; ++a) dir[a] = p1[a] - p0[a];
  auto eval = [&](double t, double& dh) {
    for (std::size_t a = 0; a < rank; ++a) x[a] = p0[a] + t * dir[a];
    const double f = field.valueAndGradient({x, rank}, {grad, rank});
    double d = 0.0;
    for (std::size_t a = 0; a < rank; ++a) d += grad[a] * dir[a];
    dh = sign * d;
    return sign * (f - tau);
  };
  return bracketedRoot(eval);
}

} // namespace splinewave::implicit
