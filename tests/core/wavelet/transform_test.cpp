// SPDX-License-Identifier: AGPL-3.0-or-later
// Tests of the N-D transform: perfect reconstruction, vanishing moments, the energy identity
// (eq. 5), interpolation of the samples, prefixes, and continuous evaluation.
#include "splinewave/wavelet/bspline_field.hpp"
#include "splinewave/wavelet/interpolation.hpp"
#include "splinewave/wavelet/pyramid.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include "splinewave/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace splinewave::wavelet {
namespace {

grid::NdArray randomArray(const std::vector<std::size_t>& dims, unsigned seed) {
  grid::NdArray a(dims);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& x : a.data) x = u(rng);
  return a;
}

/// Smooth test data plus noise: exercises both coarse and detail channels.
grid::NdArray testSamples(const std::vector<std::size_t>& dims, unsigned seed) {
  grid::NdArray a = randomArray(dims, seed);
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::size_t rest = i;
    double s = 0.0;
    for (std::size_t ax = 0; ax < dims.size(); ++ax) {
      const double x = double(rest % dims[ax]) / double(dims[ax]);
      rest /= dims[ax];
      s += std::sin(3.0 * x + double(ax));
    }
    a.data[i] = 100.0 * s + 5.0 * a.data[i];
  }
  return a;
}

double range(const grid::NdArray& a) {
  auto [lo, hi] = std::minmax_element(a.data.begin(), a.data.end());
  return *hi - *lo;
}

double maxAbsDiff(const grid::NdArray& a, const grid::NdArray& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a.data[i] - b.data[i]));
  return m;
}

struct Case {
  std::vector<std::size_t> dims;
  int levels;
};

TEST(WaveletTransform, PerfectReconstructionForAllOrdersAndDimensions) {
  const std::vector<Case> cases{{{101}, 4}, {{97}, -1}, {{31, 17}, 3}, {{23, 29}, -1}, {{13, 11, 17}, 2}, {{19, 7, 9}, -1}};
  for (int k : {2, 3, 4, 5, 6})
    for (const Case& c : cases) {
      const TransformPlan plan = planTransform(c.dims, k, c.levels);
      const grid::NdArray padded = padSamples(testSamples(c.dims, 7), plan);
      const grid::NdArray finest = interpolateSamples(padded, k);
      const Pyramid pyr = decompose(finest, plan.layout);
      const grid::NdArray back = reconstruct(pyr, plan.layout.levels);
      EXPECT_LE(maxAbsDiff(back, finest), 1e-10 * range(finest))
          << "k=" << k << " rank=" << c.dims.size() << " levels=" << plan.layout.levels;
      // And the samples themselves through the whole forward/inverse path.
      const grid::NdArray samples = testSamples(c.dims, 7);
      const grid::NdArray out = inverseTransform(forwardTransform(samples, plan), plan, plan.layout.levels);
      EXPECT_LE(maxAbsDiff(out, samples), 1e-10 * range(samples)) << "k=" << k << " rank=" << c.dims.size();
    }
}

TEST(WaveletTransform, ReconstructsRealisticSizes) {
  for (const std::vector<std::size_t>& dims : {std::vector<std::size_t>{701, 481}, {403, 344}}) {
    const TransformPlan plan = planTransform(dims, 4);
    const grid::NdArray samples = testSamples(dims, 3);
    const grid::NdArray out = inverseTransform(forwardTransform(samples, plan), plan, plan.layout.levels);
    EXPECT_LE(maxAbsDiff(out, samples), 1e-10 * range(samples));
  }
}

TEST(WaveletTransform, ReconstructsTheMriSizeVolume) {
  const std::vector<std::size_t> dims{181, 217, 181};
  const TransformPlan plan = planTransform(dims, 4, 4);
  const grid::NdArray samples = testSamples(dims, 5);
  const grid::NdArray out = inverseTransform(forwardTransform(samples, plan), plan, plan.layout.levels);
  EXPECT_LE(maxAbsDiff(out, samples), 1e-10 * range(samples));
}

TEST(WaveletTransform, PolynomialsBelowTheOrderHaveNoDetail) {
  for (int k : {2, 3, 4, 5, 6})
    for (const std::vector<std::size_t>& dims : {std::vector<std::size_t>{67}, {33, 21}, {17, 9, 13}}) {
      const TransformPlan plan = planTransform(dims, k);
      // f(u) = Π_a p_a(u_a), p of degree k − 1 in the spline parameter u ∈ [0, 1].
      const auto n = plan.finestIntervals();
      grid::NdArray samples(dims);
      double scale = 0.0;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        std::size_t rest = i;
        double f = 1.0;
        for (std::size_t a = 0; a < dims.size(); ++a) {
          const double u = double(rest % dims[a]) / double(n[a]);
          rest /= dims[a];
          double p = 0.0;
          for (int d = 0; d < k; ++d) p += std::pow(u, d) * (d + 1 + a);
          f *= p;
        }
        samples.data[i] = f;
        scale = std::max(scale, std::abs(f));
      }
      // The padded samples must continue the same polynomial: sample it on the padded lattice.
      grid::NdArray padded(plan.paddedDims());
      for (std::size_t i = 0; i < padded.size(); ++i) {
        std::size_t rest = i;
        double f = 1.0;
        for (std::size_t a = 0; a < dims.size(); ++a) {
          const double u = double(rest % padded.dims[a]) / double(n[a]);
          rest /= padded.dims[a];
          double p = 0.0;
          for (int d = 0; d < k; ++d) p += std::pow(u, d) * (d + 1 + a);
          f *= p;
        }
        padded.data[i] = f;
      }
      const Pyramid pyr = decompose(interpolateSamples(padded, k), plan.layout);
      double worst = 0.0;
      for (const auto& level : pyr.details)
        for (const auto& band : level)
          for (double d : band.data) worst = std::max(worst, std::abs(d));
      EXPECT_LE(worst, 1e-10 * scale) << "k=" << k << " rank=" << dims.size();
    }
}

TEST(WaveletTransform, EnergyIdentityMatchesQuadrature) {
  for (int k : {2, 4, 5})
    for (const std::vector<std::size_t>& dims : {std::vector<std::size_t>{41}, {19, 23}, {11, 9, 13}}) {
      const TransformPlan plan = planTransform(dims, k);
      const Pyramid pyr = forwardTransform(testSamples(dims, 11), plan);
      const auto energies = channelEnergies(pyr);
      double energy = 0.0;
      for (double e : energies) energy += e;
      // Independent: ∫ f² over [0,1]^D of the finest spline by a tensor Gauss rule (8 nodes per
      // knot interval, exact for degree ≤ 15), evaluating f pointwise.
      const BSplineField field = fieldAtLevel(pyr, plan, plan.layout.levels);
      const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                            0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
      const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                            0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
      const auto n = plan.finestIntervals();
      std::vector<std::vector<double>> coords(dims.size()), weights(dims.size());
      for (std::size_t a = 0; a < dims.size(); ++a)
        for (std::size_t c = 0; c < n[a]; ++c)
          for (int q = 0; q < 8; ++q) {
            coords[a].push_back(double(c) + 0.5 * (1.0 + gx[q])); // sample-index coordinates
            weights[a].push_back(0.5 * gw[q] / double(n[a]));      // du = dx / n
          }
      std::vector<std::size_t> idx(dims.size(), 0);
      std::vector<double> x(dims.size());
      double quad = 0.0;
      while (true) {
        double w = 1.0;
        for (std::size_t a = 0; a < dims.size(); ++a) x[a] = coords[a][idx[a]], w *= weights[a][idx[a]];
        const double f = field.value(x);
        quad += w * f * f;
        std::size_t a = 0;
        for (; a < dims.size(); ++a) {
          if (++idx[a] < coords[a].size()) break;
          idx[a] = 0;
        }
        if (a == dims.size()) break;
      }
      EXPECT_NEAR(energy, quad, 1e-10 * quad) << "k=" << k << " rank=" << dims.size();
    }
}

TEST(WaveletTransform, FinestFunctionInterpolatesEverySample) {
  for (int k : {2, 3, 4, 6}) {
    const std::vector<std::size_t> dims{37, 29};
    const TransformPlan plan = planTransform(dims, k);
    const grid::NdArray samples = testSamples(dims, 13);
    const Pyramid pyr = forwardTransform(samples, plan);
    const BSplineField field = fieldAtLevel(pyr, plan, plan.layout.levels);
    double worst = 0.0;
    for (std::size_t j = 0; j < dims[1]; ++j)
      for (std::size_t i = 0; i < dims[0]; ++i) {
        const double x[2] = {double(i), double(j)};
        worst = std::max(worst, std::abs(field.value(x) - samples.data[i + dims[0] * j]));
      }
    EXPECT_LE(worst, 1e-10 * range(samples)) << "k=" << k;
  }
}

TEST(WaveletTransform, PrefixEqualsDroppingFinerChannels) {
  const std::vector<std::size_t> dims{45, 33};
  const TransformPlan plan = planTransform(dims, 4, 3);
  const Pyramid pyr = forwardTransform(testSamples(dims, 17), plan);
  for (int s = 0; s < plan.layout.levels; ++s) {
    Pyramid dropped = pyr;
    for (int j = s; j < plan.layout.levels; ++j)
      for (auto& band : dropped.details[std::size_t(j)]) std::fill(band.data.begin(), band.data.end(), 0.0);
    const grid::NdArray viaPrefix = inverseTransform(pyr, plan, s);
    const grid::NdArray viaZeros = inverseTransform(dropped, plan, plan.layout.levels);
    EXPECT_LE(maxAbsDiff(viaPrefix, viaZeros), 1e-10 * range(viaZeros)) << "prefix " << s;
  }
}

TEST(WaveletTransform, GradientMatchesFiniteDifferences) {
  const std::vector<std::size_t> dims{21, 18, 15};
  const TransformPlan plan = planTransform(dims, 4);
  const Pyramid pyr = forwardTransform(testSamples(dims, 19), plan);
  const BSplineField field = fieldAtLevel(pyr, plan, plan.layout.levels);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.5, 13.5);
  for (int t = 0; t < 50; ++t) {
    double x[3] = {u(rng), u(rng), u(rng)}, g[3];
    const double f = field.valueAndGradient(x, g);
    EXPECT_NEAR(f, field.value(x), 1e-12 * std::abs(f) + 1e-12);
    for (int a = 0; a < 3; ++a) {
      const double h = 1e-5;
      double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
      xp[a] += h;
      xm[a] -= h;
      EXPECT_NEAR(g[a], (field.value(xp) - field.value(xm)) / (2 * h), 1e-5 * (1 + std::abs(g[a])));
    }
  }
}

TEST(WaveletTransform, LatticeEvaluationMatchesPointwise) {
  const std::vector<std::size_t> dims{25, 19};
  const TransformPlan plan = planTransform(dims, 3);
  const Pyramid pyr = forwardTransform(testSamples(dims, 23), plan);
  const BSplineField field = fieldAtLevel(pyr, plan, 1);
  std::vector<std::vector<double>> coords{{0.0, 1.3, 7.7, 24.0}, {0.2, 9.9, 18.0}};
  const grid::NdArray lattice = field.evaluateLattice(coords);
  for (std::size_t j = 0; j < 3; ++j)
    for (std::size_t i = 0; i < 4; ++i) {
      const double x[2] = {coords[0][i], coords[1][j]};
      EXPECT_NEAR(lattice.data[i + 4 * j], field.value(x), 1e-12 * range(lattice) + 1e-12);
    }
}

TEST(WaveletTransform, RejectsBadSettings) {
  EXPECT_THROW(planTransform({10}, 1), InvalidArgument);
  EXPECT_THROW(planTransform({10}, 13), InvalidArgument);
  EXPECT_THROW(planTransform({10}, 4, 31), InvalidArgument);
  EXPECT_THROW(planTransform({1, 10}, 4), InvalidArgument);
  EXPECT_THROW(planTransform({10}, 4, 12), InvalidArgument);
}

} // namespace
} // namespace splinewave::wavelet

#include "splinewave/wavelet/channel_layout.hpp"

namespace splinewave::wavelet {
namespace {

TEST(ChannelLayout, FlattenOrdersChannelsCoarseToFineAndRoundTrips) {
  const std::vector<std::size_t> dims{21, 14};
  const TransformPlan plan = planTransform(dims, 4, 2);
  const Pyramid pyr = forwardTransform(testSamples(dims, 29), plan);
  const ChannelLayout layout(plan.layout);
  EXPECT_EQ(layout.channelCount(), 3u);
  EXPECT_EQ(layout.size(), plan.layout.coefficientCount());
  const auto flat = layout.flatten(pyr);
  EXPECT_EQ(flat[0], pyr.coarse.data[0]);
  EXPECT_EQ(flat[layout.channelBegin(1)], pyr.details[0][0].data[0]);
  const auto loc = layout.locate(layout.bandBegin(1, 3) + 5);
  EXPECT_EQ(loc.channel, 2u);
  EXPECT_EQ(loc.level, 1);
  EXPECT_EQ(loc.band, 3u);
  const auto bd = plan.layout.bandDims(1, 3);
  EXPECT_EQ(loc.index[0] + bd[0] * loc.index[1], 5u);
  const Pyramid back = layout.unflatten(flat);
  EXPECT_EQ(layout.flatten(back), flat);
}

} // namespace
} // namespace splinewave::wavelet
