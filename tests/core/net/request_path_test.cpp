// SPDX-License-Identifier: AGPL-3.0-or-later
// Request paths never leave the served folder.
#include "splinewave/net/request_path.hpp"

#include "core/test_data.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace splinewave::net {
namespace {

TEST(SafeRelativePath, PlainNamesOnly) {
  EXPECT_EQ(*safeRelativePath("/dem.swv"), "dem.swv");
  EXPECT_EQ(*safeRelativePath("/sub/dem.swv"), "sub/dem.swv");
  for (const char* bad : {"", "dem.swv", "/", "/../etc/passwd", "/a/../../b", "/./a", "/.hidden", "/a//b", "/a/", "/a\\..\\b",
                          "//etc/passwd"})
    EXPECT_FALSE(safeRelativePath(bad)) << bad;
  EXPECT_FALSE(safeRelativePath(std::string("/a\0b", 4)));
}

TEST(ResolveInside, SymlinksOutOfTheFolderAreRefused) {
  const std::filesystem::path root = test::testOutputPath("net_resolve/root");
  std::filesystem::remove_all(root.parent_path());
  std::filesystem::create_directories(root / "sub");
  std::ofstream(root / "in.swv") << "x";
  std::ofstream(root.parent_path() / "secret.swv") << "secret";
  std::filesystem::create_symlink(root.parent_path() / "secret.swv", root / "out.swv");
  std::filesystem::create_symlink(root / "in.swv", root / "sub" / "alias.swv");
  EXPECT_TRUE(resolveInside(root, "in.swv"));
  EXPECT_TRUE(resolveInside(root, "sub/alias.swv")); // a link that stays inside is fine
  EXPECT_FALSE(resolveInside(root, "out.swv"));
  EXPECT_FALSE(resolveInside(root, "missing.swv"));
  EXPECT_FALSE(resolveInside(root, "sub")); // not a regular file
  EXPECT_FALSE(resolveInside(root, "../secret.swv"));
}

} // namespace
} // namespace splinewave::net
