// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/grid/fill_no_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace splinewave;

namespace {

using Field = std::function<double(const std::vector<double>&)>;

/// A grid of \p dims sampled from \p f at integer coordinates.
grid::Grid sampled(const std::vector<std::size_t>& dims, const Field& f) {
  grid::Grid g = grid::Grid::filled(dims);
  std::vector<double> x(dims.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    std::size_t rest = i;
    for (std::size_t a = 0; a < dims.size(); ++a) x[a] = double(rest % dims[a]), rest /= dims[a];
    g.values[i] = f(x);
  }
  return g;
}

/// Flags every cell whose coordinates are all within the box [lo, hi] (inclusive).
void punchBox(grid::Grid& g, const std::vector<std::size_t>& lo, const std::vector<std::size_t>& hi) {
  if (g.noData.empty()) g.noData.assign(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    std::size_t rest = i;
    bool inside = true;
    for (std::size_t a = 0; a < g.rank(); ++a) {
      const std::size_t c = rest % g.dims[a];
      rest /= g.dims[a];
      inside = inside && c >= lo[a] && c <= hi[a];
    }
    if (inside) {
      g.noData[i] = 1;
      g.values[i] = std::nan(""); // readers leave whatever was stored
    }
  }
}

double maxHoleError(const grid::Grid& filled, const grid::Grid& truth) {
  double err = 0;
  for (std::size_t i = 0; i < filled.size(); ++i)
    if (filled.noData[i]) err = std::max(err, std::fabs(filled.values[i] - truth.values[i]));
  return err;
}

} // namespace

TEST(FillNoData, FillsHoleInALinearRamp1D) {
  const Field f = [](const std::vector<double>& x) { return 3.0 + 0.5 * x[0]; };
  const grid::Grid truth = sampled({100}, f);
  grid::Grid g = truth;
  punchBox(g, {40}, {52});
  const auto mask = g.noData;
  grid::fillNoData(g);
  EXPECT_EQ(g.noData, mask);
  EXPECT_LT(maxHoleError(g, truth), 1e-2); // harmonic in 1-D = linear; values span 6
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!mask[i]) {
      EXPECT_EQ(g.values[i], truth.values[i]);
    }
}

TEST(FillNoData, FillsInteriorHolesOfAPlane2DAccurately) {
  const Field f = [](const std::vector<double>& x) { return 100.0 + 2.0 * x[0] - 1.5 * x[1]; };
  const grid::Grid truth = sampled({64, 48}, f);
  grid::Grid g = truth;
  punchBox(g, {10, 10}, {17, 15});
  punchBox(g, {40, 30}, {41, 31});
  punchBox(g, {30, 5}, {30, 40}); // a long thin gap
  const auto mask = g.noData;
  grid::fillNoData(g);
  EXPECT_EQ(g.noData, mask);
  // A plane is harmonic: away from the grid boundary the fill reproduces it almost exactly
  // (the holes span ~15 units of value).
  EXPECT_LT(maxHoleError(g, truth), 1e-3);
  for (double v : g.values) EXPECT_TRUE(std::isfinite(v));
}

TEST(FillNoData, FillsHolesOfAQuadratic2DSmoothly) {
  const Field f = [](const std::vector<double>& x) { return 0.01 * (x[0] - 20) * (x[0] - 20) + 0.02 * x[1] * x[1]; };
  const grid::Grid truth = sampled({50, 40}, f);
  grid::Grid g = truth;
  punchBox(g, {15, 15}, {22, 22});
  grid::fillNoData(g);
  // Values around the hole: 0.0 .. 10.7; a harmonic fill misses the curvature by ~ r²·Δf/4.
  EXPECT_LT(maxHoleError(g, truth), 0.6);
}

TEST(FillNoData, FillsHolesInAVolume3D) {
  const Field f = [](const std::vector<double>& x) { return x[0] + 2 * x[1] - x[2]; };
  const grid::Grid truth = sampled({20, 18, 16}, f);
  grid::Grid g = truth;
  punchBox(g, {5, 5, 5}, {9, 8, 10});
  const auto mask = g.noData;
  grid::fillNoData(g);
  EXPECT_EQ(g.noData, mask);
  EXPECT_LT(maxHoleError(g, truth), 1e-3);
}

TEST(FillNoData, HoleTouchingTheBorderStaysBounded) {
  const Field f = [](const std::vector<double>& x) { return x[0]; };
  const grid::Grid truth = sampled({32, 32}, f);
  grid::Grid g = truth;
  punchBox(g, {24, 0}, {31, 31}); // the whole right edge
  grid::fillNoData(g);
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_GE(g.values[i], 0.0);
    EXPECT_LE(g.values[i], 31.0);
  }
}

TEST(FillNoData, AllNoDataGridIsFilledWithZero) {
  grid::Grid g = grid::Grid::filled({7, 3, 2}, std::nan(""));
  g.noData.assign(g.size(), 1);
  grid::fillNoData(g);
  for (double v : g.values) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(g.noDataCount(), g.size());
}

TEST(FillNoData, SingleKnownValueFillsEverything) {
  grid::Grid g = grid::Grid::filled({9, 9}, std::nan(""));
  g.noData.assign(g.size(), 1);
  g.noData[40] = 0;
  g.values[40] = 7.0;
  grid::fillNoData(g);
  for (double v : g.values) EXPECT_NEAR(v, 7.0, 1e-12);
}

TEST(FillNoData, GridWithoutMaskIsUnchanged) {
  grid::Grid g = grid::Grid::filled({4, 4}, 2.0);
  g.values[3] = std::nan("");
  grid::fillNoData(g);
  EXPECT_TRUE(std::isnan(g.values[3]));
}
