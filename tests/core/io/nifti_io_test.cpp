// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/io/nifti_io.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "core/test_data.hpp"

#include <gtest/gtest.h>

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace splinewave;
using splinewave::test::sampleDataPath;
using splinewave::test::testOutputPath;

namespace {

const char* kMri = "volume/colin27_t1_1mm.nii.gz";

using splinewave::test::readError;

grid::Grid obliqueVolume(grid::ValueType type, int version) {
  grid::Grid g = grid::Grid::filled({6, 5, 4});
  for (std::size_t i = 0; i < g.size(); ++i) g.values[i] = double(i % 97) - 20.0;
  g.sourceType = type;
  g.spacing = {0.75, 1.25, 2.0};
  grid::MedicalGeometry m;
  m.niftiVersion = version;
  m.qformCode = 1;
  m.sformCode = 2;
  m.quaternB = 0.125, m.quaternC = -0.25, m.quaternD = 0.5;
  m.qoffsetX = -90.5, m.qoffsetY = 12.25, m.qoffsetZ = -72.0;
  m.qfac = -1;
  m.srow = {{{0.75, 0.1, 0, -90.5}, {0, 1.25, 0.2, 12.25}, {0.05, 0, 2.0, -72.0}}};
  m.xyztUnits = 2 | 8; // mm, s
  m.description = "splinewave test volume";
  g.medical = m;
  g.origin = {m.qoffsetX, m.qoffsetY, m.qoffsetZ};
  return g;
}

void expectSameGeometry(const grid::MedicalGeometry& a, const grid::MedicalGeometry& b) {
  EXPECT_EQ(a.niftiVersion, b.niftiVersion);
  EXPECT_EQ(a.qformCode, b.qformCode);
  EXPECT_EQ(a.sformCode, b.sformCode);
  EXPECT_FLOAT_EQ(a.quaternB, b.quaternB);
  EXPECT_FLOAT_EQ(a.quaternC, b.quaternC);
  EXPECT_FLOAT_EQ(a.quaternD, b.quaternD);
  EXPECT_FLOAT_EQ(a.qoffsetX, b.qoffsetX);
  EXPECT_FLOAT_EQ(a.qoffsetY, b.qoffsetY);
  EXPECT_FLOAT_EQ(a.qoffsetZ, b.qoffsetZ);
  EXPECT_EQ(a.qfac, b.qfac);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(float(a.srow[r][c]), float(b.srow[r][c])) << r << "," << c;
  EXPECT_EQ(a.xyztUnits, b.xyztUnits);
  EXPECT_EQ(a.description, b.description);
}

std::string gunzipFile(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  std::string out;
  char buf[65536];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, std::size_t(n));
  gzclose(f);
  return out;
}

} // namespace

TEST(NiftiIo, ReadsTheColinMriAsUInt8Volume) {
  const grid::Grid g = io::readGrid(sampleDataPath(kMri));
  EXPECT_EQ(g.dims, (std::vector<std::size_t>{181, 217, 181}));
  EXPECT_EQ(g.sourceType, grid::ValueType::UInt8);
  EXPECT_EQ(g.spacing, (std::vector<double>{1.0, 1.0, 1.0}));
  ASSERT_TRUE(g.medical.has_value());
  EXPECT_EQ(g.medical->niftiVersion, 1);
  const auto [lo, hi] = g.valueRange();
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 254.0);
  EXPECT_TRUE(g.noData.empty());
  // Only an sform (code 4, MNI): the origin comes from its offset column.
  EXPECT_EQ(g.medical->qformCode, 0);
  EXPECT_EQ(g.medical->sformCode, 4);
  EXPECT_EQ(g.origin, (std::vector<double>{-90.0, -125.0, -71.0}));
}

TEST(NiftiIo, MriRoundTripKeepsValuesAndHeaderGeometry) {
  const grid::Grid g = io::readGrid(sampleDataPath(kMri));
  const std::string path = testOutputPath("colin_roundtrip.nii.gz");
  io::writeGrid(g, path);
  const grid::Grid r = io::readGrid(path);
  EXPECT_EQ(r.dims, g.dims);
  EXPECT_EQ(r.sourceType, g.sourceType);
  EXPECT_EQ(r.values, g.values);
  EXPECT_EQ(r.spacing, g.spacing);
  EXPECT_EQ(r.origin, g.origin);
  expectSameGeometry(*r.medical, *g.medical);
}

TEST(NiftiIo, Nifti1RoundTripKeepsQformSformPixdimAndUnits) {
  for (const char* name : {"oblique.nii", "oblique.nii.gz"}) {
    for (grid::ValueType t : {grid::ValueType::Int16, grid::ValueType::Float32, grid::ValueType::UInt16}) {
      grid::Grid g = obliqueVolume(t, 1);
      const std::string path = testOutputPath(name);
      io::writeGrid(g, path);
      const grid::Grid r = io::readGrid(path);
      EXPECT_EQ(r.dims, g.dims);
      EXPECT_EQ(r.sourceType, t);
      for (std::size_t i = 0; i < g.size(); ++i)
        ASSERT_EQ(r.values[i], t == grid::ValueType::UInt16 ? std::max(0.0, g.values[i]) : g.values[i]) << i;
      EXPECT_EQ(r.spacing, g.spacing);
      EXPECT_EQ(r.origin, g.origin);
      ASSERT_TRUE(r.medical.has_value());
      expectSameGeometry(*r.medical, *g.medical);
    }
  }
}

TEST(NiftiIo, Nifti2RoundTripKeepsGeometryInDoublePrecision) {
  grid::Grid g = obliqueVolume(grid::ValueType::Float64, 2);
  g.medical->qoffsetX = -90.123456789012;
  g.origin[0] = g.medical->qoffsetX;
  const std::string path = testOutputPath("oblique2.nii");
  io::writeGrid(g, path);
  const grid::Grid r = io::readGrid(path);
  EXPECT_EQ(r.values, g.values);
  ASSERT_TRUE(r.medical.has_value());
  EXPECT_EQ(r.medical->niftiVersion, 2);
  EXPECT_EQ(r.medical->qoffsetX, -90.123456789012);
  EXPECT_EQ(r.medical->srow, g.medical->srow);
  expectSameGeometry(*r.medical, *g.medical);
}

TEST(NiftiIo, NoDataBecomesNanOrTypeMinimumAndIsFlaggedAgain) {
  grid::Grid g = obliqueVolume(grid::ValueType::Float32, 1);
  g.noData.assign(g.size(), 0);
  g.noData[1] = g.noData[50] = 1;
  io::writeGrid(g, testOutputPath("nodata.nii"));
  const grid::Grid r = io::readGrid(testOutputPath("nodata.nii"));
  EXPECT_EQ(r.noData, g.noData);
  EXPECT_TRUE(std::isnan(r.values[1]));

  g.sourceType = grid::ValueType::Int16;
  io::writeGrid(g, testOutputPath("nodata_int16.nii"));
  const grid::Grid ri = io::readGrid(testOutputPath("nodata_int16.nii"));
  EXPECT_EQ(ri.values[1], -32768.0);
  EXPECT_EQ(ri.values[50], -32768.0);
}

TEST(NiftiIo, ScalingIsAppliedOnReadAndReappliedOnWrite) {
  grid::Grid g = obliqueVolume(grid::ValueType::Int16, 1);
  g.medical->sclSlope = 0.5;
  g.medical->sclInter = 10.0;
  for (double& v : g.values) v = v * 0.5 + 10.0; // physical values
  io::writeGrid(g, testOutputPath("scaled.nii"));
  const grid::Grid r = io::readGrid(testOutputPath("scaled.nii"));
  EXPECT_EQ(r.values, g.values);
  EXPECT_EQ(r.medical->sclSlope, 0.5);
  EXPECT_EQ(r.medical->sclInter, 10.0);
}

TEST(NiftiIo, GridWithoutMedicalGeometryGetsIdentityQformAtOrigin) {
  grid::Grid g = grid::Grid::filled({3, 3, 2}, 4.0);
  g.spacing = {0.5, 0.5, 3.0};
  g.origin = {1.0, 2.0, 3.0};
  io::writeGrid(g, testOutputPath("plain.nii"));
  const grid::Grid r = io::readGrid(testOutputPath("plain.nii"));
  EXPECT_EQ(r.values, g.values);
  EXPECT_EQ(r.spacing, g.spacing);
  EXPECT_EQ(r.origin, g.origin);
  EXPECT_EQ(r.medical->qformCode, 1);
}

TEST(NiftiIo, RejectsVoxOffsetPastTheEndOfTheFile) {
  const grid::Grid g = obliqueVolume(grid::ValueType::Int16, 1);
  const std::string path = testOutputPath("bad_vox_offset.nii");
  io::writeGrid(g, path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  const float voxOffset = 1e6f; // vox_offset is the float at byte 108 of a NIfTI-1 header
  std::memcpy(&bytes[108], &voxOffset, 4);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  const std::string msg = readError(path);
  EXPECT_NE(msg.find("bad_vox_offset.nii"), std::string::npos) << msg;
  EXPECT_NE(msg.find("past the end of the file"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1000000"), std::string::npos) << msg;
}

TEST(NiftiIo, RejectsNifti2DimsBeyondTheSampleLimitBeforeAllocating) {
  const grid::Grid g = obliqueVolume(grid::ValueType::UInt8, 2);
  const std::string path = testOutputPath("huge_dims.nii");
  io::writeGrid(g, path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  const std::int64_t huge = std::int64_t(1) << 40; // dim[1] is the int64 at byte 24 of NIfTI-2
  std::memcpy(&bytes[24], &huge, 8);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  const std::string msg = readError(path);
  EXPECT_NE(msg.find("huge_dims.nii"), std::string::npos) << msg;
  EXPECT_NE(msg.find("invalid NIfTI dims 1099511627776x5x4"), std::string::npos) << msg;
}

TEST(NiftiIo, RejectsZeroDim) {
  const grid::Grid g = obliqueVolume(grid::ValueType::UInt8, 2);
  const std::string path = testOutputPath("zero_dim.nii");
  io::writeGrid(g, path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  const std::int64_t zero = 0;
  std::memcpy(&bytes[32], &zero, 8); // dim[2]
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  const std::string msg = readError(path);
  EXPECT_NE(msg.find("zero_dim.nii"), std::string::npos) << msg;
  EXPECT_NE(msg.find("every dim must be at least 1"), std::string::npos) << msg;
}

TEST(NiftiIo, RejectsUnsupportedDatatypeNamingIt) {
  const grid::Grid g = obliqueVolume(grid::ValueType::UInt8, 1);
  const std::string path = testOutputPath("rgb.nii");
  io::writeGrid(g, path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  const std::int16_t rgb24 = 128, bitpix = 24; // datatype and bitpix: shorts at bytes 70 and 72
  std::memcpy(&bytes[70], &rgb24, 2);
  std::memcpy(&bytes[72], &bitpix, 2);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  const std::string msg = readError(path);
  EXPECT_NE(msg.find("rgb.nii"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unsupported NIfTI datatype 128"), std::string::npos) << msg;
}

TEST(NiftiIo, RejectsTruncatedCompressedVolume) {
  const grid::Grid g = obliqueVolume(grid::ValueType::Float64, 1);
  const std::string path = testOutputPath("truncated.nii.gz");
  io::writeGrid(g, path);
  std::string data = gunzipFile(path);
  data.resize(data.size() - 100); // data ends early, header unchanged
  gzFile f = gzopen(path.c_str(), "wb");
  gzwrite(f, data.data(), unsigned(data.size()));
  gzclose(f);
  const std::string msg = readError(path);
  EXPECT_NE(msg.find("truncated.nii.gz"), std::string::npos) << msg;
  EXPECT_NE(msg.find("past the end of the file"), std::string::npos) << msg;
}

TEST(NiftiIo, RejectsCutGzipStream) {
  const std::string path = testOutputPath("cut.nii.gz");
  std::ifstream in(sampleDataPath(kMri), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(bytes.size() / 3);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  const std::string msg = readError(path);
  EXPECT_NE(msg.find("cut.nii.gz"), std::string::npos) << msg;
  EXPECT_FALSE(msg.empty());
}

TEST(NiftiIo, RejectsFileThatIsNotNifti) {
  const std::string path = testOutputPath("not_nifti.nii");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << std::string(400, 'x');
  const std::string msg = readError(path);
  EXPECT_NE(msg.find("not_nifti.nii"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a NIfTI file"), std::string::npos) << msg;
}
