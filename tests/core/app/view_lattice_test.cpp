// SPDX-License-Identifier: AGPL-3.0-or-later
// A view lattice: bounded by its limits whatever the grid's size, the aspect ratio kept, the same
// samples as a full decode when it is the grid itself, and on a coarser lattice the B-spline's
// values at the lattice points, with the metadata scaled so the view sits where the grid does.
#include "splinewave/app/view_lattice.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/error.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace splinewave::app {
namespace {

grid::Grid hills(std::vector<std::size_t> dims) {
  grid::Grid g = grid::Grid::filled(dims);
  for (std::size_t i = 0; i < g.values.size(); ++i) {
    std::size_t r = i;
    double v = 100.0;
    for (std::size_t a = 0; a < dims.size(); ++a) {
      const double x = double(r % dims[a]) / double(dims[a] - 1);
      r /= dims[a];
      v += 20.0 * std::sin(5.0 * x + double(a)) + 7.0 * std::cos(13.0 * x * x);
    }
    g.values[i] = v;
  }
  g.spacing.assign(dims.size(), 2.5);
  g.origin.assign(dims.size(), 10.0);
  return g;
}

std::unique_ptr<stream::StreamDecoder> decoded(const grid::Grid& g) {
  compress::CompressSettings s;
  const std::vector<std::uint8_t> bytes = compress::compressGrid(g, s);
  auto d = std::make_unique<stream::StreamDecoder>();
  EXPECT_TRUE(d->feed(bytes));
  EXPECT_TRUE(d->complete());
  return d;
}

TEST(ViewLattice, IsBoundedByItsLimitsAndKeepsTheAspectRatio) {
  const std::vector<std::size_t> dems[] = {{4030, 3440}, {2015, 688}, {403, 344}};
  for (const auto& dims : dems) {
    const ViewLattice v = viewLattice(dims, 1000);
    ASSERT_EQ(v.dims.size(), 2u);
    EXPECT_LE(std::max(v.dims[0], v.dims[1]), 1000u);
    if (dims[0] <= 1000) {
      EXPECT_TRUE(v.full());
      EXPECT_EQ(v.dims, dims);
      continue;
    }
    EXPECT_FALSE(v.full());
    EXPECT_NEAR(double(v.dims[0]) / double(v.dims[1]), double(dims[0]) / double(dims[1]), 0.01);
    for (std::size_t a = 0; a < 2; ++a) EXPECT_DOUBLE_EQ(double(v.dims[a] - 1) * v.step[a], double(dims[a] - 1));
  }
  const std::vector<std::size_t> volume{362, 434, 362, 1};
  const ViewLattice v = viewLattice(volume, 1000, 4'000'000);
  EXPECT_LE(v.size(), 4'000'000u);
  EXPECT_GT(v.size(), 3'000'000u);
  EXPECT_EQ(v.dims[3], 1u);
  EXPECT_EQ(v.step[3], 1.0);
  EXPECT_THROW(viewLattice(volume, 1), InvalidArgument);
}

TEST(ViewLattice, AFullLatticeIsTheDecodedGrid) {
  const grid::Grid g = hills({61, 47});
  const auto decoder = decoded(g);
  const stream::StreamDecoder& d = *decoder;
  const ViewLattice v = viewLattice(g.dims, 100);
  ASSERT_TRUE(v.full());
  for (std::size_t c : {std::size_t(1), d.channelsDecoded()}) {
    const grid::Grid full = d.grid(c);
    const grid::Grid view = evaluateView(d, viewField(d, c, v), v);
    ASSERT_EQ(view.dims, full.dims);
    for (std::size_t i = 0; i < full.values.size(); ++i) ASSERT_NEAR(view.values[i], full.values[i], 1e-9) << i;
    EXPECT_EQ(view.spacing, full.spacing);
    EXPECT_EQ(view.origin, full.origin);
  }
}

TEST(ViewLattice, ACoarseLatticeSamplesTheSplineWhereItsPointsAre) {
  for (const auto& dims : std::vector<std::vector<std::size_t>>{{301, 97}, {41, 37, 29}}) {
    const grid::Grid g = hills(dims);
    const auto decoder = decoded(g);
  const stream::StreamDecoder& d = *decoder;
    const ViewLattice v = viewLattice(g.dims, 20);
    ASSERT_LE(*std::max_element(v.dims.begin(), v.dims.end()), 20u);
    const std::size_t all = d.channelsDecoded();
    const wavelet::BSplineField lattice = viewField(d, all, v);
    const wavelet::BSplineField original = d.field(all);
    const grid::Grid view = evaluateView(d, lattice, v);
    ASSERT_EQ(view.dims, v.dims);
    std::vector<std::size_t> index(dims.size(), 0);
    for (std::size_t i = 0; i < view.values.size(); ++i) {
      std::vector<double> x(dims.size()), xl(dims.size());
      for (std::size_t a = 0; a < dims.size(); ++a) x[a] = double(index[a]) * v.step[a], xl[a] = double(index[a]);
      ASSERT_NEAR(view.values[i], original.value(x), 1e-9);
      ASSERT_NEAR(lattice.value(xl), original.value(x), 1e-9);
      for (std::size_t a = 0; a < index.size() && ++index[a] == view.dims[a]; ++a) index[a] = 0;
    }
    // The lattice's last point is the grid's last sample: the view spans the same world box.
    for (std::size_t a = 0; a < dims.size(); ++a) {
      EXPECT_NEAR(view.origin[a] + view.spacing[a] * double(view.dims[a] - 1),
                  g.origin[a] + g.spacing[a] * double(dims[a] - 1), 1e-9);
    }
  }
}

TEST(ViewLattice, NoDataFollowsTheNearestSample) {
  grid::Grid g = hills({120, 80});
  g.noData.assign(g.values.size(), 0);
  for (std::size_t j = 0; j < 80; ++j)
    for (std::size_t i = 0; i < 30; ++i) g.noData[i + 120 * j] = 1;
  const auto decoder = decoded(g);
  const stream::StreamDecoder& d = *decoder;
  const ViewLattice v = viewLattice(g.dims, 40);
  const grid::Grid view = evaluateView(d, viewField(d, d.channelsDecoded(), v), v);
  ASSERT_EQ(view.noData.size(), view.values.size());
  for (std::size_t j = 0; j < view.dims[1]; ++j)
    for (std::size_t i = 0; i < view.dims[0]; ++i) {
      const double x = double(i) * v.step[0];
      EXPECT_EQ(view.noData[i + view.dims[0] * j] != 0, std::lround(x) < 30) << i << ", " << j;
    }
}

} // namespace
} // namespace splinewave::app
