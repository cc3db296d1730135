// SPDX-License-Identifier: AGPL-3.0-or-later
// A view lattice: bounded by its limits whatever the grid's size, the aspect ratio kept, the same
// samples as a full decode when it is the grid itself, and on a coarser lattice the B-spline's
// values at the lattice points, with the metadata scaled so the view sits where the grid does.
#include "splinewave/app/view_lattice.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/error.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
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

TEST(ViewLattice, AWindowIsClampedToTheGridAndNoFinerThanItsLimitOrTheSamples) {
  const std::vector<std::size_t> dims{4030, 3440, 1};
  const std::vector<double> lo{100.4, 50, 0}, hi{300, 89.5, 0};
  const ViewLattice near = grid::windowLattice(dims, lo, hi, 1000); // 201 × 41 samples: at the samples
  EXPECT_EQ(near.dims, (std::vector<std::size_t>{201, 41, 1}));
  EXPECT_EQ(near.step, (std::vector<double>{1, 1, 1}));
  EXPECT_EQ(near.first, (std::vector<double>{100, 50, 0}));
  EXPECT_FALSE(near.full()); // the grid's samples, but not all of them
  EXPECT_EQ(near.nearestSample(0, 0, 4030), 100u);
  EXPECT_EQ(near.nearestSample(1, 40, 3440), 90u);
  const ViewLattice coarse = grid::windowLattice(dims, lo, hi, 50); // one factor on both axes
  EXPECT_EQ(coarse.dims[0], 50u);
  EXPECT_EQ(coarse.dims[1], 10u);
  EXPECT_DOUBLE_EQ(coarse.first[0] + coarse.step[0] * 49, 300.0);
  EXPECT_DOUBLE_EQ(coarse.first[1] + coarse.step[1] * 9, 90.0);
  const std::vector<double> outside{-20, -1, 0}, beyond{9000, 7000, 0};
  const ViewLattice all = grid::windowLattice(dims, outside, beyond, 5000);
  EXPECT_TRUE(all.full());
  const std::vector<double> edge{4029.5, 3439, 0}; // a window thinner than a sample widens to one
  const ViewLattice thin = grid::windowLattice(dims, edge, edge, 100);
  EXPECT_EQ(thin.dims[0], 2u);
  EXPECT_EQ(thin.first[0], 4028.0);
  const std::vector<double> inverted{10, 30, 0}, below{20, 20, 0};
  try {
    grid::windowLattice(dims, inverted, below, 100);
    ADD_FAILURE() << "an inverted window was taken";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "window: axis 1: the first bound is above the second");
  }
  const std::vector<double> two{0, 0};
  EXPECT_THROW(grid::windowLattice(dims, two, two, 100), InvalidArgument);
  const std::vector<double> nan{std::nan(""), 0, 0};
  EXPECT_THROW(grid::windowLattice(dims, nan, hi, 100), InvalidArgument);
}

TEST(ViewLattice, AWindowAtTheSamplesIsTheDecodedGridCroppedAndSitsWhereItsSamplesAre) {
  const grid::Grid g = hills({61, 47});
  const auto decoder = decoded(g);
  const stream::StreamDecoder& d = *decoder;
  const std::vector<double> lo{10, 5}, hi{40, 30};
  const ViewLattice v = grid::windowLattice(g.dims, lo, hi, 100);
  ASSERT_EQ(v.dims, (std::vector<std::size_t>{31, 26}));
  for (std::size_t c : {std::size_t(2), d.channelsDecoded()}) {
    const grid::Grid full = d.grid(c);
    const grid::Grid view = evaluateView(d, viewField(d, c, v), v);
    ASSERT_EQ(view.dims, v.dims);
    for (std::size_t j = 0; j < 26; ++j)
      for (std::size_t i = 0; i < 31; ++i)
        ASSERT_NEAR(view.values[i + 31 * j], full.values[(i + 10) + 61 * (j + 5)], 1e-9) << i << ", " << j;
    EXPECT_EQ(view.spacing, full.spacing);
    EXPECT_DOUBLE_EQ(view.origin[0], g.origin[0] + 10 * g.spacing[0]);
    EXPECT_DOUBLE_EQ(view.origin[1], g.origin[1] + 5 * g.spacing[1]);
  }
}

TEST(ViewLattice, ACoarseWindowSamplesTheSplineAtItsPoints) {
  const grid::Grid g = hills({41, 37, 29});
  const auto decoder = decoded(g);
  const stream::StreamDecoder& d = *decoder;
  const std::vector<double> lo{3, 7, 2}, hi{33, 36, 20};
  const ViewLattice v = grid::windowLattice(g.dims, lo, hi, 12);
  ASSERT_LE(*std::max_element(v.dims.begin(), v.dims.end()), 12u);
  const std::size_t all = d.channelsDecoded();
  const wavelet::BSplineField original = d.field(all);
  const grid::Grid view = evaluateView(d, viewField(d, all, v), v);
  std::vector<std::size_t> index(3, 0);
  for (std::size_t i = 0; i < view.values.size(); ++i) {
    std::vector<double> x(3);
    for (std::size_t a = 0; a < 3; ++a) x[a] = v.first[a] + double(index[a]) * v.step[a];
    ASSERT_NEAR(view.values[i], original.value(x), 1e-9) << i;
    for (std::size_t a = 0; a < index.size() && ++index[a] == view.dims[a]; ++a) index[a] = 0;
  }
}

TEST(ViewLattice, AWindowsGeoreferenceAndNiftiAxesPutEveryPointWhereTheGridHasIt) {
  grid::Grid g = hills({50, 40, 30});
  g.geo = grid::GeoReference{{500000, 30, 2, 4200000, 1.5, -30}, "PROJCS[\"x\"]"};
  grid::MedicalGeometry m;
  m.quaternB = 0.1, m.quaternC = -0.2, m.quaternD = 0.3, m.qfac = -1;
  m.qoffsetX = -90, m.qoffsetY = 120, m.qoffsetZ = -70;
  m.srow = {{{0.9, 0.1, 0.0, -90}, {-0.1, 0.95, 0.2, 120}, {0.05, 0.0, 1.1, -70}}};
  g.medical = m;
  const std::vector<double> lo{4, 6, 3}, hi{44, 36, 27};
  const ViewLattice v = grid::windowLattice(g.dims, lo, hi, 9);
  grid::Grid placed = g;
  grid::placeOnSubLattice(placed, v);
  const auto qform = [](const grid::Grid& h, const double p[3]) { // NIfTI method 2
    const grid::MedicalGeometry& q = *h.medical;
    const double b = q.quaternB, c = q.quaternC, d = q.quaternD, a = std::sqrt(1 - b * b - c * c - d * d);
    const double R[3][3] = {{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
                            {2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)},
                            {2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b}};
    const double s[3] = {p[0] * h.spacing[0], p[1] * h.spacing[1], q.qfac * p[2] * h.spacing[2]};
    const double o[3] = {q.qoffsetX, q.qoffsetY, q.qoffsetZ};
    std::array<double, 3> w{};
    for (int r = 0; r < 3; ++r) w[r] = R[r][0] * s[0] + R[r][1] * s[1] + R[r][2] * s[2] + o[r];
    return w;
  };
  for (const std::array<std::size_t, 3> l : {std::array<std::size_t, 3>{0, 0, 0}, {3, 5, 2}, {8, 6, 5}}) {
    const double lattice[3] = {double(l[0]), double(l[1]), double(l[2])};
    double x[3];
    for (int a = 0; a < 3; ++a) x[a] = v.first[a] + lattice[a] * v.step[a];
    const auto& gt = g.geo->geoTransform;
    const auto& pt = placed.geo->geoTransform;
    EXPECT_NEAR(pt[0] + (lattice[0] + 0.5) * pt[1] + (lattice[1] + 0.5) * pt[2], gt[0] + (x[0] + 0.5) * gt[1] + (x[1] + 0.5) * gt[2], 1e-6);
    EXPECT_NEAR(pt[3] + (lattice[0] + 0.5) * pt[4] + (lattice[1] + 0.5) * pt[5], gt[3] + (x[0] + 0.5) * gt[4] + (x[1] + 0.5) * gt[5], 1e-6);
    for (int r = 0; r < 3; ++r) {
      const auto& srow = placed.medical->srow[r];
      const auto& orow = g.medical->srow[r];
      EXPECT_NEAR(srow[0] * lattice[0] + srow[1] * lattice[1] + srow[2] * lattice[2] + srow[3],
                  orow[0] * x[0] + orow[1] * x[1] + orow[2] * x[2] + orow[3], 1e-9);
    }
    const auto a = qform(placed, lattice), b = qform(g, x);
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(a[r], b[r], 1e-9);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(placed.origin[k] + lattice[k] * placed.spacing[k], g.origin[k] + x[k] * g.spacing[k], 1e-9);
  }
}

} // namespace
} // namespace splinewave::app
