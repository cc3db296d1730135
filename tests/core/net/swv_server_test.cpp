// SPDX-License-Identifier: AGPL-3.0-or-later
// `splinewave serve` routing without sockets: ranges, validators, CORS, traversal, ROI.
#include "splinewave/net/swv_server.hpp"

#include "core/net/net_test_streams.hpp"
#include "core/test_data.hpp"
#include "splinewave/io/grid_io.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <future>
#include <thread>

namespace splinewave::net {
namespace {

struct ServeFixture : ::testing::Test {
  std::filesystem::path root;
  std::vector<std::uint8_t> bytes;
  void SetUp() override {
    // One folder per test: ctest runs the tests of this fixture in parallel processes.
    root = test::testOutputPath(std::string("net_serve_unit/") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "/root");
    std::filesystem::remove_all(root.parent_path());
    std::filesystem::create_directories(root);
    bytes = test::wavyStream(64, 12);
    test::writeBytes((root / "a.swv").string(), bytes);
    test::writeBytes((root.parent_path() / "outside.swv").string(), bytes);
    std::filesystem::create_symlink(root.parent_path() / "outside.swv", root / "link.swv");
  }
  ServeOptions options(std::size_t maxJobs = 4) {
    ServeOptions o;
    o.dir = root.string();
    o.cacheDir = (root.parent_path() / "cache").string();
    o.maxJobs = maxJobs;
    return o;
  }
  static HttpRequest get(const std::string& path, const std::string& range = "") {
    HttpRequest r;
    r.method = "GET";
    r.path = path;
    r.range = range;
    return r;
  }
  static std::string bodyOf(const HttpResponse& r) {
    std::string s(std::size_t(r.length), '\0');
    EXPECT_EQ(::pread(r.fd, s.data(), s.size(), off_t(r.offset)), ssize_t(s.size()));
    return s;
  }
};

TEST_F(ServeFixture, RangesSuffixesAnd416) {
  SwvServer s(options());
  const std::string all(bytes.begin(), bytes.end());
  HttpResponse r = s.handle(get("/a.swv"));
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(bodyOf(r), all);
  EXPECT_EQ(r.header("Accept-Ranges"), "bytes");
  EXPECT_EQ(r.header("Content-Encoding"), "");
  EXPECT_EQ(r.header("Access-Control-Expose-Headers").find("Content-Range") != std::string::npos, true);
  r = s.handle(get("/a.swv", "bytes=10-19"));
  EXPECT_EQ(r.status, 206);
  EXPECT_EQ(r.header("Content-Range"), "bytes 10-19/" + std::to_string(all.size()));
  EXPECT_EQ(bodyOf(r), all.substr(10, 10));
  r = s.handle(get("/a.swv", "bytes=-7"));
  EXPECT_EQ(r.status, 206);
  EXPECT_EQ(bodyOf(r), all.substr(all.size() - 7));
  r = s.handle(get("/a.swv", "bytes=" + std::to_string(all.size()) + "-"));
  EXPECT_EQ(r.status, 416);
  EXPECT_EQ(r.header("Content-Range"), "bytes */" + std::to_string(all.size()));
  for (const char* malformed : {"bytes=9-1", "bytes=x", "lines=1-2", "bytes=0-1,4-5"}) {
    r = s.handle(get("/a.swv", malformed));
    EXPECT_EQ(r.status, 200) << malformed;
    EXPECT_EQ(r.length, all.size());
  }
}

TEST_F(ServeFixture, StrongContentEtagAndIfRange) {
  SwvServer s(options());
  const std::string etag = s.handle(get("/a.swv")).header("ETag");
  ASSERT_EQ(etag.rfind("\"sha256:", 0), 0u);
  // Same content, new modification time: same ETag (a content hash, not mtime-size).
  std::filesystem::last_write_time(root / "a.swv", std::filesystem::last_write_time(root / "a.swv") + std::chrono::hours(1));
  EXPECT_EQ(s.handle(get("/a.swv")).header("ETag"), etag);
  HttpRequest r = get("/a.swv", "bytes=0-9");
  r.ifRange = etag;
  EXPECT_EQ(s.handle(r).status, 206);
  r.ifRange = "\"sha256:other\"";
  EXPECT_EQ(s.handle(r).status, 200); // the representation changed: the whole of it
  HttpRequest n = get("/a.swv");
  n.ifNoneMatch = etag;
  EXPECT_EQ(s.handle(n).status, 304);
}

TEST_F(ServeFixture, NothingOutsideTheFolder) {
  SwvServer s(options());
  for (const char* p : {"/../outside.swv", "/%2e%2e/outside.swv", "/.splinewave-roi/x.swv", "//etc/passwd", "/a.swv/..", "/roi/../a.swv"})
    EXPECT_TRUE(s.handle(get(p)).status == 403 || s.handle(get(p)).status == 404) << p;
  EXPECT_EQ(s.handle(get("/../outside.swv")).status, 403);
  EXPECT_EQ(s.handle(get("/link.swv")).status, 404); // a symlink out of the folder
  EXPECT_EQ(s.handle(get("/missing.swv")).status, 404);
  EXPECT_EQ(s.handle(get("/roi-streams/../a.swv")).status, 403);
  HttpRequest post = get("/a.swv");
  post.method = "POST";
  EXPECT_EQ(s.handle(post).status, 405);
}

TEST_F(ServeFixture, CatalogueAndCorsPreflight) {
  SwvServer s(options());
  const HttpResponse c = s.handle(get("/"));
  EXPECT_EQ(c.status, 200);
  EXPECT_NE(c.body.find("\"a.swv\""), std::string::npos);
  EXPECT_EQ(c.body.find("outside"), std::string::npos);
  HttpRequest o = get("/a.swv");
  o.method = "OPTIONS";
  const HttpResponse p = s.handle(o);
  EXPECT_EQ(p.status, 204);
  EXPECT_NE(p.header("Access-Control-Allow-Headers").find("If-Range"), std::string::npos);
}

TEST_F(ServeFixture, RoiRedirectsToAContentAddressedImmutableStream) {
  io::writeGrid(test::wavyGrid(48), (root / "g.raw").string());
  SwvServer s(options());
  HttpRequest r = get("/roi/g.raw");
  r.query = {{"cx", "20"}, {"cy", "20"}, {"rx", "8"}, {"ry", "5"}, {"bpp", "2"}};
  const HttpResponse a = s.handle(r);
  ASSERT_EQ(a.status, 303) << a.body;
  const std::string location = a.header("Location");
  ASSERT_EQ(location.rfind("/roi-streams/g.roi-", 0), 0u);
  r.query = {{"ry", "5"}, {"bpp", "2.0"}, {"cx", "20"}, {"cy", "20"}, {"rx", "8"}}; // same query, other spelling
  EXPECT_EQ(s.handle(r).header("Location"), location);
  const HttpResponse f = s.handle(get(location, "bytes=0-3"));
  EXPECT_EQ(f.status, 206);
  EXPECT_EQ(bodyOf(f), "SWV1");
  EXPECT_NE(f.header("Cache-Control").find("immutable"), std::string::npos);
  r.query = {{"cx", "20"}, {"cy", "20"}, {"rx", "-8"}, {"ry", "5"}};
  const HttpResponse bad = s.handle(r);
  EXPECT_EQ(bad.status, 400);
  EXPECT_NE(bad.body.find("radii"), std::string::npos);
  r.query = {{"cx", "20"}, {"cy", "20"}, {"cz", "2"}, {"rx", "8"}, {"ry", "5"}, {"rz", "1"}};
  EXPECT_EQ(s.handle(r).status, 400); // a 3-D region for an image
  EXPECT_EQ(s.handle(get("/roi/none.raw")).status, 400); // no parameters
  HttpRequest missing = get("/roi/none.raw");
  missing.query = {{"cx", "1"}, {"cy", "1"}, {"rx", "1"}, {"ry", "1"}};
  EXPECT_EQ(s.handle(missing).status, 404);
}

TEST_F(ServeFixture, IdenticalConcurrentRoiRequestsCompressOnceAndAFullQueueAnswers429) {
  io::writeGrid(test::wavyGrid(384), (root / "big.raw").string());
  SwvServer s(options(1));
  auto ask = [&](const std::string& cx) {
    HttpRequest r = get("/roi/big.raw");
    r.query = {{"cx", cx}, {"cy", "100"}, {"rx", "30"}, {"ry", "20"}, {"psnr", "45"}};
    return r;
  };
  auto first = std::async(std::launch::async, [&] { return s.handle(ask("100")).header("Location"); });
  for (int i = 0; i < 2000 && s.roiService().jobs() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(s.roiService().jobs(), 1u);
  auto same = std::async(std::launch::async, [&] { return s.handle(ask("100")).header("Location"); });
  // While that compression runs (a PSNR search on 384 x 384 samples), another region finds the
  // queue full.
  const int other = s.handle(ask("101")).status;
  const bool stillRunning = first.wait_for(std::chrono::milliseconds(0)) != std::future_status::ready;
  const std::string a = first.get(), b = same.get();
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  if (stillRunning) EXPECT_EQ(other, 429);
  else EXPECT_TRUE(other == 429 || other == 303) << other;
  EXPECT_EQ(s.roiService().compressions(), other == 429 ? 1u : 2u); // the identical requests shared one
  std::size_t stored = 0;
  for (const auto& e : std::filesystem::directory_iterator(root.parent_path() / "cache")) stored += e.path().extension() == ".swv";
  EXPECT_EQ(stored, s.roiService().compressions());
}

} // namespace
} // namespace splinewave::net
