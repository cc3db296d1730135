// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/io/grid_preview.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "core/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace splinewave;
using splinewave::test::sampleDataPath;
using splinewave::test::testOutputPath;

namespace {

/// A grid whose every sample names its own index (values exact in int16 and float32).
grid::Grid indexGrid(std::vector<std::size_t> dims, grid::ValueType type) {
  grid::Grid g = grid::Grid::filled(dims);
  for (std::size_t i = 0; i < g.values.size(); ++i) g.values[i] = double(i % 30000);
  g.sourceType = type;
  g.spacing.assign(dims.size(), 0.5);
  g.origin.assign(dims.size(), 10.0);
  return g;
}

/// The preview's values are the file's samples nearest the lattice points, no-data flags too.
void expectNearestSamples(const io::GridPreview& p, const grid::Grid& whole) {
  ASSERT_EQ(p.grid.dims, p.lattice.dims);
  ASSERT_EQ(p.grid.values.size(), p.lattice.size());
  std::vector<std::size_t> index(whole.rank(), 0);
  for (std::size_t i = 0; i < p.grid.values.size(); ++i) {
    std::size_t source = 0, stride = 1;
    for (std::size_t a = 0; a < whole.rank(); ++a) {
      source += p.lattice.nearestSample(a, index[a], whole.dims[a]) * stride;
      stride *= whole.dims[a];
    }
    ASSERT_EQ(p.grid.values[i], whole.values[source]) << "sample " << i;
    if (!whole.noData.empty()) {
      ASSERT_EQ(p.grid.noData.at(i), whole.noData[source]) << "sample " << i;
    }
    for (std::size_t a = 0; a < index.size() && ++index[a] == p.lattice.dims[a]; ++a) index[a] = 0;
  }
}

} // namespace

TEST(GridPreview, GeoTiffReadsOnlyTheLatticeRowsWithTheGeometryScaled) {
  const std::string path = sampleDataPath("terrain/jacksboro_fault_dem.tif");
  const grid::Grid whole = io::readGrid(path);
  const io::GridPreview p = io::readGridPreview(path, 100);
  EXPECT_TRUE(p.reduced());
  EXPECT_EQ(p.fullDims, whole.dims);
  EXPECT_EQ(std::max(p.grid.dims[0], p.grid.dims[1]), 100u);
  expectNearestSamples(p, whole);
  EXPECT_EQ(p.grid.sourceType, whole.sourceType);
  EXPECT_EQ(p.grid.origin, whole.origin); // sample 0 stays where it is
  for (int a = 0; a < 2; ++a) EXPECT_DOUBLE_EQ(p.grid.spacing[a], whole.spacing[a] * p.lattice.step[a]);
  const auto& g0 = whole.geo->geoTransform;
  const auto& g1 = p.grid.geo->geoTransform;
  EXPECT_DOUBLE_EQ(g1[1], g0[1] * p.lattice.step[0]);
  EXPECT_DOUBLE_EQ(g1[5], g0[5] * p.lattice.step[1]);
  // The last lattice point is the raster's last pixel centre.
  const double lastX0 = g0[0] + (double(whole.dims[0]) - 0.5) * g0[1];
  const double lastX1 = g1[0] + (double(p.grid.dims[0]) - 0.5) * g1[1];
  EXPECT_NEAR(lastX1, lastX0, 1e-6 * std::fabs(g0[1]));
  EXPECT_EQ(p.grid.geo->projectionWkt, whole.geo->projectionWkt);
}

TEST(GridPreview, AGridThatFitsIsReadWhole) {
  const std::string path = sampleDataPath("terrain/jacksboro_fault_dem.tif");
  const grid::Grid whole = io::readGrid(path);
  const io::GridPreview p = io::readGridPreview(path, 100000);
  EXPECT_FALSE(p.reduced());
  EXPECT_EQ(p.grid.dims, whole.dims);
  EXPECT_EQ(p.grid.values, whole.values);
  EXPECT_EQ(p.grid.geo->geoTransform, whole.geo->geoTransform);
}

TEST(GridPreview, NiftiVolumesSkipTheRowsTheLatticeDoesNotNeed) {
  grid::Grid g = indexGrid({37, 29, 23}, grid::ValueType::Int16);
  g.noData.assign(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); i += 7) g.noData[i] = 1;
  for (const char* name : {"preview_volume.nii", "preview_volume.nii.gz"}) {
    const std::string path = testOutputPath(name);
    io::writeGrid(g, path);
    const grid::Grid whole = io::readGrid(path);
    const io::GridPreview p = io::readGridPreview(path, 16, 0);
    EXPECT_TRUE(p.reduced()) << name;
    EXPECT_EQ(p.fullDims, g.dims);
    expectNearestSamples(p, whole);
    EXPECT_EQ(p.grid.origin, whole.origin);
    for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(p.grid.spacing[a], whole.spacing[a] * p.lattice.step[a]);
    ASSERT_TRUE(p.grid.medical);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        EXPECT_DOUBLE_EQ(p.grid.medical->srow[r][c], whole.medical->srow[r][c] * p.lattice.step[c]);
  }
}

TEST(GridPreview, APointBudgetBoundsTheVolume) {
  const std::string path = testOutputPath("preview_budget.nii");
  io::writeGrid(indexGrid({40, 40, 40}, grid::ValueType::Float32), path);
  const io::GridPreview p = io::readGridPreview(path, 1000, 4000);
  EXPECT_LE(p.grid.values.size(), 4000u);
  EXPECT_EQ(p.grid.dims[0], p.grid.dims[1]); // one factor on every axis
  expectNearestSamples(p, io::readGrid(path));
}

TEST(GridPreview, FormatsWithoutAPartialReaderArePickedFromTheWholeGrid) {
  const grid::Grid g = indexGrid({50, 20}, grid::ValueType::Float32);
  const std::string path = testOutputPath("preview_plane.raw");
  io::writeGrid(g, path);
  const io::GridPreview p = io::readGridPreview(path, 10);
  EXPECT_EQ(p.grid.dims, (std::vector<std::size_t>{10, 4}));
  expectNearestSamples(p, io::readGrid(path));
  EXPECT_DOUBLE_EQ(p.grid.spacing[0], 0.5 * 49.0 / 9.0);
}

TEST(GridPreview, ATruncatedVolumeNamesTheFileAndTheByteOffset) {
  const std::string path = testOutputPath("preview_truncated.nii");
  io::writeGrid(indexGrid({30, 30, 30}, grid::ValueType::Int16), path);
  std::filesystem::resize_file(path, 352 + 30 * 30 * 20 * 2); // the last ten slices are missing
  try {
    (void)io::readGridPreview(path, 8);
    FAIL() << "a truncated file was read";
  } catch (const FileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("preview_truncated.nii"), std::string::npos) << m;
    EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  }
}
