// SPDX-License-Identifier: AGPL-3.0-or-later
// Isolines on the full lattice equal those on the every-sample triangulation, point for point.
#include "splinewave/implicit/lattice_isolines.hpp"

#include "splinewave/app/source.hpp"
#include "splinewave/error.hpp"
#include "splinewave/implicit/isolines.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/mesh/uniform_grid_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace splinewave;

namespace {

void expectSameLines(const grid::Grid& g, const std::vector<double>& taus, implicit::Method method) {
  const app::Source source = app::gridSource(g, 0, "grid");
  const wavelet::BSplineField& field = source.finalField();
  const mesh::TriMesh m = mesh::uniformGridTriMesh({g.dims[0], g.dims[1]}, g.values);
  const auto expected = implicit::extractIsolines(m, &field, taus, method);
  const auto got = implicit::latticeIsolines({g.dims[0], g.dims[1]}, g.values, &field, taus, method);
  ASSERT_EQ(got.size(), expected.size());
  ASSERT_FALSE(got.empty());
  for (std::size_t l = 0; l < got.size(); ++l) {
    EXPECT_EQ(got[l].closed, expected[l].closed) << l;
    EXPECT_EQ(got[l].value, expected[l].value) << l;
    ASSERT_EQ(got[l].points, expected[l].points) << l; // bit for bit
  }
}

} // namespace

TEST(LatticeIsolines, EqualTheTriangulationsOnAnAnalyticField) {
  grid::Grid g = grid::Grid::filled({37, 29});
  for (std::size_t j = 0; j < 29; ++j)
    for (std::size_t i = 0; i < 37; ++i)
      g.values[i + 37 * j] = std::sin(0.3 * double(i)) * std::cos(0.25 * double(j)) + 0.01 * double(i);
  expectSameLines(g, {0.0, 0.3, -0.5}, implicit::Method::BSpline);
  expectSameLines(g, {0.0, 0.3}, implicit::Method::Linear);
}

TEST(LatticeIsolines, EqualTheTriangulationsOnTheSampleDem) {
  grid::Grid dem = io::readGrid(std::string(SPLINEWAVE_SAMPLE_DATA_DIR) + "/terrain/jacksboro_fault_dem.tif");
  expectSameLines(dem, {500, 700}, implicit::Method::BSpline);
}

TEST(LatticeIsolines, RejectsBadInput) {
  const std::vector<double> v(6, 0.0);
  const double tau = 0;
  EXPECT_THROW(implicit::latticeIsolines({1, 6}, v, nullptr, {&tau, 1}, implicit::Method::Linear), InvalidArgument);
  EXPECT_THROW(implicit::latticeIsolines({2, 2}, v, nullptr, {&tau, 1}, implicit::Method::Linear), InvalidArgument);
  EXPECT_THROW(implicit::latticeIsolines({2, 3}, v, nullptr, {&tau, 1}, implicit::Method::BSpline), InvalidArgument);
  EXPECT_THROW(implicit::latticeIsolines({2, 3}, v, nullptr, {&tau, 1}, implicit::Method::BSplineCubes), InvalidArgument);
}
