// SPDX-License-Identifier: AGPL-3.0-or-later
#include "core/test_data.hpp"
#include "splinewave/wavelet/grid_function.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace splinewave::wavelet {
namespace {

TEST(GridFunction, FinestLevelInterpolatesTheRealDemInDataUnits) {
  const grid::Grid dem = io::readGrid(test::sampleDataPath("terrain/jacksboro_fault_dem.tif"));
  const GridFunction f(dem);
  EXPECT_EQ(f.finestLevel(), 5);
  const BSplineField fine = f.finest();
  double worst = 0.0;
  for (std::size_t j = 0; j < dem.dims[1]; j += 7)
    for (std::size_t i = 0; i < dem.dims[0]; i += 5) {
      const double x[2] = {double(i), double(j)};
      worst = std::max(worst, std::fabs(fine.value(x) - dem.values[i + dem.dims[0] * j]));
    }
  EXPECT_LT(worst, 1e-8 * 840.0);
}

TEST(GridFunction, CoarseLevelsApproximateAndNoDataIsFilled) {
  grid::Grid g = grid::Grid::filled({33, 17});
  for (std::size_t j = 0; j < 17; ++j)
    for (std::size_t i = 0; i < 33; ++i) g.values[i + 33 * j] = std::sin(0.2 * i) + 0.1 * j;
  g.noData.assign(g.size(), 0);
  g.noData[5 + 33 * 5] = 1;
  g.values[5 + 33 * 5] = NAN;
  const GridFunction f(g, 4, 2);
  const double x[2] = {5.0, 5.0};
  EXPECT_NEAR(f.finest().value(x), std::sin(1.0) + 0.5, 0.02); // filled smoothly, not NaN
  const double y[2] = {16.0, 8.0};
  EXPECT_NEAR(f.field(0).value(y), std::sin(3.2) + 0.8, 0.3);
  EXPECT_THROW(f.field(3), InvalidArgument);
}

} // namespace
} // namespace splinewave::wavelet
