// SPDX-License-Identifier: AGPL-3.0-or-later
// Range and Content-Range parsing (RFC 9110 §14).
#include "splinewave/net/http_range.hpp"

#include <gtest/gtest.h>

namespace splinewave::net {
namespace {

TEST(ParseRangeHeader, SingleSuffixOpenAndClippedRanges) {
  auto r = parseRangeHeader("bytes=0-99", 1000);
  EXPECT_EQ(r.kind, RangeKind::Single);
  EXPECT_EQ(r.first, 0u);
  EXPECT_EQ(r.last, 99u);
  r = parseRangeHeader("bytes=-100", 1000);
  EXPECT_EQ(r.kind, RangeKind::Single);
  EXPECT_EQ(r.first, 900u);
  EXPECT_EQ(r.last, 999u);
  r = parseRangeHeader("BYTES = 990-", 1000);
  EXPECT_EQ(r.kind, RangeKind::Single);
  EXPECT_EQ(r.first, 990u);
  EXPECT_EQ(r.last, 999u);
  r = parseRangeHeader("bytes=500-5000", 1000);
  EXPECT_EQ(r.last, 999u);
  r = parseRangeHeader("bytes=-5000", 1000); // suffix longer than the file: all of it
  EXPECT_EQ(r.kind, RangeKind::Single);
  EXPECT_EQ(r.first, 0u);
}

TEST(ParseRangeHeader, UnsatisfiableIgnoredAndAbsent) {
  EXPECT_EQ(parseRangeHeader("", 1000).kind, RangeKind::None);
  EXPECT_EQ(parseRangeHeader("bytes=1000-", 1000).kind, RangeKind::Unsatisfiable);
  EXPECT_EQ(parseRangeHeader("bytes=-0", 1000).kind, RangeKind::Unsatisfiable);
  EXPECT_EQ(parseRangeHeader("bytes=0-0", 0).kind, RangeKind::Unsatisfiable);
  for (const char* bad : {"bytes=5-1", "bytes=a-b", "bytes=", "bytes=-", "items=0-1", "bytes 0-1", "bytes=0-1,5-9",
                          "bytes=99999999999999999999-", "bytes=--1", "bytes=1-2-3"})
    EXPECT_EQ(parseRangeHeader(bad, 1000).kind, RangeKind::Ignored) << bad;
}

TEST(ParseContentRange, FormsAndRejects) {
  auto c = parseContentRange("bytes 0-99/1000");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->first, 0u);
  EXPECT_EQ(c->last, 99u);
  EXPECT_EQ(*c->total, 1000u);
  c = parseContentRange("bytes 5-9/*");
  ASSERT_TRUE(c);
  EXPECT_FALSE(c->total);
  c = parseContentRange("bytes */1000");
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->unsatisfied);
  for (const char* bad : {"", "bytes", "bytes 9-5/100", "bytes 0-100/100", "bytes */*", "items 0-1/2", "bytes 0-1", "bytes x-1/2"})
    EXPECT_FALSE(parseContentRange(bad)) << bad;
  EXPECT_EQ(formatContentRange(3, 7, 10), "bytes 3-7/10");
}

} // namespace
} // namespace splinewave::net
