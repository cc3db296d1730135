// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Shared by the NRRD / MetaImage tests: hand-written files and affine comparison.
#include "core/test_data.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/io/medical_affine.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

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

/// A bad file: its name, its bytes and a part of the message reading it must give.
struct BadFile {
  const char* name;
  std::string text;
  std::string expected;
};

/// Writes each of \p files as test_output/bad_NAME\p extension and checks that readGrid's
/// message names the file and contains the expected part.
inline void expectReadErrors(const std::vector<BadFile>& files, const std::string& extension) {
  for (const BadFile& c : files) {
    const std::string path = testOutputPath(std::string("bad_") + c.name + extension);
    writeText(path, c.text);
    const std::string message = readError(path);
    EXPECT_NE(message.find(path + ": "), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
  }
}

} // namespace splinewave::test
