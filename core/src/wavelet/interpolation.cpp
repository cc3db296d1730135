// SPDX-License-Identifier: AGPL-3.0-or-later
// Samples → B-spline coefficients by interpolation with not-a-knot end conditions (paper §5.1,
// "inverse B-spline filtering", linear time), and the inverse collocation.
#include "splinewave/wavelet/interpolation.hpp"

#include "splinewave/error.hpp"
#include "splinewave/wavelet/bspline_basis.hpp"
#include "splinewave/wavelet/operator_cache.hpp"

#include <string>

namespace splinewave::wavelet {

namespace {

/// Jump of the (k−1)-th derivative of each basis function across interior knot u_m = m / n:
/// a row with columns m − 1 … m + k − 1.
void jumpRow(const BSplineBasis& basis, std::size_t m, std::vector<double>& row, std::size_t& first) {
  const int k = basis.order();
  const std::size_t kk = std::size_t(k), spanRight = m + kk - 1, spanLeft = spanRight - 1;
  const double u = double(m) / double(basis.intervals());
  std::vector<double> dl(kk * kk), dr(kk * kk);
  basis.derivatives(u, spanLeft, k - 1, dl.data());
  basis.derivatives(u, spanRight, k - 1, dr.data());
  first = spanLeft + 1 - kk; // functions spanLeft−k+1 … spanRight
  row.assign(kk + 1, 0.0);
  for (std::size_t j = 0; j < kk; ++j) row[j] -= dl[(kk - 1) * kk + j];
  for (std::size_t j = 0; j < kk; ++j) row[j + 1] += dr[(kk - 1) * kk + j];
  // Scale to unit size (derivative jumps are ~n^(k−1)); the row's right side is 0.
  double big = 0;
  for (double x : row) big = std::max(big, std::abs(x));
  for (double& x : row) x /= big;
}

void sampleRow(const BSplineBasis& basis, std::size_t i, std::vector<double>& row, std::size_t& first) {
  const std::size_t k = std::size_t(basis.order());
  row.assign(k, 0.0);
  first = basis.evaluate(double(i) / double(basis.intervals()), row.data());
  // Trim exact zeros at both ends so rows stay tight.
  while (row.size() > 1 && row.back() == 0.0) row.pop_back();
  std::size_t lead = 0;
  while (lead + 1 < row.size() && row[lead] == 0.0) ++lead;
  row.erase(row.begin(), row.begin() + std::ptrdiff_t(lead));
  first += lead;
}

} // namespace

InterpolationOperator buildInterpolationOperator(int order, std::size_t n) {
  const std::size_t k = std::size_t(order);
  if (order < 2) throw InvalidArgument("B-spline order must be ≥ 2");
  if (n < std::max<std::size_t>(1, k - 1))
    throw InvalidArgument("interpolation of order " + std::to_string(order) + " needs at least " +
                          std::to_string(k) + " samples per axis, got " + std::to_string(n + 1));
  InterpolationOperator op;
  op.order = order;
  op.intervals = n;
  op.leftConditions = (k - 2 + 1) / 2;
  op.rightConditions = (k - 2) / 2;
  const BSplineBasis basis(order, n);
  const std::size_t size = n + k - 1;
  op.system = BandedRows(size, size);
  op.collocation = BandedRows(n + 1, size);
  std::vector<double> row;
  std::size_t first = 0, r = 0;
  auto add = [&](const std::vector<double>& values, std::size_t f) { op.system.setRow(r++, f, values.data(), values.size()); };
  for (std::size_t i = 0; i <= n; ++i) {
    sampleRow(basis, i, row, first);
    op.collocation.setRow(i, first, row.data(), row.size());
    if (i == n)
      for (std::size_t c = op.rightConditions; c >= 1; --c) {
        std::vector<double> jr;
        std::size_t jf;
        jumpRow(basis, n - c, jr, jf);
        add(jr, jf);
      }
    add(row, first);
    if (i == 0)
      for (std::size_t c = 1; c <= op.leftConditions; ++c) {
        std::vector<double> jr;
        std::size_t jf;
        jumpRow(basis, c, jr, jf);
        add(jr, jf);
      }
  }
  op.factor = BandedLU(op.system);
  return op;
}

std::shared_ptr<const InterpolationOperator> interpolationOperator(int order, std::size_t intervals) {
  static OperatorCache<InterpolationOperator> cache;
  return cache.get(order, intervals, [&] { return buildInterpolationOperator(order, intervals); });
}

grid::NdArray interpolateSamples(const grid::NdArray& samples, int order) {
  grid::NdArray cur = samples;
  const std::size_t k = std::size_t(order);
  for (std::size_t axis = 0; axis < samples.rank(); ++axis) {
    const std::size_t n = cur.dims[axis] - 1;
    auto op = interpolationOperator(order, n);
    grid::NdArray next;
    next.dims = cur.dims;
    next.dims[axis] = n + k - 1;
    next.data.assign(grid::NdArray::count(next.dims), 0.0);
    const std::size_t inner = cur.stride(axis), outer = cur.size() / (inner * cur.dims[axis]);
    // Scatter samples into the system's row order, zeros on condition rows, then solve.
    for (std::size_t o = 0; o < outer; ++o) {
      const double* src = cur.data.data() + o * (n + 1) * inner;
      double* dst = next.data.data() + o * (n + k - 1) * inner;
      auto copyRow = [&](std::size_t from, std::size_t to) {
        std::copy(src + from * inner, src + (from + 1) * inner, dst + to * inner);
      };
      copyRow(0, 0);
      for (std::size_t i = 1; i < n; ++i) copyRow(i, i + op->leftConditions);
      copyRow(n, n + k - 2);
    }
    op->factor.solveAlongAxis(next.data.data(), AxisLines{outer, inner, n + k - 1});
    cur = std::move(next);
  }
  return cur;
}

grid::NdArray evaluateAtKnots(const grid::NdArray& coefficients, int order) {
  grid::NdArray cur = coefficients;
  const std::size_t k = std::size_t(order);
  for (std::size_t axis = 0; axis < coefficients.rank(); ++axis) {
    const std::size_t n = cur.dims[axis] + 1 - k;
    auto op = interpolationOperator(order, n);
    grid::NdArray next;
    next.dims = cur.dims;
    next.dims[axis] = n + 1;
    next.data.assign(grid::NdArray::count(next.dims), 0.0);
    const std::size_t inner = cur.stride(axis), outer = cur.size() / (inner * cur.dims[axis]);
    op->collocation.applyAlongAxis(cur.data.data(), AxisLines{outer, inner, n + k - 1}, 0, next.data.data(),
                                   AxisLines{outer, inner, n + 1}, 0, false);
    cur = std::move(next);
  }
  return cur;
}

} // namespace splinewave::wavelet
