// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/io/nrrd_io.hpp"

#include "core/io/header_test_support.hpp"
#include "core/test_data.hpp"
#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/io/medical_affine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace splinewave;
using splinewave::test::expectSameAffine;
using splinewave::test::readError;
using splinewave::test::sampleDataPath;
using splinewave::test::testOutputPath;
using splinewave::test::writeText;

namespace {

grid::Grid obliqueInt16Volume() {
  grid::Grid g = grid::Grid::filled({6, 5, 4});
  for (std::size_t i = 0; i < g.size(); ++i) g.values[i] = double(int(i * 37 % 1001) - 500);
  g.sourceType = grid::ValueType::Int16;
  io::IndexToWorld a;
  a.linear = {{{0.0, -1.25, 0.1}, {0.75, 0.0, 0.0}, {0.0, 0.05, 2.0}}};
  a.offset = {-90.5, 12.25, -72.0};
  io::setIndexToWorld(g, a);
  return g;
}

TEST(NrrdIo, GzipAttachedAndRawDetachedRoundTripValuesAndOrientation) {
  const grid::Grid g = obliqueInt16Volume();
  for (const char* name : {"nrrd_round.nrrd", "nrrd_round.nhdr"}) {
    SCOPED_TRACE(name);
    const std::string path = testOutputPath(name);
    io::writeGrid(g, path);
    const grid::Grid back = io::readGrid(path);
    EXPECT_EQ(back.dims, g.dims);
    EXPECT_EQ(back.values, g.values);
    EXPECT_EQ(back.sourceType, grid::ValueType::Int16);
    ASSERT_TRUE(back.medical);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(back.spacing[a], g.spacing[a], 1e-12);
      EXPECT_NEAR(back.origin[a], g.origin[a], 1e-12);
    }
    expectSameAffine(back, g);
  }
  EXPECT_TRUE(std::filesystem::exists(testOutputPath("nrrd_round.raw"))); // the .nhdr's data file
  std::ifstream head(testOutputPath("nrrd_round.nrrd"));
  std::string text((std::istreambuf_iterator<char>(head)), {});
  EXPECT_NE(text.find("encoding: gzip\n"), std::string::npos);
  EXPECT_NE(text.find("space: right-anterior-superior\n"), std::string::npos);
}

TEST(NrrdIo, SampleMriThroughNrrdAndBackToNiftiKeepsSamplesAndGeometry) {
  const grid::Grid mri = io::readGrid(sampleDataPath("volume/colin27_t1_1mm.nii.gz"));
  const std::string nrrd = testOutputPath("nrrd_mri.nrrd"), nifti = testOutputPath("nrrd_mri_back.nii.gz");
  io::writeGrid(mri, nrrd);
  const grid::Grid back = io::readGrid(nrrd);
  EXPECT_EQ(back.dims, mri.dims);
  EXPECT_EQ(back.values, mri.values);
  EXPECT_EQ(back.spacing, mri.spacing);
  EXPECT_EQ(back.origin, mri.origin);
  expectSameAffine(back, mri);
  io::writeGrid(back, nifti);
  const grid::Grid again = io::readGrid(nifti);
  EXPECT_EQ(again.values, mri.values);
  expectSameAffine(again, mri);
}

TEST(NrrdIo, PlainGridsKeepSpacingOriginAndNoData) {
  grid::Grid g = grid::Grid::filled({5, 3});
  for (std::size_t i = 0; i < g.size(); ++i) g.values[i] = 0.5 * double(i);
  g.sourceType = grid::ValueType::Float32;
  g.spacing = {30.0, 20.0};
  g.origin = {500000.0, -7.5};
  g.noData.assign(g.size(), 0);
  g.noData[4] = 1;
  const std::string path = testOutputPath("nrrd_plain.nrrd");
  io::writeGrid(g, path);
  const grid::Grid back = io::readGrid(path);
  EXPECT_EQ(back.spacing, g.spacing);
  EXPECT_EQ(back.origin, g.origin);
  EXPECT_FALSE(back.medical);
  ASSERT_EQ(back.noData.size(), g.size());
  EXPECT_EQ(back.noDataCount(), 1u);
  EXPECT_EQ(back.noData[4], 1);
  EXPECT_EQ(back.values[7], 3.5);
}

TEST(NrrdIo, ScaledValuesAreStoredInATypeThatHoldsThem) {
  grid::Grid g = grid::Grid::filled({4, 2, 2});
  g.sourceType = grid::ValueType::UInt8;
  for (std::size_t i = 0; i < g.size(); ++i) g.values[i] = 2.0 * double(i) - 10.0; // slope 2, intercept −10
  g.medical = grid::MedicalGeometry{};
  g.medical->sclSlope = 2.0, g.medical->sclInter = -10.0;
  const std::string path = testOutputPath("nrrd_scaled.nhdr");
  io::writeGrid(g, path);
  const grid::Grid back = io::readGrid(path);
  EXPECT_EQ(back.sourceType, grid::ValueType::Int16);
  EXPECT_EQ(back.values, g.values);
}

TEST(NrrdIo, LpsTextDetachedHeaderIsReadIntoRas) {
  const std::string data = testOutputPath("nrrd_lps_text.txt");
  writeText(data, "# a comment line\n1 2 3 4\n5 6 7 8\n");
  const std::string path = testOutputPath("nrrd_lps_text.nhdr");
  writeText(path, "NRRD0005\n# hand-written\ntype: short\ndimension: 3\nsizes: 2 2 2\nencoding: ascii\n"
                  "space: left-posterior-superior\nspace directions: (2,0,0) (0,3,0) (0,0,4)\n"
                  "space origin: (10,20,30)\nkey:=value\nline skip: 1\ndata file: nrrd_lps_text.txt\n");
  const grid::Grid g = io::readGrid(path);
  EXPECT_EQ(g.values, (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(g.spacing, (std::vector<double>{2, 3, 4}));
  EXPECT_EQ(g.origin, (std::vector<double>{-10, -20, 30})); // RAS
  const io::IndexToWorld a = io::indexToWorld(g);
  EXPECT_DOUBLE_EQ(a.linear[0][0], -2.0);
  EXPECT_DOUBLE_EQ(a.linear[1][1], -3.0);
  EXPECT_DOUBLE_EQ(a.linear[2][2], 4.0);
}

/// One bad header per case: the message names the file, the line and the field.
TEST(NrrdIo, EveryBadHeaderGetsItsOwnMessage) {
  const std::string good = "type: uint8\ndimension: 2\nsizes: 2 2\nencoding: raw\n";
  const std::vector<test::BadFile> cases = {
      {"magic", "NRRX0004\n" + good + "\n1234", "not a NRRD file: line 1 must be the magic"},
      {"version", "NRRD0009\n" + good + "\n1234", "line 1: unsupported NRRD version 'NRRD0009'"},
      {"no_type", "NRRD0004\ndimension: 2\nsizes: 2 2\nencoding: raw\n\n1234", "missing required field 'type'"},
      {"type", "NRRD0004\ntype: int64\ndimension: 1\nsizes: 4\nencoding: raw\nendian: little\n\n",
       "line 2: field 'type': unsupported type 'int64'"},
      {"sizes", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2\nencoding: raw\n\n1234",
       "line 4: field 'sizes': expected 3 numbers, found 2"},
      {"size_word", "NRRD0004\ntype: uint8\ndimension: 2\nsizes: 2 x\nencoding: raw\n\n1234",
       "line 4: field 'sizes': 'x' is not a number"},
      {"encoding", "NRRD0004\ntype: uint8\ndimension: 2\nsizes: 2 2\nencoding: bzip2\n\n1234",
       "line 5: field 'encoding': unsupported encoding 'bzip2'"},
      {"endian", "NRRD0004\ntype: short\ndimension: 2\nsizes: 2 2\nencoding: raw\n\n12345678",
       "missing required field 'endian'"},
      {"directions", "NRRD0004\n" + good + "space: RAS\nspace directions: (1,0,0) [0,1,0]\n\n1234",
       "line 7: field 'space directions': '[0,1,0]' is neither a vector"},
      {"origin", "NRRD0004\n" + good + "space: RAS\nspace directions: (1,0,0) (0,1,0)\nspace origin: (1,2)\n\n1234",
       "line 8: field 'space origin': expected 3 numbers, found 2"},
      {"space", "NRRD0004\n" + good + "space: martian\n\n1234", "line 6: field 'space': unsupported space 'martian'"},
      {"not_field", "NRRD0004\n" + good + "garbage here\n\n1234", "line 6: 'garbage here' is not a 'field: value' line"},
      {"data_file", "NRRD0004\n" + good + "data file: missing.raw\n", "line 6: field 'data file': data file"},
      {"short", "NRRD0004\n" + good + "\n12", "holds 2 bytes, but the header needs 4"},
      {"gzip", "NRRD0004\ntype: uint8\ndimension: 2\nsizes: 2 2\nencoding: gzip\n\nnot gzip at all",
       "corrupt compressed data"},
  };
  test::expectReadErrors(cases, ".nrrd");
}

} // namespace
