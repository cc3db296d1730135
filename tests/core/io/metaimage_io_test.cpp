// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/io/metaimage_io.hpp"

#include "core/io/header_test_support.hpp"
#include "core/test_data.hpp"
#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/io/medical_affine.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace splinewave;
using splinewave::test::expectSameAffine;
using splinewave::test::readError;
using splinewave::test::sampleDataPath;
using splinewave::test::testOutputPath;
using splinewave::test::writeText;

namespace {

TEST(MetaImageIo, CompressedMhaAndRawMhdRoundTripTheSampleMri) {
  const grid::Grid mri = io::readGrid(sampleDataPath("volume/colin27_t1_1mm.nii.gz"));
  for (const char* name : {"mha_mri.mha", "mha_mri.mhd"}) {
    SCOPED_TRACE(name);
    const std::string path = testOutputPath(name);
    io::writeGrid(mri, path);
    const grid::Grid back = io::readGrid(path);
    EXPECT_EQ(back.dims, mri.dims);
    EXPECT_EQ(back.values, mri.values);
    EXPECT_EQ(back.sourceType, grid::ValueType::UInt8);
    EXPECT_EQ(back.spacing, mri.spacing);
    EXPECT_EQ(back.origin, mri.origin);
    expectSameAffine(back, mri);
  }
  EXPECT_LT(std::filesystem::file_size(testOutputPath("mha_mri.mha")), std::filesystem::file_size(testOutputPath("mha_mri.raw")));
}

TEST(MetaImageIo, ObliqueLpsHeaderIsReadIntoRasAndWrittenBackAsLps) {
  const std::string path = testOutputPath("mha_oblique.mha");
  writeText(path, "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = True\n"
                  "CompressedData = False\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = 5 6 7\n"
                  "ElementSpacing = 0.5 2 3\nDimSize = 2 1 1\nElementType = MET_SHORT\nElementDataFile = LOCAL\n");
  {
    std::ofstream out(path, std::ios::binary | std::ios::app);
    const unsigned char big[4] = {0x01, 0x02, 0xff, 0xfe}; // 258, −2 big-endian
    out.write(reinterpret_cast<const char*>(big), 4);
  }
  const grid::Grid g = io::readGrid(path);
  EXPECT_EQ(g.values, (std::vector<double>{258, -2}));
  EXPECT_EQ(g.spacing, (std::vector<double>{0.5, 2, 3}));
  const io::IndexToWorld a = io::indexToWorld(g);
  // Axis 0 runs along LPS +y = RAS −y; axis 1 along LPS −x = RAS +x.
  EXPECT_DOUBLE_EQ(a.linear[1][0], -0.5);
  EXPECT_DOUBLE_EQ(a.linear[0][1], 2.0);
  EXPECT_DOUBLE_EQ(a.linear[2][2], 3.0);
  EXPECT_DOUBLE_EQ(a.offset[0], -5.0);
  EXPECT_DOUBLE_EQ(a.offset[2], 7.0);
  const std::string again = testOutputPath("mha_oblique_again.mhd");
  io::writeGrid(g, again);
  const grid::Grid back = io::readGrid(again);
  EXPECT_EQ(back.values, g.values);
  expectSameAffine(back, g);
  std::ifstream head(again);
  std::string text((std::istreambuf_iterator<char>(head)), {});
  EXPECT_NE(text.find("TransformMatrix = 0 1 0 -1 0 0 0 0 1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Offset = 5 6 7\n"), std::string::npos) << text;
  EXPECT_NE(text.find("ElementDataFile = mha_oblique_again.raw\n"), std::string::npos) << text;
}

TEST(MetaImageIo, TwoDimensionalGridsKeepSpacingAndOrigin) {
  grid::Grid g = grid::Grid::filled({3, 2});
  for (std::size_t i = 0; i < g.size(); ++i) g.values[i] = 1000.0 + double(i);
  g.sourceType = grid::ValueType::Float64;
  g.spacing = {30, 40};
  g.origin = {500000.25, 4000000.5};
  const std::string path = testOutputPath("mha_dem.mha");
  io::writeGrid(g, path);
  const grid::Grid back = io::readGrid(path);
  EXPECT_EQ(back.values, g.values);
  EXPECT_EQ(back.spacing, g.spacing);
  EXPECT_EQ(back.origin, g.origin);
  EXPECT_FALSE(back.medical);
}

TEST(MetaImageIo, EveryBadHeaderGetsItsOwnMessage) {
  const std::string good = "NDims = 2\nDimSize = 2 2\nElementType = MET_UCHAR\n";
  const std::vector<test::BadFile> cases = {
      {"magic", "hello world\n", "not a MetaImage file: line 1 is not a 'Key = Value' line"},
      {"first", "Comment = x\n" + good + "ElementDataFile = LOCAL\n1234", "line 1 must be ObjectType or NDims"},
      {"object", "ObjectType = Mesh\n" + good + "ElementDataFile = LOCAL\n1234",
       "line 1: field 'ObjectType': 'Mesh' is not an Image"},
      {"no_end", good, "missing required field 'ElementDataFile'"},
      {"no_dims", "NDims = 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n1234", "missing required field 'DimSize'"},
      {"dimsize", "NDims = 3\nDimSize = 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n1234",
       "line 2: field 'DimSize': expected 3 numbers, found 2"},
      {"type", "NDims = 2\nDimSize = 2 2\nElementType = MET_LONG_LONG\nElementDataFile = LOCAL\n",
       "line 3: field 'ElementType': unsupported element type 'MET_LONG_LONG'"},
      {"channels", good + "ElementNumberOfChannels = 3\nElementDataFile = LOCAL\n",
       "line 4: field 'ElementNumberOfChannels': only single-channel images"},
      {"bool", good + "CompressedData = maybe\nElementDataFile = LOCAL\n1234",
       "line 4: field 'CompressedData': 'maybe' is not True or False"},
      {"spacing", good + "ElementSpacing = 1 0\nElementDataFile = LOCAL\n1234",
       "line 4: field 'ElementSpacing': spacings must be positive"},
      {"matrix", good + "TransformMatrix = 1 0 0\nElementDataFile = LOCAL\n1234",
       "line 4: field 'TransformMatrix': expected 4 numbers, found 3"},
      {"list", good + "ElementDataFile = LIST\n", "line 4: field 'ElementDataFile': multiple data files"},
      {"missing", good + "ElementDataFile = nowhere.raw\n", "data file "},
      {"short", good + "ElementDataFile = LOCAL\n12", "holds 2 bytes, but the header needs 4"},
      {"zlib", good + "CompressedData = True\nElementDataFile = LOCAL\nxxxxxxxx", "corrupt compressed data"},
  };
  test::expectReadErrors(cases, ".mha");
}

} // namespace
