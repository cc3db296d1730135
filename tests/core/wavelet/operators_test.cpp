// SPDX-License-Identifier: AGPL-3.0-or-later
// Tests of the per-level wavelet operators (core/src/wavelet/wavelet_construction.cpp and
// friends). Inner products here are computed by pointwise quadrature that does not use the
// Gram-matrix code: B-splines are evaluated by an independent recursion on a fine composite
// Gauss rule with more nodes than needed.
#include "splinewave/wavelet/bspline_basis.hpp"
#include "splinewave/wavelet/operators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace splinewave::wavelet {
namespace {

/// Independent B-spline evaluation: the textbook Cox–de Boor recursion on the knot vector,
/// B_{i,1} = [t_i ≤ u < t_{i+1}] with the last nonempty interval closed.
double coxDeBoor(const std::vector<double>& t, std::size_t i, int k, double u) {
  if (k == 1) {
    const bool lastInterval = t[i + 1] == 1.0 && t[i] < 1.0;
    return (t[i] <= u && (u < t[i + 1] || (lastInterval && u == 1.0))) ? 1.0 : 0.0;
  }
  double v = 0.0;
  if (t[i + std::size_t(k) - 1] > t[i]) v += (u - t[i]) / (t[i + std::size_t(k) - 1] - t[i]) * coxDeBoor(t, i, k - 1, u);
  if (t[i + std::size_t(k)] > t[i + 1])
    v += (t[i + std::size_t(k)] - u) / (t[i + std::size_t(k)] - t[i + 1]) * coxDeBoor(t, i + 1, k - 1, u);
  return v;
}

std::vector<double> clampedKnots(int k, std::size_t n) {
  std::vector<double> t;
  for (int i = 0; i < k - 1; ++i) t.push_back(0.0);
  for (std::size_t i = 0; i <= n; ++i) t.push_back(double(i) / double(n));
  for (int i = 0; i < k - 1; ++i) t.push_back(1.0);
  return t;
}

/// A function on [0,1] given by fine coefficients.
std::function<double(double)> splineFunction(int k, std::size_t n, std::vector<double> coef) {
  auto t = clampedKnots(k, n);
  return [=](double u) {
    double s = 0.0;
    for (std::size_t i = 0; i < coef.size(); ++i)
      if (coef[i] != 0.0) s += coef[i] * coxDeBoor(t, i, k, u);
    return s;
  };
}

/// ∫₀¹ f g by composite 8-point Gauss on \p cells equal cells (the integrand is a piecewise
/// polynomial of degree ≤ 2k − 2 ≤ 14 on each cell when cells is a multiple of the knots).
double innerProduct(const std::function<double(double)>& f, const std::function<double(double)>& g, std::size_t cells) {
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                              0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                              0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  double s = 0.0;
  for (std::size_t c = 0; c < cells; ++c) {
    const double a = double(c) / double(cells), h = 1.0 / double(cells);
    for (int q = 0; q < 8; ++q) {
      const double u = a + 0.5 * h * (1.0 + x[q]);
      s += 0.5 * h * w[q] * f(u) * g(u);
    }
  }
  return s;
}

TEST(WaveletOperators, RefinementReproducesCoarseFunctions) {
  for (int k : {2, 3, 4, 5, 6}) {
    const std::size_t n = 9;
    const BandedRows p = refinementMatrix(k, n);
    auto tc = clampedKnots(k, n);
    for (std::size_t r = 0; r < n + std::size_t(k) - 1; ++r) {
      auto fine = splineFunction(k, 2 * n, p.column(r));
      for (double u = 0.0; u <= 1.0; u += 0.0137)
        EXPECT_NEAR(fine(u), coxDeBoor(tc, r, k, u), 1e-13) << "k=" << k << " r=" << r << " u=" << u;
    }
  }
}

TEST(WaveletOperators, GramMatchesIndependentQuadrature) {
  for (int k : {2, 4, 6}) {
    const std::size_t n = 7;
    const BandedRows g = gramMatrix(k, n);
    auto t = clampedKnots(k, n);
    for (std::size_t i = 0; i < g.rows(); ++i)
      for (std::size_t j = 0; j < g.cols(); ++j) {
        auto fi = [&](double u) { return coxDeBoor(t, i, k, u); };
        auto fj = [&](double u) { return coxDeBoor(t, j, k, u); };
        EXPECT_NEAR(g.at(i, j), innerProduct(fi, fj, 2 * n), 1e-14);
      }
  }
}

TEST(WaveletOperators, WaveletsAreOrthogonalToScalingFunctionsOfTheirLevel) {
  for (int k : {2, 3, 4, 5, 6}) {
    for (std::size_t n : {std::size_t(3), std::size_t(2 * k - 1), std::size_t(2 * k + 3)}) {
      const LevelOperators ops = buildLevelOperators(k, n);
      auto tc = clampedKnots(k, n);
      for (std::size_t m = 0; m < ops.detailSize(); ++m) {
        auto psi = splineFunction(k, 2 * n, ops.q.column(m));
        const double norm = std::sqrt(innerProduct(psi, psi, 4 * n));
        for (std::size_t r = 0; r < ops.coarseSize(); ++r) {
          auto phi = [&](double u) { return coxDeBoor(tc, r, k, u); };
          const double phiNorm = std::sqrt(innerProduct(phi, phi, 4 * n));
          EXPECT_LE(std::abs(innerProduct(psi, phi, 4 * n)) / (norm * phiNorm), 1e-12)
              << "k=" << k << " n=" << n << " wavelet " << m << " scaling " << r;
        }
      }
    }
  }
}

TEST(WaveletOperators, WaveletsOfDifferentLevelsAreOrthogonal) {
  for (int k : {2, 4, 5}) {
    const std::size_t n = 2 * std::size_t(k) - 1;
    const LevelOperators coarse = buildLevelOperators(k, n), fine = buildLevelOperators(k, 2 * n);
    // ψ_{j} expressed on level j+2: P_{j+1} q.
    for (std::size_t m = 0; m < coarse.detailSize(); m += 2) {
      std::vector<double> q = coarse.q.column(m), lifted(fine.fineSize());
      fine.p.multiply(q.data(), lifted.data());
      auto psiCoarse = splineFunction(k, 4 * n, lifted);
      for (std::size_t l = 0; l < fine.detailSize(); ++l) {
        auto psiFine = splineFunction(k, 4 * n, fine.q.column(l));
        EXPECT_LE(std::abs(innerProduct(psiCoarse, psiFine, 8 * n)), 1e-12 * 1.0 / double(n)) << "k=" << k;
      }
    }
  }
}

TEST(WaveletOperators, InteriorColumnsHaveMinimalSupport) {
  for (int k : {2, 3, 4, 5, 6}) {
    const std::size_t n = 4 * std::size_t(k);
    const LevelOperators ops = buildLevelOperators(k, n);
    const BandedRows qt = ops.q.transposed();
    for (std::size_t m = std::size_t(k) - 1; m + std::size_t(k) - 1 < n; ++m)
      EXPECT_EQ(qt.nonzerosInRow(m), std::size_t(3 * k - 1)) << "k=" << k << " column " << m;
  }
}

TEST(WaveletOperators, InteriorColumnsAreChuiWangWavelets) {
  const std::vector<double> linear{1, -6, 10, -6, 1};
  const std::vector<double> cubic{-1, 124, -1677, 7904, -18482, 24264, -18482, 7904, -1677, 124, -1};
  for (auto [k, ref] : {std::pair{2, linear}, std::pair{4, cubic}}) {
    const LevelOperators ops = buildLevelOperators(k, 20);
    const BandedRows qt = ops.q.transposed();
    const std::size_t m = 8;
    const double* v = qt.rowValues(m);
    std::size_t lead = 0;
    while (v[lead] == 0.0) ++lead;
    const double scale = v[lead] / ref[0];
    for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(v[lead + i] / scale, ref[i], 1e-8 * std::abs(ref[i]) + 1e-9);
  }
}

TEST(WaveletOperators, PsiIsBandedAndPositiveDefinite) {
  for (int k : {2, 4, 6}) {
    const LevelOperators ops = buildLevelOperators(k, 64);
    EXPECT_LE(ops.psi.halfBandwidth(), std::size_t(3 * k));
    EXPECT_GT(ops.psiFactor.pivotRatio(), 1e-6);
  }
}

} // namespace
} // namespace splinewave::wavelet
