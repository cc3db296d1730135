// SPDX-License-Identifier: AGPL-3.0-or-later
// Semiorthogonal B-spline wavelets on [0, 1] with minimal support (paper §2.1 after Quak &
// Weyrich; Chui & Wang for the interior; Stollnitz, DeRose & Salesin give the same spaces).
//
// ψ ∈ V_{j+1} is orthogonal to V_j iff its fine coefficient vector q satisfies Pᵀ Φ_{j+1} q = 0.
// Restricted to a window of consecutive fine coefficients the system has a one-dimensional null
// space exactly for
//   - interior windows of 3k − 1 coefficients starting at fine index 2m + k − 1 (support
//     [m, m + 2k − 1] / n_j, the Chui–Wang wavelet), m = 0 … n_j − 2k + 1, and
//   - left-anchored windows [0, 2(k + i) − 1] (support [0, (k + i) / n_j]) once the previous
//     i boundary wavelets are excluded, i = 0 … k − 2; the right ones are mirror images.
// Because the dimension is known in advance, every null vector is the right singular vector of
// the smallest singular value — no rank tolerance is involved (DESIGN.md's conditioning trap).
// The construction verifies that this singular value is isolated.
#include "splinewave/error.hpp"
#include "splinewave/wavelet/operator_cache.hpp"
#include "splinewave/wavelet/operators.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

namespace splinewave::wavelet {

namespace {

/// Rows of the constraint matrix C = Pᵀ Φ_{j+1} that touch fine columns [lo, hi], restricted.
Eigen::MatrixXd restrictedConstraints(const BandedRows& c, std::size_t lo, std::size_t hi) {
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < c.rows(); ++r) {
    const std::size_t f = c.firstCol(r), len = c.rowLength(r);
    if (len == 0 || f > hi || f + len - 1 < lo) continue;
    rows.push_back(r);
  }
  Eigen::MatrixXd m(Eigen::Index(rows.size()), Eigen::Index(hi - lo + 1));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t col = lo; col <= hi; ++col)
      m(Eigen::Index(i), Eigen::Index(col - lo)) = c.at(rows[i], col);
  return m;
}

/// The unit null vector of \p a, known to be one-dimensional; throws if it is not isolated.
Eigen::VectorXd isolatedNullVector(const Eigen::MatrixXd& a, const char* what, std::size_t n) {
  // Rows scaled to unit length (the null space is unchanged) and squared up so that JacobiSVD
  // reports all singular values, including the zero ones.
  Eigen::MatrixXd sq = Eigen::MatrixXd::Zero(std::max(a.rows(), a.cols()), a.cols());
  sq.topRows(a.rows()) = a;
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    if (sq.row(r).norm() > 0) sq.row(r) /= sq.row(r).norm();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(sq, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  const Eigen::Index last = s.size() - 1;
  // The true null singular value is at rounding level; the next one is small for high orders
  // (≈1e-10 for k = 6, the near-null of the neighbouring window) but the computed vector's
  // residual ‖A v‖ — the semiorthogonality error — stays at rounding level regardless.
  if (last < 1 || !(s(last) <= 1e-12 * s(0)) || !(s(last - 1) >= 1e-13 * s(0)))
    throw Error(std::string("wavelet construction: ") + what + " null space is not one-dimensional (n = " +
                std::to_string(n) + ")");
  return svd.matrixV().col(last);
}

struct Column {
  std::size_t first;
  std::vector<double> values;
};

Column toColumn(const Eigen::VectorXd& v, std::size_t first) {
  Column c{first, std::vector<double>(v.data(), v.data() + v.size())};
  return c;
}

/// Scales \p col so that ‖ψ‖² = 1 / fineIntervals and its largest-magnitude entry is positive.
void normalise(Column& col, const BandedRows& phiFine, std::size_t fineIntervals) {
  double norm2 = 0.0;
  for (std::size_t a = 0; a < col.values.size(); ++a)
    for (std::size_t b = 0; b < col.values.size(); ++b)
      norm2 += col.values[a] * phiFine.at(col.first + a, col.first + b) * col.values[b];
  std::size_t big = 0;
  for (std::size_t a = 1; a < col.values.size(); ++a)
    if (std::abs(col.values[a]) > std::abs(col.values[big]) * (1 + 1e-12)) big = a;
  double scale = 1.0 / std::sqrt(norm2 * double(fineIntervals));
  if (col.values[big] < 0) scale = -scale;
  for (double& x : col.values) {
    x *= scale;
  }
}

/// Completes \p syn into the full LevelOperators (Φ_j, QtPhi, Ψ_j and the Cholesky factors).
LevelOperators completeLevelOperators(const SynthesisOperators& syn) {
  LevelOperators ops;
  ops.order = syn.order;
  ops.coarseIntervals = syn.coarseIntervals;
  ops.p = syn.p;
  ops.q = syn.q;
  ops.phiFine = syn.phiFine;
  ops.ptPhi = syn.ptPhi;
  ops.phiCoarse = *cachedGram(syn.order, syn.coarseIntervals);
  ops.qtPhi = product(ops.q.transposed(), ops.phiFine);
  ops.psi = product(ops.qtPhi, ops.q);
  ops.phiCoarseFactor = BandedCholesky(ops.phiCoarse);
  ops.psiFactor = BandedCholesky(ops.psi);
  return ops;
}

} // namespace

SynthesisOperators buildSynthesisOperators(int order, std::size_t n) {
  if (order < 2 || order > 12) throw InvalidArgument("B-spline order must be 2…12, got " + std::to_string(order));
  if (n < 1) throw InvalidArgument("a wavelet level needs at least one coarse interval");
  SynthesisOperators ops;
  ops.order = order;
  ops.coarseIntervals = n;
  const std::size_t k = std::size_t(order), nf = 2 * n + k - 1;
  ops.p = refinementMatrix(order, n);
  ops.phiFine = *cachedGram(order, 2 * n); // also Φ of the next finer level's coarse side
  ops.ptPhi = product(ops.p.transposed(), ops.phiFine);

  std::vector<Column> columns;
  if (n >= 2 * k - 1) {
    std::vector<Column> left;
    for (std::size_t i = 0; i + 1 < k; ++i) {
      const std::size_t hi = 2 * (k + i) - 1;
      Eigen::MatrixXd a = restrictedConstraints(ops.ptPhi, 0, hi);
      Eigen::MatrixXd aug(a.rows() + Eigen::Index(left.size()), a.cols());
      aug.topRows(a.rows()) = a;
      for (std::size_t b = 0; b < left.size(); ++b) {
        aug.row(a.rows() + Eigen::Index(b)).setZero();
        for (std::size_t t = 0; t < left[b].values.size(); ++t)
          aug(a.rows() + Eigen::Index(b), Eigen::Index(t)) = left[b].values[t];
      }
      Column col = toColumn(isolatedNullVector(aug, "boundary wavelet", n), 0);
      normalise(col, ops.phiFine, 2 * n);
      left.push_back(col);
    }
    // Interior: one null vector (computed mid-domain), translated by 2 fine coefficients.
    const std::size_t interiorCount = n - 2 * k + 2, mMid = (interiorCount - 1) / 2;
    const std::size_t lo = 2 * mMid + k - 1, hi = lo + 3 * k - 2;
    Column mid = toColumn(isolatedNullVector(restrictedConstraints(ops.ptPhi, lo, hi), "interior wavelet", n), lo);
    normalise(mid, ops.phiFine, 2 * n);
    columns = left;
    for (std::size_t m = 0; m < interiorCount; ++m) columns.push_back({2 * m + k - 1, mid.values});
    for (std::size_t i = k - 1; i-- > 0;) {
      Column mirrored{nf - left[i].values.size(), std::vector<double>(left[i].values.rbegin(), left[i].values.rend())};
      columns.push_back(mirrored);
    }
  } else {
    // Too few intervals for interior wavelets: an orthonormal basis of the whole null space,
    // whose dimension is exactly n (Pᵀ Φ_{j+1} has full row rank n + k − 1).
    Eigen::MatrixXd a = restrictedConstraints(ops.ptPhi, 0, nf - 1);
    Eigen::MatrixXd sq = Eigen::MatrixXd::Zero(Eigen::Index(nf), Eigen::Index(nf));
    sq.topRows(a.rows()) = a;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(sq, Eigen::ComputeFullV);
    const Eigen::VectorXd& s = svd.singularValues();
    const Eigen::Index rank = a.rows();
    if (!(s(rank - 1) >= 1e-7 * s(0)) || !(s(rank) <= 1e-9 * s(0)))
      throw Error("wavelet construction: unexpected null space dimension (n = " + std::to_string(n) + ")");
    for (Eigen::Index c = rank; c < Eigen::Index(nf); ++c) {
      Column col = toColumn(svd.matrixV().col(c), 0);
      normalise(col, ops.phiFine, 2 * n);
      columns.push_back(col);
    }
  }
  std::vector<std::size_t> first;
  std::vector<std::vector<double>> values;
  for (auto& c : columns) {
    first.push_back(c.first);
    values.push_back(std::move(c.values));
  }
  ops.q = BandedRows::fromColumns(nf, first, values);
  return ops;
}

LevelOperators buildLevelOperators(int order, std::size_t n) {
  return completeLevelOperators(buildSynthesisOperators(order, n));
}

std::shared_ptr<const SynthesisOperators> synthesisOperators(int order, std::size_t coarseIntervals) {
  static OperatorCache<SynthesisOperators> cache;
  return cache.get(order, coarseIntervals, [&] { return buildSynthesisOperators(order, coarseIntervals); });
}

std::shared_ptr<const LevelOperators> levelOperators(int order, std::size_t coarseIntervals) {
  static OperatorCache<LevelOperators> cache;
  return cache.get(order, coarseIntervals,
                   [&] { return completeLevelOperators(*synthesisOperators(order, coarseIntervals)); });
}

std::shared_ptr<const BandedRows> cachedGram(int order, std::size_t intervals) {
  static OperatorCache<BandedRows> cache;
  return cache.get(order, intervals, [&] { return gramMatrix(order, intervals); });
}

} // namespace splinewave::wavelet
