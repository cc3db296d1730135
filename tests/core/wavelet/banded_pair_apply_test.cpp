// SPDX-License-Identifier: AGPL-3.0-or-later
// applySumAlongAxis / applyStackedAlongAxis must equal, bit for bit, the two
// BandedRows::applyAlongAxis calls they replace, on every path (blocked axis-0 lines, the
// remainder lines, strided axes).
#include "splinewave/wavelet/banded.hpp"
#include "splinewave/wavelet/operators.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace splinewave::wavelet {
namespace {

std::vector<double> randomData(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = u(rng);
  return v;
}

bool bitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Shapes (before, axis, after) that exercise blocked lines with a remainder (inner 1, outer 11),
// fewer lines than one block (outer 3), and strided axes.
const std::size_t kShapes[][2] = {{1, 11}, {1, 3}, {1, 16}, {5, 7}, {13, 1}};

/// Runs \p twoPass and \p onePass (each: ops, input, lines, output) on random lines of every
/// shape in kShapes for orders 2 and 4 and several sizes, and expects bit-identical outputs.
template <class TwoPass, class OnePass> void expectSameBits(TwoPass twoPass, OnePass onePass, unsigned seed) {
  for (int order : {2, 4}) {
    for (std::size_t n : {3u, 9u, 13u}) {
      const LevelOperators ops = buildLevelOperators(order, n);
      const std::size_t nf = ops.fineSize();
      for (const auto& shape : kShapes) {
        const std::size_t inner = shape[0], outer = shape[1];
        const AxisLines lines{outer, inner, nf};
        const std::vector<double> in = randomData(inner * outer * nf, seed + unsigned(order * 100 + n));
        std::vector<double> expected(in.size()), actual(in.size());
        twoPass(ops, in.data(), lines, expected.data());
        onePass(ops, in.data(), lines, actual.data());
        EXPECT_TRUE(bitIdentical(expected, actual)) << "order " << order << " n " << n << " inner " << inner;
      }
    }
  }
}

TEST(BandedPairApply, SumEqualsTwoPassesBitForBit) {
  expectSameBits(
      [](const LevelOperators& ops, const double* in, const AxisLines& lines, double* out) {
        ops.p.applyAlongAxis(in, lines, 0, out, lines, 0, false);
        ops.q.applyAlongAxis(in, lines, ops.coarseSize(), out, lines, 0, true);
      },
      [](const LevelOperators& ops, const double* in, const AxisLines& lines, double* out) {
        applySumAlongAxis(ops.p, 0, ops.q, ops.coarseSize(), in, lines, out, lines);
      },
      1);
}

TEST(BandedPairApply, StackEqualsTwoPassesBitForBit) {
  expectSameBits(
      [](const LevelOperators& ops, const double* in, const AxisLines& lines, double* out) {
        ops.ptPhi.applyAlongAxis(in, lines, 0, out, lines, 0, false);
        ops.qtPhi.applyAlongAxis(in, lines, 0, out, lines, ops.coarseSize(), false);
      },
      [](const LevelOperators& ops, const double* in, const AxisLines& lines, double* out) {
        applyStackedAlongAxis(ops.ptPhi, ops.qtPhi, in, lines, out, lines, ops.coarseSize());
      },
      1000);
}

} // namespace
} // namespace splinewave::wavelet
