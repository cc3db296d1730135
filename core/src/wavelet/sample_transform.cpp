// SPDX-License-Identifier: AGPL-3.0-or-later
// Samples ↔ pyramid with smooth padding and exact cropping (paper §2.1 and §5.1; DESIGN.md
// "Samples ↔ function").
#include "splinewave/wavelet/sample_transform.hpp"

#include "splinewave/error.hpp"
#include "splinewave/wavelet/interpolation.hpp"

#include <algorithm>
#include <string>

namespace splinewave::wavelet {

std::vector<std::size_t> TransformPlan::finestIntervals() const {
  std::vector<std::size_t> n(layout.rank());
  for (std::size_t a = 0; a < n.size(); ++a) n[a] = layout.intervals(a, layout.levels);
  return n;
}

std::vector<std::size_t> TransformPlan::paddedDims() const {
  auto n = finestIntervals();
  for (auto& x : n) ++x;
  return n;
}

namespace {
std::size_t coarseIntervalsFor(std::size_t samples, int order, int levels) {
  const std::size_t span = std::size_t(1) << levels;
  std::size_t n0 = (samples - 1 + span - 1) / span;
  // The finest level must have at least k − 1 intervals for not-a-knot interpolation.
  const std::size_t needed = std::max<std::size_t>(1, std::size_t(order) - 1);
  while (n0 * span < needed) ++n0;
  return std::max<std::size_t>(n0, 1);
}
} // namespace

int defaultLevels(const std::vector<std::size_t>& sampleDims, int order) {
  // The largest M that keeps n_0 ≥ max(2, k − 1) and pads the grid by at most 10 % (padded
  // samples cost bits and time); if even M = 1 pads more, the M with the least padding.
  const std::size_t minCoarse = std::max<std::size_t>(2, std::size_t(order) - 1);
  int best = 0, leastPadded = 0;
  double leastRatio = 1e300;
  for (int m = 1; m <= 30; ++m) {
    bool ok = true;
    double ratio = 1.0;
    for (std::size_t n : sampleDims) {
      if ((std::size_t(1) << m) > n - 1) ok = false;
      const std::size_t n0 = coarseIntervalsFor(n, order, m);
      if (n0 < minCoarse) ok = false;
      ratio *= double((n0 << m) + 1) / double(n);
    }
    if (!ok) break;
    if (ratio <= 1.10) best = m;
    if (ratio < leastRatio - 1e-12) leastRatio = ratio, leastPadded = m;
  }
  return best > 0 ? best : leastPadded;
}

TransformPlan planTransform(const std::vector<std::size_t>& sampleDims, int order, int levels) {
  if (order < 2 || order > 12) throw InvalidSetting("order", "B-spline order must be 2…12, got " + std::to_string(order));
  if (sampleDims.empty()) throw InvalidArgument("transform: the grid has no axis with more than one sample");
  for (std::size_t a = 0; a < sampleDims.size(); ++a)
    if (sampleDims[a] < 2)
      throw InvalidArgument("transform: axis " + std::to_string(a) + " has " + std::to_string(sampleDims[a]) +
                            " sample(s); drop singleton axes first");
  if (levels < 0) levels = defaultLevels(sampleDims, order);
  if (levels > 30) throw InvalidSetting("levels", "at most 30 levels, got " + std::to_string(levels));
  TransformPlan plan;
  plan.sampleDims = sampleDims;
  plan.layout.order = order;
  plan.layout.levels = levels;
  for (std::size_t n : sampleDims) {
    const std::size_t n0 = coarseIntervalsFor(n, order, levels);
    if ((n0 << levels) > 4 * (n - 1) + std::size_t(order) + 8)
      throw InvalidSetting("levels", std::to_string(levels) + " levels need " + std::to_string(n0 << levels) +
                            " intervals for an axis of " + std::to_string(n) + " samples (too much padding)");
    plan.layout.coarseIntervals.push_back(n0);
  }
  return plan;
}

grid::NdArray padSamples(grid::NdArray samples, const TransformPlan& plan) {
  grid::NdArray cur = std::move(samples);
  const auto target = plan.paddedDims();
  for (std::size_t a = 0; a < cur.rank(); ++a) {
    if (cur.dims[a] == target[a]) continue;
    grid::NdArray next;
    next.dims = cur.dims;
    next.dims[a] = target[a];
    next.data.assign(grid::NdArray::count(next.dims), 0.0);
    const std::size_t inner = cur.stride(a), outer = cur.size() / (inner * cur.dims[a]);
    const std::size_t n = cur.dims[a], m = target[a];
    for (std::size_t o = 0; o < outer; ++o) {
      const double* src = cur.data.data() + o * n * inner;
      double* dst = next.data.data() + o * m * inner;
      std::copy(src, src + n * inner, dst);
      // Repeated odd reflection about the current last sample: value and slope continuous.
      std::size_t len = n;
      while (len < m) {
        const std::size_t anchor = len - 1, add = std::min(m - len, len - 1);
        for (std::size_t t = 1; t <= add; ++t)
          for (std::size_t i = 0; i < inner; ++i)
            dst[(anchor + t) * inner + i] = 2.0 * dst[anchor * inner + i] - dst[(anchor - t) * inner + i];
        len += add;
      }
    }
    cur = std::move(next);
  }
  return cur;
}

Pyramid forwardTransform(grid::NdArray samples, const TransformPlan& plan) {
  // The padded samples are freed once interpolated; the interpolant is decomposed in place.
  grid::NdArray finest = interpolateSamples(padSamples(std::move(samples), plan), plan.layout.order);
  return decompose(std::move(finest), plan.layout);
}

BSplineField fieldAtLevel(const Pyramid& pyramid, const TransformPlan& plan, int level) {
  std::vector<std::size_t> n(plan.layout.rank());
  for (std::size_t a = 0; a < n.size(); ++a) n[a] = plan.layout.intervals(a, level);
  return BSplineField(plan.layout.order, n, reconstruct(pyramid, level), plan.finestIntervals());
}

grid::NdArray inverseTransform(const Pyramid& pyramid, const TransformPlan& plan, int level) {
  return evaluateAtSamples(fieldAtLevel(pyramid, plan, level), plan);
}

grid::NdArray evaluateAtSamples(const BSplineField& field, const TransformPlan& plan) {
  std::vector<std::vector<double>> coords(plan.sampleDims.size());
  for (std::size_t a = 0; a < coords.size(); ++a) {
    coords[a].resize(plan.sampleDims[a]);
    for (std::size_t i = 0; i < plan.sampleDims[a]; ++i) coords[a][i] = double(i);
  }
  return field.evaluateLattice(coords);
}

} // namespace splinewave::wavelet
