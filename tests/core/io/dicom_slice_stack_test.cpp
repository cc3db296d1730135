// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/io/dicom_slice_stack.hpp"

#include "splinewave/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace splinewave;

namespace {

const std::array<double, 3> kRow{1, 0, 0}, kCol{0, 0.6, -0.8}; // normal (0, 0.8, 0.6)

std::vector<io::DicomSlice> stackAt(const std::vector<double>& t) {
  std::vector<io::DicomSlice> s;
  for (std::size_t i = 0; i < t.size(); ++i)
    s.push_back({std::to_string(i).insert(0, 1, 'f'), 0, {5.0, 2.0 + 0.8 * t[i], -3.0 + 0.6 * t[i]}});
  return s;
}

std::string error(const std::vector<io::DicomSlice>& s) {
  try {
    io::stackSlices("series", s, kRow, kCol, 0);
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(DicomSliceStack, SortsByPositionAlongTheNormalNotByName) {
  const io::SliceStack st = io::stackSlices("series", stackAt({4.5, 0.0, 3.0, 1.5}), kRow, kCol, 0);
  EXPECT_EQ(st.order, (std::vector<std::size_t>{1, 3, 2, 0}));
  EXPECT_NEAR(st.spacing, 1.5, 1e-12);
  EXPECT_NEAR(st.normal[1], 0.8, 1e-12);
  EXPECT_NEAR(st.normal[2], 0.6, 1e-12);
}

TEST(DicomSliceStack, SingleSliceTakesTheGivenSpacing) {
  EXPECT_EQ(io::stackSlices("s", stackAt({2.0}), kRow, kCol, 3.0).spacing, 3.0);
  EXPECT_EQ(io::stackSlices("s", stackAt({2.0}), kRow, kCol, 0.0).spacing, 1.0);
}

TEST(DicomSliceStack, GapsUnequalSpacingDuplicatesAndTiltAreErrors) {
  EXPECT_NE(error(stackAt({0, 1, 2, 5, 6})).find("series: missing slices: a gap of 3 mm between f2 (at "), std::string::npos)
      << error(stackAt({0, 1, 2, 5, 6}));
  EXPECT_NE(error(stackAt({0, 1, 2, 5, 6})).find("(2 slices missing)"), std::string::npos);
  EXPECT_NE(error(stackAt({0, 1, 2.5, 3.5, 4.5})).find("unequal slice spacing: 1.5 mm between f1 and f2, but 1 mm"),
            std::string::npos)
      << error(stackAt({0, 1, 2.5, 3.5, 4.5}));
  EXPECT_NE(error(stackAt({0, 1, 1, 2})).find("two slices at the same position"), std::string::npos);
  auto tilted = stackAt({0, 1, 2, 3});
  tilted[3].position[0] += 0.5;
  EXPECT_NE(error(tilted).find("slices not stacked along their normal: f3 is 0.5 mm off"), std::string::npos)
      << error(tilted);
  EXPECT_NE(error({}).find("no slices"), std::string::npos);
}

} // namespace
