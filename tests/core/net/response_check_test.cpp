// SPDX-License-Identifier: AGPL-3.0-or-later
// The client's verdicts on range responses: the hosting checklist of issue 11.
#include "splinewave/net/response_check.hpp"

#include <gtest/gtest.h>

namespace splinewave::net {
namespace {

ResponseHead head(std::initializer_list<const char*> lines) {
  ResponseHead h;
  for (const char* l : lines) h.addLine(std::string(l) + "\r\n");
  return h;
}

TEST(ResponseCheck, PartialWithTheRangeAskedIsAccepted) {
  const auto h = head({"HTTP/1.1 206 Partial Content", "Content-Range: bytes 100-199/1000", "Content-Length: 100", "ETag: \"abc\""});
  const auto v = checkResponse(h, RangeAsk{100, 199, false}, Validator{}, 0);
  EXPECT_EQ(v.action, ResponseAction::Partial);
  EXPECT_EQ(v.bodyOffset, 100u);
  EXPECT_EQ(*v.objectSize, 1000u);
  EXPECT_EQ(v.validator.value, "\"abc\"");
  EXPECT_TRUE(v.validator.isEtag);
}

TEST(ResponseCheck, SpeculativeFirstRequestAcceptsAShorterObject) {
  const auto h = head({"HTTP/1.1 206 Partial Content", "Content-Range: bytes 0-499/500"});
  EXPECT_EQ(checkResponse(h, RangeAsk{0, 65535, true}, Validator{}, 0).action, ResponseAction::Partial);
}

TEST(ResponseCheck, WholeObjectWhenRangeIsIgnored) {
  const auto h = head({"HTTP/1.1 200 OK", "Content-Length: 1000", "Last-Modified: Tue, 01 Dec 2026 10:00:00 GMT"});
  const auto v = checkResponse(h, RangeAsk{100, 199, false}, Validator{}, 0);
  EXPECT_EQ(v.action, ResponseAction::Whole);
  EXPECT_EQ(v.bodyOffset, 0u);
  EXPECT_FALSE(v.validator.isEtag); // no ETag: Last-Modified is the validator
}

TEST(ResponseCheck, WeakEtagFallsBackToLastModified) {
  const auto h = head({"HTTP/1.1 200 OK", "ETag: W/\"x\"", "Last-Modified: Tue, 01 Dec 2026 10:00:00 GMT"});
  EXPECT_EQ(validatorOf(h).value, "Tue, 01 Dec 2026 10:00:00 GMT");
}

TEST(ResponseCheck, ChangedValidatorOrSizeIsChanged) {
  const Validator known{"\"v1\"", true};
  auto h = head({"HTTP/1.1 200 OK", "ETag: \"v2\"", "Content-Length: 1000"});
  EXPECT_EQ(checkResponse(h, RangeAsk{100, 199, false}, known, 1000).action, ResponseAction::Changed);
  h = head({"HTTP/1.1 206 Partial Content", "ETag: \"v1\"", "Content-Range: bytes 100-199/2000"});
  EXPECT_EQ(checkResponse(h, RangeAsk{100, 199, false}, known, 1000).action, ResponseAction::Changed);
  h = head({"HTTP/1.1 416 Range Not Satisfiable", "Content-Range: bytes */50"});
  EXPECT_EQ(checkResponse(h, RangeAsk{100, 199, false}, known, 1000).action, ResponseAction::Changed);
}

TEST(ResponseCheck, WrongContentRangeAndTransientStatusesAreRetried) {
  auto h = head({"HTTP/1.1 206 Partial Content", "Content-Range: bytes 101-200/1000"});
  EXPECT_EQ(checkResponse(h, RangeAsk{100, 199, false}, Validator{}, 1000).action, ResponseAction::Retry);
  h = head({"HTTP/1.1 206 Partial Content"});
  EXPECT_EQ(checkResponse(h, RangeAsk{100, 199, false}, Validator{}, 1000).action, ResponseAction::Retry);
  h = head({"HTTP/1.1 206 Partial Content", "Content-Range: bytes 100-199/1000", "Content-Length: 7"});
  EXPECT_EQ(checkResponse(h, RangeAsk{100, 199, false}, Validator{}, 1000).action, ResponseAction::Retry);
  for (const char* s : {"HTTP/1.1 503 Busy", "HTTP/1.1 429 Too Many", "HTTP/2 416", "HTTP/1.1 408 Timeout"})
    EXPECT_EQ(checkResponse(head({s}), RangeAsk{0, 9, false}, Validator{}, 1000).action, ResponseAction::Retry) << s;
}

TEST(ResponseCheck, NotFoundAndCompressedBodiesAreFatal) {
  EXPECT_EQ(checkResponse(head({"HTTP/1.1 404 Not Found"}), RangeAsk{0, 9, false}, Validator{}, 0).action, ResponseAction::Fatal);
  const auto v = checkResponse(head({"HTTP/1.1 200 OK", "Content-Encoding: gzip"}), RangeAsk{0, 9, false}, Validator{}, 0);
  EXPECT_EQ(v.action, ResponseAction::Fatal);
  EXPECT_NE(v.message.find("gzip"), std::string::npos);
}

TEST(ResponseCheck, RedirectBlockIsReplacedByTheFinalResponse) {
  const auto h = head({"HTTP/1.1 303 See Other", "Location: /x", "ETag: \"old\"", "", "HTTP/1.1 206 Partial Content",
                       "Content-Range: bytes 0-9/10"});
  EXPECT_EQ(h.status, 206);
  EXPECT_TRUE(h.etag.empty());
}

} // namespace
} // namespace splinewave::net
