// SPDX-License-Identifier: AGPL-3.0-or-later
// The client's on-disk prefix cache: round trip, other URLs and damaged entries are misses.
#include "splinewave/net/channel_cache.hpp"

#include "core/test_data.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace splinewave::net {
namespace {

TEST(ChannelCache, StoresAndLoadsByUrlAndIgnoresDamage) {
  const std::string dir = test::testOutputPath("net_cache_unit");
  std::filesystem::remove_all(dir);
  CachedPrefix p{"\"etag-1\"", 100, {1, 2, 3, 4}};
  ASSERT_TRUE(storeCachedPrefix(dir, "http://127.0.0.1:1/a.swv", p));
  const auto back = loadCachedPrefix(dir, "http://127.0.0.1:1/a.swv");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->validator, p.validator);
  EXPECT_EQ(back->objectSize, 100u);
  EXPECT_EQ(back->bytes, p.bytes);
  EXPECT_FALSE(loadCachedPrefix(dir, "http://127.0.0.1:1/b.swv"));
  // Cut the entry: a miss, never a partial trust.
  const std::string path = cachedPrefixPath(dir, "http://127.0.0.1:1/a.swv");
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 2);
  EXPECT_FALSE(loadCachedPrefix(dir, "http://127.0.0.1:1/a.swv"));
  EXPECT_FALSE(storeCachedPrefix(dir, "http://x/\n", p)); // never a line break in the key
}

} // namespace
} // namespace splinewave::net
