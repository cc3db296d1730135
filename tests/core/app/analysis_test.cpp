// SPDX-License-Identifier: AGPL-3.0-or-later
// `analyze`: eq. (5)'s channel energies sum to the quadrature of ‖f‖², and the full round trip
// reproduces the samples, in 1-D, 2-D and 3-D and for linear and cubic splines.
#include "splinewave/app/analysis.hpp"
#include "splinewave/app/dataset_kind.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace splinewave::app {
namespace {

grid::Grid wave(std::vector<std::size_t> dims) {
  grid::Grid g = grid::Grid::filled(dims);
  for (std::size_t i = 0; i < g.values.size(); ++i) {
    std::size_t r = i;
    double v = 1.0;
    for (std::size_t a = 0; a < dims.size(); ++a) {
      const double x = double(r % dims[a]) / double(dims[a] - 1);
      r /= dims[a];
      v += std::sin(3.0 * x + double(a)) * std::cos(7.0 * x * x);
    }
    g.values[i] = 10.0 * v;
  }
  return g;
}

TEST(Analysis, EnergyTotalEqualsTheQuadratureAndTheRoundTripIsExact) {
  for (const auto& dims : std::vector<std::vector<std::size_t>>{{77}, {33, 29}, {17, 12, 15}})
    for (int order : {2, 4}) {
      const Analysis a = analyzeGrid(wave(dims), order);
      EXPECT_EQ(a.channelEnergy.size(), std::size_t(a.levels) + 1);
      EXPECT_GT(a.energyTotal, 0);
      EXPECT_NEAR(a.energyTotal, a.energyQuadrature, 1e-10 * a.energyTotal) << dims.size() << "-D order " << order;
      EXPECT_LT(a.maxReconstructionError, 1e-8);
      for (double e : a.channelEnergy) EXPECT_GE(e, 0.0);
    }
}

TEST(Analysis, JsonHasTheKeysTheIssueNames) {
  const nlohmann::json j = toJson(analyzeGrid(wave({40, 30})));
  for (const char* key : {"dims", "order", "levels", "value_range", "channel_energy", "energy_total",
                          "energy_quadrature", "max_reconstruction_error", "timings_ms"})
    EXPECT_TRUE(j.contains(key)) << key;
}

TEST(DatasetKind, ClassifiesEveryKindOnce) {
  EXPECT_EQ(classify(grid::Grid::filled({50})), DatasetKind::Curve);
  EXPECT_EQ(classify(grid::Grid::filled({50, 1})), DatasetKind::Curve);
  EXPECT_EQ(classify(grid::Grid::filled({50, 40})), DatasetKind::Terrain);
  EXPECT_EQ(classify(grid::Grid::filled({50, 40, 1})), DatasetKind::Terrain);
  EXPECT_EQ(classify(grid::Grid::filled({5, 4, 3})), DatasetKind::Volume);
  EXPECT_EQ(classify(grid::Grid::filled({5, 4, 3, 2})), DatasetKind::Unsupported);
  grid::Grid c = grid::Grid::filled({50, 2});
  c.components = {"x", "y"};
  EXPECT_EQ(classify(c), DatasetKind::ParametricCurve);
  grid::Grid s = grid::Grid::filled({9, 8, 3});
  s.components = {"x", "y", "z"};
  EXPECT_EQ(classify(s), DatasetKind::ParametricSurface);
  s.components = {"a", "b", "c"};
  EXPECT_EQ(classify(s), DatasetKind::Unsupported);
}

} // namespace
} // namespace splinewave::app
