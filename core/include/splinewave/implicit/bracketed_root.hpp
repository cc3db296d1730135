// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The bracketed root search behind every B-spline crossing (paper §5.1 "binary search along the
/// edge"): bisection that accepts Newton steps while they stay inside the bracket.
#include "splinewave/implicit/method.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::implicit {

/// A root of h on [0, 1] where h(0) > 0 ≥ h(1) is *assumed* (the caller's classification of the
/// ends). \p h(t, dh) returns h(t) and stores h'(t) in dh. Starts from the secant of the end
/// values when they bracket (else 0.5); each iteration shrinks the bracket [lo, hi] by the sign
/// of h and takes the Newton step if it lands inside, else bisects. Stops when the bracket or the
/// step is below kCrossingTolerance (or h = 0); never leaves [0, 1].
template <class H>
double bracketedRoot(H&& h) {
  double dh;
  const double h0 = h(0.0, dh), h1 = h(1.0, dh);
  double lo = 0.0, hi = 1.0;
  double t = (h0 > 0.0 && h1 <= 0.0 && h0 != h1) ? h0 / (h0 - h1) : 0.5;
  for (int it = 0; it < 200 && hi - lo > kCrossingTolerance; ++it) {
    const double v = h(t, dh);
    if (v == 0.0) return t;
    if (v > 0.0)
      lo = t;
    else
      hi = t;
    double next = (dh != 0.0) ? t - v / dh : lo - 1.0;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi); // Newton left the bracket: bisect
    if (std::abs(next - t) < kCrossingTolerance) return next;
    t = next;
  }
  return 0.5 * (lo + hi);
}

} // namespace splinewave::implicit
