// SPDX-License-Identifier: AGPL-3.0-or-later
// DICOM series read through GDCM, on series the test writes from the sample MRI with pydicom
// (tests/data/make_dicom_series.py): shuffled file names, an oblique orientation, a different
// spacing per axis, a rescale slope and intercept, two series in one folder, a removed slice,
// a moved slice, an undecodable transfer syntax, RLE compression, an enhanced and a legacy
// multi-frame file.
#include "splinewave/io/dicom_series.hpp"

#include "core/command_output.hpp"
#include "core/test_data.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/io/medical_affine.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include <unistd.h>

using namespace splinewave;
using splinewave::test::sampleDataPath;
using splinewave::test::testOutputPath;

namespace {

class DicomSeries : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each test of the suite as its own process, maybe in parallel.
    s_dir = testOutputPath("dicom_" + std::to_string(::getpid()));
    std::filesystem::remove_all(s_dir);
    const std::string script =
        (std::filesystem::path(SPLINEWAVE_VTK_SUMMARY).parent_path().parent_path() / "data" / "make_dicom_series.py").string();
    s_info = test::commandJson(std::string(SPLINEWAVE_VTK_PYTHON) + " " + script + " '" +
                                   sampleDataPath("volume/colin27_t1_1mm.nii.gz") + "' '" + s_dir + "'",
                               " (is python3-pydicom installed? scripts/install_deps.sh)");
    s_mri = io::readGrid(sampleDataPath("volume/colin27_t1_1mm.nii.gz"));
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(s_dir); }
  static std::string dir(const std::string& c) { return s_dir + "/" + c; }
  static std::string error(const std::string& path, const std::string& series = "") {
    try {
      io::readGrid(path, {series});
    } catch (const FileError& e) {
      return e.what();
    }
    return "";
  }
  /// The RAS affine the generator's LPS geometry implies.
  static io::IndexToWorld expectedAffine() {
    io::IndexToWorld lps;
    const char* keys[3] = {"row_dir", "col_dir", "normal"};
    for (int a = 0; a < 3; ++a)
      for (int r = 0; r < 3; ++r) lps.linear[r][a] = s_info[keys[a]][r].get<double>() * s_info["spacing"][a].get<double>();
    for (int r = 0; r < 3; ++r) lps.offset[r] = s_info["first"][r].get<double>();
    return lps.flippedXY();
  }
  static void expectAffine(const grid::Grid& g) {
    const io::IndexToWorld a = io::indexToWorld(g), e = expectedAffine();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.linear[r][c], e.linear[r][c], 1e-6) << r << "," << c;
      EXPECT_NEAR(a.offset[r], e.offset[r], 1e-6) << r;
    }
  }
  /// Sample-for-sample comparison with slope · MRI + intercept over the first \p slices z slices.
  static void expectMriValues(const grid::Grid& g, std::size_t slices) {
    ASSERT_EQ(g.dims, (std::vector<std::size_t>{s_mri.dims[0], s_mri.dims[1], slices}));
    const double slope = s_info["slope"], intercept = s_info["intercept"];
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (g.values[i] != slope * s_mri.values[i] + intercept) ++wrong;
    EXPECT_EQ(wrong, 0u) << "samples differing from the MRI";
  }
  static std::string s_dir;
  static nlohmann::json s_info;
  static grid::Grid s_mri;
};
std::string DicomSeries::s_dir;
nlohmann::json DicomSeries::s_info;
grid::Grid DicomSeries::s_mri;

TEST_F(DicomSeries, FolderGivesTheMriSampleForSampleWithSpacingScalingAndOrientation) {
  ASSERT_TRUE(s_info.is_object() && s_info.contains("series_uid")) << s_info.dump();
  const grid::Grid g = io::readGrid(dir("series"));
  expectMriValues(g, s_mri.dims[2]);
  EXPECT_NEAR(g.spacing[0], 0.8, 1e-9);
  EXPECT_NEAR(g.spacing[1], 1.2, 1e-9);
  EXPECT_NEAR(g.spacing[2], 1.5, 1e-6);
  EXPECT_EQ(g.sourceType, grid::ValueType::UInt16);
  ASSERT_TRUE(g.medical);
  EXPECT_EQ(g.medical->sclSlope, 2.0);
  EXPECT_EQ(g.medical->sclInter, -10.0);
  expectAffine(g);

  // Into NIfTI: the stored integers with the scaling, the orientation as qform and sform.
  const std::string nifti = testOutputPath("dicom_head.nii.gz");
  io::writeGrid(g, nifti);
  grid::Grid back = io::readGrid(nifti);
  EXPECT_EQ(back.values, g.values);
  EXPECT_EQ(back.sourceType, grid::ValueType::UInt16);
  EXPECT_EQ(back.medical->qformCode, 1);
  EXPECT_EQ(back.medical->sformCode, 1);
  expectAffine(back);
  back.medical->sformCode = 0; // the qform alone carries the orientation too
  expectAffine(back);
}

TEST_F(DicomSeries, OneFileOfTheSeriesReadsTheWholeSeries) {
  std::string one;
  for (const auto& e : std::filesystem::directory_iterator(dir("series"))) one = e.path().string();
  const grid::Grid g = io::readGrid(one);
  EXPECT_EQ(g.dims[2], s_mri.dims[2]);
}

TEST_F(DicomSeries, MultiFrameFileWithShuffledFramesIsSortedByPosition) {
  const grid::Grid g = io::readGrid(dir("multiframe"));
  expectMriValues(g, s_info["nsmall"]);
  EXPECT_NEAR(g.spacing[2], 1.5, 1e-6);
  expectAffine(g);
}

TEST_F(DicomSeries, LegacyMultiFrameFileStacksFramesSpacingBetweenSlicesApart) {
  const grid::Grid g = io::readGrid(dir("legacy"));
  expectMriValues(g, s_info["nsmall"]);
  EXPECT_NEAR(g.spacing[2], 1.5, 1e-9);
  expectAffine(g);
}

TEST_F(DicomSeries, RleCompressedSeriesIsDecoded) {
  const grid::Grid g = io::readGrid(dir("rle"));
  expectMriValues(g, s_info["nsmall"]);
  expectAffine(g);
}

TEST_F(DicomSeries, SeveralSeriesAreListedAndOneIsPickedByUid) {
  try {
    io::readGrid(dir("two"));
    FAIL() << "no error for two series";
  } catch (const io::SeveralDicomSeries& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(dir("two") + ": 2 DICOM series in this folder"), std::string::npos) << m;
    for (const auto& uid : s_info["two_uids"]) EXPECT_NE(m.find(uid.get<std::string>()), std::string::npos) << m;
    EXPECT_NE(m.find("\"first of two\", 12 files"), std::string::npos) << m;
    EXPECT_NE(m.find("\"second of two\", 5 files"), std::string::npos) << m;
    EXPECT_EQ(e.uids().size(), 2u);
  }
  const grid::Grid second = io::readGrid(dir("two"), {s_info["two_uids"][1].get<std::string>()});
  expectMriValues(second, 5);
  const std::string unknown = error(dir("two"), "1.2.3");
  EXPECT_NE(unknown.find("no DICOM series with SeriesInstanceUID 1.2.3 here; the folder holds:"), std::string::npos)
      << unknown;
}

TEST_F(DicomSeries, ARemovedSliceIsAGap) {
  const std::string m = error(dir("gap"));
  EXPECT_NE(m.find(dir("gap") + ": missing slice: a gap of 3 mm between "), std::string::npos) << m;
  EXPECT_NE(m.find("where the other slices are 1.5 mm apart (1 slice missing)"), std::string::npos) << m;
}

TEST_F(DicomSeries, AMovedSliceIsUnequalSpacing) {
  const std::string m = error(dir("unequal"));
  EXPECT_NE(m.find(dir("unequal") + ": unequal slice spacing: 2.1 mm between "), std::string::npos) << m;
  EXPECT_NE(m.find("but 1.5 mm elsewhere"), std::string::npos) << m;
}

TEST_F(DicomSeries, AnUndecodableTransferSyntaxIsNamed) {
  const std::string m = error(dir("syntax"));
  EXPECT_NE(m.find(dir("syntax") + "/" + s_info["syntax_file"].get<std::string>() +
                   ": unsupported transfer syntax 1.2.840.10008.1.2.4.100 (MPEG2"),
            std::string::npos)
      << m;
}

TEST_F(DicomSeries, AFolderWithoutDicomFilesSaysSo) {
  const std::string empty = s_dir + "/none";
  std::filesystem::create_directories(empty);
  test::commandOutput("echo hello > '" + empty + "/notes.txt'");
  const std::string m = error(empty);
  EXPECT_NE(m.find(empty + ": no DICOM files in this folder (1 files looked at)"), std::string::npos) << m;
}

} // namespace
