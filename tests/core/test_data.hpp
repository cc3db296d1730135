// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Where tests find sample data and put their output. Both folders come from compile definitions
// of the test executable (see tests/CMakeLists.txt), never from the working folder.
#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"

#include <filesystem>
#include <string>

namespace splinewave::test {

/// Path of \p relative inside sample_data/ (e.g. "terrain/jacksboro_fault_dem.tif").
inline std::string sampleDataPath(const std::string& relative) {
  return (std::filesystem::path(SPLINEWAVE_SAMPLE_DATA_DIR) / relative).string();
}

/// Path of \p name inside the build's test_output/ folder (created if needed). Tests write
/// every file they need (including deliberately broken ones) there.
inline std::string testOutputPath(const std::string& name) {
  const std::filesystem::path dir(SPLINEWAVE_TEST_OUTPUT_DIR);
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

/// The FileError message io::readGrid(\p path) throws, or "" if it reads fine.
inline std::string readError(const std::string& path) {
  try {
    io::readGrid(path);
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

} // namespace splinewave::test
