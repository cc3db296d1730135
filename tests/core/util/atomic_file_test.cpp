// SPDX-License-Identifier: AGPL-3.0-or-later
// Atomic replacement keeps ordinary file permissions.
#include "splinewave/util/atomic_file.hpp"

#include "core/test_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sys/stat.h>

namespace splinewave::util {
namespace {

mode_t modeOf(const std::string& path) {
  struct stat st;
  EXPECT_EQ(::stat(path.c_str(), &st), 0);
  return st.st_mode & 07777;
}

TEST(AtomicFile, NewFilesGetTheUmaskModeAndReplacedFilesKeepTheirs) {
  const std::string path = test::testOutputPath("atomic_mode.bin");
  std::filesystem::remove(path);
  {
    AtomicFile f(path);
    std::ofstream(f.tempPath()) << "x";
    f.commit();
  }
  const mode_t umaskNow = ::umask(022);
  ::umask(umaskNow);
  EXPECT_EQ(modeOf(path), 0666 & ~umaskNow);
  ::chmod(path.c_str(), 0640);
  {
    AtomicFile f(path);
    std::ofstream(f.tempPath()) << "y";
    f.commit();
  }
  EXPECT_EQ(modeOf(path), mode_t(0640));
}

} // namespace
} // namespace splinewave::util
