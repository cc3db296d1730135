// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Shared by the NRRD / MetaImage tests: hand-written files and affine comparison.
#include "splinewave/grid/grid.hpp"
#include "splinewave/io/medical_affine.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace splinewave::test {

/// Writes \p text to \p path as it is (binary).
inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// \p a and \p b have the same index → RAS affine (io::indexToWorld) to 1e-9.
inline void expectSameAffine(const grid::Grid& a, const grid::Grid& b) {
  const io::IndexToWorld x = io::indexToWorld(a), y = io::indexToWorld(b);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(x.linear[r][c], y.linear[r][c], 1e-9) << r << "," << c;
    EXPECT_NEAR(x.offset[r], y.offset[r], 1e-9) << r;
  }
}

} // namespace splinewave::test
