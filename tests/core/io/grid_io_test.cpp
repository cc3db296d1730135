// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/io/grid_io.hpp"

#include "splinewave/error.hpp"
#include "core/test_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace splinewave;
using splinewave::test::sampleDataPath;
using splinewave::test::testOutputPath;

namespace {
using splinewave::test::readError;
} // namespace

TEST(GridIo, MissingFileIsReportedForEveryFormat) {
  for (const char* name : {"missing.tif", "missing.nii.gz", "missing.raw", "missing.json", "missing.hgt"}) {
    const std::string path = testOutputPath(name);
    std::filesystem::remove(path);
    const std::string msg = readError(path);
    EXPECT_NE(msg.find("missing."), std::string::npos) << msg;
    EXPECT_NE(msg.find("file not found"), std::string::npos) << msg;
  }
}

TEST(GridIo, UnknownOutputExtensionIsRejected) {
  try {
    io::writeGrid(grid::Grid::filled({2, 2}), testOutputPath("out.xyz"));
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown output format"), std::string::npos);
  }
}

TEST(GridIo, InconsistentGridIsRejectedBeforeWriting) {
  grid::Grid g = grid::Grid::filled({3, 3});
  g.values.pop_back();
  try {
    io::writeGrid(g, testOutputPath("inconsistent.raw"));
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("8 values for 9 samples"), std::string::npos) << e.what();
  }
}

TEST(GridIo, DemConvertsToRawAndBackUnchanged) {
  const grid::Grid dem = io::readGrid(sampleDataPath("terrain/jacksboro_fault_dem.tif"));
  io::writeGrid(dem, testOutputPath("dem.raw"));
  const grid::Grid raw = io::readGrid(testOutputPath("dem.json"));
  EXPECT_EQ(raw.values, dem.values);
  EXPECT_EQ(raw.sourceType, grid::ValueType::Int16);
  EXPECT_EQ(raw.spacing, dem.spacing);
  EXPECT_EQ(raw.origin, dem.origin);
}

TEST(GridIo, MriConvertsToUncompressedNiftiAndRaw) {
  const grid::Grid mri = io::readGrid(sampleDataPath("volume/colin27_t1_1mm.nii.gz"));
  io::writeGrid(mri, testOutputPath("colin.nii"));
  EXPECT_EQ(std::filesystem::file_size(testOutputPath("colin.nii")), 352u + 181u * 217u * 181u);
  io::writeGrid(io::readGrid(testOutputPath("colin.nii")), testOutputPath("colin.raw"));
  const grid::Grid raw = io::readGrid(testOutputPath("colin.raw"));
  EXPECT_EQ(raw.dims, mri.dims);
  EXPECT_EQ(raw.values, mri.values);
}
