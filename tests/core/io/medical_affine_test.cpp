// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/io/medical_affine.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace splinewave;

namespace {

/// An oblique, mirrored affine: rotation of the unit quaternion (0.9, 0.1, −0.3, 0.2)
/// (normalised) times spacing (0.8, 1.2, 1.5), third axis mirrored, offset (−90, 12.5, −70).
io::IndexToWorld obliqueAffine() {
  double a = 0.9, b = 0.1, c = -0.3, d = 0.2;
  const double n = std::sqrt(a * a + b * b + c * c + d * d);
  a /= n, b /= n, c /= n, d /= n;
  const double r[3][3] = {{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
                          {2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)},
                          {2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b}};
  const double s[3] = {0.8, 1.2, -1.5};
  io::IndexToWorld t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.linear[i][j] = r[i][j] * s[j];
  t.offset = {-90.0, 12.5, -70.0};
  return t;
}

void expectSameAffine(const io::IndexToWorld& a, const io::IndexToWorld& b, double tol) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.linear[r][c], b.linear[r][c], tol) << r << "," << c;
    EXPECT_NEAR(a.offset[r], b.offset[r], tol) << r;
  }
}

TEST(MedicalAffine, QformAndSformBothReproduceAnObliqueMirroredAffine) {
  grid::Grid g = grid::Grid::filled({4, 3, 2});
  io::setIndexToWorld(g, obliqueAffine());
  ASSERT_TRUE(g.medical);
  EXPECT_EQ(g.medical->qfac, -1.0);
  EXPECT_NEAR(g.spacing[0], 0.8, 1e-12);
  EXPECT_NEAR(g.spacing[1], 1.2, 1e-12);
  EXPECT_NEAR(g.spacing[2], 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(g.origin[1], 12.5);
  expectSameAffine(io::indexToWorld(g), obliqueAffine(), 1e-12); // the sform
  g.medical->sformCode = 0;
  expectSameAffine(io::indexToWorld(g), obliqueAffine(), 1e-12); // the qform
}

TEST(MedicalAffine, LpsFlipNegatesXAndYAndIsItsOwnInverse) {
  const io::IndexToWorld a = obliqueAffine();
  const io::IndexToWorld f = a.flippedXY();
  EXPECT_DOUBLE_EQ(f.linear[0][1], -a.linear[0][1]);
  EXPECT_DOUBLE_EQ(f.linear[2][1], a.linear[2][1]);
  EXPECT_DOUBLE_EQ(f.offset[0], 90.0);
  expectSameAffine(f.flippedXY(), a, 0.0);
}

TEST(MedicalAffine, PlainGridsUseSpacingAndOrigin) {
  grid::Grid g = grid::Grid::filled({4, 3, 2});
  g.spacing = {2, 3, 4};
  g.origin = {-1, -2, -3};
  const io::IndexToWorld a = io::indexToWorld(g);
  EXPECT_EQ(a.linear[1][1], 3.0);
  EXPECT_EQ(a.linear[0][1], 0.0);
  EXPECT_EQ(a.offset[2], -3.0);
}

} // namespace
