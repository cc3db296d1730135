// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/io/gdal_io.hpp"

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

const char* kDem = "terrain/jacksboro_fault_dem.tif";

using splinewave::test::readError;

} // namespace

TEST(GdalIo, ReadsTheJacksboroDemAsInt16WithGeoreference) {
  const grid::Grid g = io::readGrid(sampleDataPath(kDem));
  EXPECT_EQ(g.dims, (std::vector<std::size_t>{403, 344}));
  EXPECT_EQ(g.sourceType, grid::ValueType::Int16);
  const auto [lo, hi] = g.valueRange();
  EXPECT_EQ(lo, 236.0);
  EXPECT_EQ(hi, 1076.0);
  ASSERT_TRUE(g.geo.has_value());
  EXPECT_NEAR(g.geo->geoTransform[0], -84.41375, 1e-9);
  EXPECT_NEAR(g.geo->geoTransform[3], 36.7329166666667, 1e-9);
  EXPECT_NEAR(g.geo->geoTransform[5], -0.000833333333333, 1e-12);
  EXPECT_NE(g.geo->projectionWkt.find("WGS 84"), std::string::npos);
  EXPECT_NEAR(g.spacing[0], 0.000833333333333, 1e-12);
  EXPECT_NEAR(g.spacing[1], 0.000833333333333, 1e-12);
  // origin = centre of the top-left pixel (GDAL row 0 is stored as y index 0)
  EXPECT_NEAR(g.origin[0], -84.41375 + 0.5 * 0.000833333333333, 1e-9);
  EXPECT_NEAR(g.origin[1], 36.7329166666667 - 0.5 * 0.000833333333333, 1e-9);
  EXPECT_TRUE(g.noData.empty());
}

TEST(GdalIo, GeoTiffRoundTripKeepsValuesTypeAndGeoreference) {
  const grid::Grid g = io::readGrid(sampleDataPath(kDem));
  const std::string path = testOutputPath("dem_roundtrip.tif");
  io::writeGrid(g, path);
  const grid::Grid r = io::readGrid(path);
  EXPECT_EQ(r.dims, g.dims);
  EXPECT_EQ(r.sourceType, g.sourceType);
  EXPECT_EQ(r.values, g.values);
  ASSERT_TRUE(r.geo.has_value());
  EXPECT_EQ(r.geo->geoTransform, g.geo->geoTransform);
  EXPECT_EQ(r.geo->projectionWkt, g.geo->projectionWkt);
  EXPECT_EQ(r.spacing, g.spacing);
  EXPECT_EQ(r.origin, g.origin);
}

TEST(GdalIo, GeoTiffRoundTripKeepsNoDataPositions) {
  for (grid::ValueType t : {grid::ValueType::Int16, grid::ValueType::Float32, grid::ValueType::UInt8}) {
    grid::Grid g = grid::Grid::filled({7, 5});
    for (std::size_t i = 0; i < g.size(); ++i) g.values[i] = double(i);
    g.sourceType = t;
    g.noData.assign(g.size(), 0);
    g.noData[3] = g.noData[17] = g.noData[34] = 1;
    if (t == grid::ValueType::UInt8) g.noDataValue = 255;
    const std::string path = testOutputPath(std::string("nodata_") + grid::valueTypeName(t) + ".tif");
    io::writeGrid(g, path);
    const grid::Grid r = io::readGrid(path);
    EXPECT_EQ(r.sourceType, t);
    EXPECT_EQ(r.noData, g.noData) << grid::valueTypeName(t);
    ASSERT_TRUE(r.noDataValue.has_value());
    if (t == grid::ValueType::UInt8) {
      EXPECT_EQ(*r.noDataValue, 255.0);
    }
    if (t == grid::ValueType::Int16) {
      EXPECT_EQ(*r.noDataValue, -32768.0);
    }
    if (t == grid::ValueType::Float32) {
      EXPECT_TRUE(std::isnan(*r.noDataValue));
    }
    for (std::size_t i = 0; i < g.size(); ++i)
      if (!g.noData[i]) {
        EXPECT_EQ(r.values[i], g.values[i]);
      }
  }
}

TEST(GdalIo, SignedByteRoundTripKeepsNegativeValues) {
  grid::Grid g = grid::Grid::filled({5, 1});
  g.values = {-128, -5, 0, 5, 127};
  g.sourceType = grid::ValueType::Int8;
  g.noData = {0, 1, 0, 0, 0};
  g.noDataValue = -100;
  const std::string path = testOutputPath("int8.tif");
  io::writeGrid(g, path);
  const grid::Grid r = io::readGrid(path);
  EXPECT_EQ(r.sourceType, grid::ValueType::Int8);
  EXPECT_EQ(r.values, (std::vector<double>{-128, -100, 0, 5, 127}));
  EXPECT_EQ(r.noData, g.noData);
}

TEST(GdalIo, GridWithoutGeoreferenceKeepsSpacingAndOrigin) {
  grid::Grid g = grid::Grid::filled({4, 3}, 1.5);
  g.spacing = {2.0, 0.5};
  g.origin = {10.0, -3.0};
  const std::string path = testOutputPath("plain.tif");
  io::writeGrid(g, path);
  const grid::Grid r = io::readGrid(path);
  EXPECT_EQ(r.values, g.values);
  EXPECT_EQ(r.spacing, g.spacing);
  EXPECT_EQ(r.origin, g.origin);
}

TEST(GdalIo, IntegerOutputIsRoundedAndClamped) {
  grid::Grid g = grid::Grid::filled({4, 1});
  g.values = {-40000.0, 1.4, 1.6, 1e9};
  g.sourceType = grid::ValueType::Int16;
  const std::string path = testOutputPath("clamp.tif");
  io::writeGrid(g, path);
  EXPECT_EQ(io::readGrid(path).values, (std::vector<double>{-32768, 1, 2, 32767}));
}

TEST(GdalIo, AsciiGridRoundTrip) {
  grid::Grid g = grid::Grid::filled({5, 4});
  for (std::size_t i = 0; i < g.size(); ++i) g.values[i] = double(i) * 3 - 7;
  g.sourceType = grid::ValueType::Int32;
  g.spacing = {2.0, 2.0};
  g.origin = {1.0, 1.0};
  const std::string path = testOutputPath("grid.asc");
  io::writeGrid(g, path);
  const grid::Grid r = io::readGrid(path);
  EXPECT_EQ(r.dims, g.dims);
  EXPECT_EQ(r.values, g.values);
  EXPECT_EQ(r.spacing, g.spacing);
}

TEST(GdalIo, ReadsEsriAsciiGridWithNoDataTopRowFirst) {
  const std::string path = testOutputPath("nodata.asc");
  std::ofstream(path, std::ios::trunc) << "ncols 4\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 10\n"
                                          "NODATA_value -9999\n1 2 3 4\n5 -9999 7 8\n9 10 11 12\n";
  const grid::Grid g = io::readGrid(path);
  EXPECT_EQ(g.dims, (std::vector<std::size_t>{4, 3}));
  EXPECT_EQ(g.values[0], 1.0); // GDAL row 0 = top row = y index 0
  EXPECT_EQ(g.values[11], 12.0);
  EXPECT_EQ(g.noData, (std::vector<std::uint8_t>{0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(g.noDataValue, -9999.0);
  EXPECT_EQ(g.spacing, (std::vector<double>{10.0, 10.0}));
  EXPECT_EQ(g.origin, (std::vector<double>{5.0, 25.0})); // centre of the top-left cell
  EXPECT_EQ(g.geo->geoTransform[5], -10.0);
}

TEST(GdalIo, ReadsSrtmHgtTileWithVoids) {
  const std::string path = testOutputPath("N36W085.hgt");
  constexpr int kN = 1201; // SRTM-3 tile, big-endian int16, -32768 = void
  {
    std::string bytes(std::size_t(kN) * kN * 2, '\0');
    for (std::size_t i = 0; i < std::size_t(kN) * kN; ++i) {
      const std::int16_t v = i == 1000 ? std::int16_t(-32768) : std::int16_t(i % 1500);
      bytes[2 * i] = char((v >> 8) & 0xff);
      bytes[2 * i + 1] = char(v & 0xff);
    }
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  }
  const grid::Grid g = io::readGrid(path);
  EXPECT_EQ(g.dims, (std::vector<std::size_t>{kN, kN}));
  EXPECT_EQ(g.sourceType, grid::ValueType::Int16);
  EXPECT_EQ(g.values[999], 999.0);
  EXPECT_EQ(g.noDataCount(), 1u);
  EXPECT_EQ(g.noData[1000], 1);
  EXPECT_NEAR(g.origin[0], -85.0, 1e-9); // SRTM sample centres sit on whole degrees
  EXPECT_NEAR(g.origin[1], 37.0, 1e-9);
  EXPECT_NEAR(g.spacing[0], 1.0 / 1200, 1e-12);
}

TEST(GdalIo, RejectsGridsWithMoreThanTwoAxes) {
  const grid::Grid g = grid::Grid::filled({2, 2, 2});
  try {
    io::writeGrid(g, testOutputPath("cube.tif"));
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("holds 2-D grids"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(testOutputPath("cube.tif")));
}

TEST(GdalIo, RejectsTruncatedGeoTiffWithGdalMessage) {
  const std::string path = testOutputPath("truncated_dem.tif");
  {
    std::ifstream in(sampleDataPath(kDem), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes.resize(bytes.size() / 2);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  }
  const std::string msg = readError(path);
  EXPECT_NE(msg.find("truncated_dem.tif"), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated or corrupt"), std::string::npos) << msg;
  EXPECT_GT(msg.size(), std::string(path).size() + 40) << msg; // GDAL's own words are included
}

TEST(GdalIo, RejectsGarbageThatIsNoRaster) {
  const std::string path = testOutputPath("garbage.tif");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << "this is not a raster";
  const std::string msg = readError(path);
  EXPECT_NE(msg.find("garbage.tif"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a readable raster"), std::string::npos) << msg;
}
