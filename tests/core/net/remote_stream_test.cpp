// SPDX-License-Identifier: AGPL-3.0-or-later
// The range-reading client against `splinewave serve` in-process on 127.0.0.1, directly and
// through a fault proxy (truncation, reset, stall, wrong Content-Range, replaced ETag).
#include "splinewave/net/remote_stream.hpp"

#include "core/net/net_test_streams.hpp"
#include "core/test_data.hpp"
#include "net/fault_proxy.hpp"
#include "splinewave/net/swv_server.hpp"

#include <gtest/gtest.h>

namespace splinewave::net {
namespace {

class RemoteStreamTest : public ::testing::Test {
protected:
  static inline std::vector<std::uint8_t> s_bytes;
  std::filesystem::path root;
  std::unique_ptr<SwvServer> server;

  static void SetUpTestSuite() { s_bytes = test::wavyStream(384); }
  void SetUp() override {
    // One folder per test: ctest runs the tests of this fixture in parallel processes.
    root = test::testOutputPath(std::string("net_remote_unit/") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "/root");
    std::filesystem::remove_all(root.parent_path());
    std::filesystem::create_directories(root);
    test::writeBytes((root / "w.swv").string(), s_bytes);
    ServeOptions o;
    o.dir = root.string();
    o.port = 0;
    server = std::make_unique<SwvServer>(o);
    server->start();
  }
  std::string url(std::uint16_t port) const { return "http://127.0.0.1:" + std::to_string(port) + "/w.swv"; }
  static RemoteOptions quick() {
    RemoteOptions o;
    o.retryDelayMs = 10;
    o.stallTimeoutMs = 1000;
    o.totalTimeoutMs = 60000;
    return o;
  }
  static stream::StreamHeader headerOf(const std::vector<std::uint8_t>& b) {
    stream::StreamHeader h;
    EXPECT_TRUE(stream::parseHeader(b, h).ok);
    return h;
  }
  static std::uint64_t endOfChannel(const stream::StreamHeader& h, std::size_t k) {
    return h.channels[k - 1].offset + h.channels[k - 1].length;
  }
};

TEST_F(RemoteStreamTest, WholeStreamEqualsTheFileWithFewRequests) {
  ASSERT_GT(s_bytes.size(), 128u * 1024);
  RemoteStream r;
  r.open(url(server->port()), quick());
  EXPECT_EQ(r.stats().requests, 1u); // header + index in the speculative first 64 KiB
  std::vector<std::size_t> seen;
  r.fetch(0, [&](const FetchProgress& p) { seen.push_back(p.channelsDecoded); });
  EXPECT_EQ(r.bytes(), s_bytes);
  EXPECT_TRUE(r.decoder().complete());
  EXPECT_LE(r.stats().requests, 1u + 4u); // merged ranges, at most maxInFlight more
  EXPECT_EQ(r.stats().channelArrivalMs.size(), r.header().channels.size());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_TRUE(std::is_sorted(r.stats().channelArrivalMs.begin(), r.stats().channelArrivalMs.end()));
}

TEST_F(RemoteStreamTest, ChannelsKFetchesOnlyTheirBytes) {
  const stream::StreamHeader h = headerOf(s_bytes);
  ASSERT_GE(h.channels.size(), 5u);
  for (std::size_t k : {std::size_t(2), h.channels.size() - 1}) {
    RemoteOptions o = quick();
    o.speculativeBytes = 1024; // smaller than the index needs: one more request for the rest
    RemoteStream r;
    r.open(url(server->port()), o);
    r.fetch(k);
    EXPECT_EQ(r.stats().bytesReceived, std::max<std::uint64_t>(1024, endOfChannel(h, k))) << k;
    EXPECT_GE(r.decoder().channelsDecoded(), k);
    EXPECT_TRUE(std::equal(r.bytes().begin(), r.bytes().end(), s_bytes.begin()));
  }
}

TEST_F(RemoteStreamTest, ALongIndexTakesExactlyOneMoreRequest) {
  RemoteOptions o = quick();
  o.speculativeBytes = 64; // the header alone is longer
  RemoteStream r;
  r.open(url(server->port()), o);
  EXPECT_EQ(r.stats().requests, 2u);
  EXPECT_EQ(r.stats().bytesReceived, r.header().headerSize);
}

TEST_F(RemoteStreamTest, TruncatedResetAndStalledResponsesResume) {
  test::FaultProxy proxy(server->port());
  for (auto kind : {test::FaultProxy::Kind::Truncate, test::FaultProxy::Kind::Reset, test::FaultProxy::Kind::Stall}) {
    RemoteStream r;
    r.open(url(proxy.port()), quick());
    proxy.setFault(kind, 50000, 1, 3000); // the next response breaks off after 50,000 bytes
    r.fetch(0);
    EXPECT_EQ(r.bytes(), s_bytes) << int(kind);
    EXPECT_GE(r.stats().retries, 1u) << int(kind);
  }
}

TEST_F(RemoteStreamTest, AChannelDamagedInTransitIsFetchedAgainFromItsStart) {
  test::FaultProxy proxy(server->port());
  const stream::StreamHeader h = headerOf(s_bytes);
  RemoteOptions o = quick();
  o.speculativeBytes = 1024;
  RemoteStream r;
  r.open(url(proxy.port()), o);
  // The next response starts at byte 1024; damage a byte inside the last channel.
  const std::uint64_t at = h.channels.back().offset + 100 - 1024;
  proxy.setFault(test::FaultProxy::Kind::Corrupt, at, 1);
  r.fetch(0);
  EXPECT_EQ(proxy.faultsApplied(), 1);
  EXPECT_EQ(r.bytes(), s_bytes); // the CRC caught it; the channel came again, intact
  EXPECT_GE(r.stats().retries, 1u);
  EXPECT_TRUE(r.decoder().complete());
  // Damage on every response: a clear error naming the CRC and the offset.
  RemoteStream bad;
  bad.open(url(proxy.port()), o);
  proxy.setFault(test::FaultProxy::Kind::Corrupt, 0, -1);
  try {
    bad.fetch(0);
    FAIL() << "no error";
  } catch (const NetError& e) {
    EXPECT_NE(std::string(e.what()).find("CRC"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("byte offset"), std::string::npos) << e.what();
  }
  proxy.setFault(test::FaultProxy::Kind::None);
}

TEST_F(RemoteStreamTest, AWrongContentRangeOnceIsRetriedAlwaysIsAClearError) {
  test::FaultProxy proxy(server->port());
  {
    RemoteStream r;
    r.open(url(proxy.port()), quick());
    proxy.setFault(test::FaultProxy::Kind::RewriteContentRange, 0, 1);
    r.fetch(0);
    EXPECT_EQ(r.bytes(), s_bytes);
    EXPECT_EQ(r.stats().retries, 1u);
  }
  RemoteStream r;
  r.open(url(proxy.port()), quick());
  proxy.setFault(test::FaultProxy::Kind::RewriteContentRange, 0, -1);
  try {
    r.fetch(0);
    FAIL() << "no error";
  } catch (const NetError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(url(proxy.port()), 0), 0u) << m;
    EXPECT_NE(m.find("byte offset"), std::string::npos) << m;
    EXPECT_NE(m.find("Content-Range"), std::string::npos) << m;
  }
  proxy.setFault(test::FaultProxy::Kind::None);
}

TEST_F(RemoteStreamTest, ANewEtagMidStreamRestartsFromTheHeaderOrStops) {
  test::FaultProxy proxy(server->port());
  {
    RemoteStream r;
    RemoteOptions o = quick();
    o.speculativeBytes = 4096;
    r.open(url(proxy.port()), o);
    proxy.setFault(test::FaultProxy::Kind::RewriteEtag, 0, 1);
    r.fetch(0);
    EXPECT_EQ(r.stats().restarts, 1u);
    EXPECT_EQ(r.bytes(), s_bytes); // never a mix: everything read again after the restart
  }
  RemoteStream r;
  RemoteOptions o = quick();
  o.onChange = ChangePolicy::Stop;
  r.open(url(proxy.port()), o);
  proxy.setFault(test::FaultProxy::Kind::RewriteEtag, 0, 1);
  try {
    r.fetch(0);
    FAIL() << "no error";
  } catch (const NetError& e) {
    EXPECT_NE(std::string(e.what()).find("changed"), std::string::npos) << e.what();
  }
}

TEST_F(RemoteStreamTest, CancelStopsTheRead) {
  std::atomic<bool> cancel{false};
  RemoteOptions o = quick();
  o.cancel = &cancel;
  o.speculativeBytes = 1024;
  RemoteStream r;
  r.open(url(server->port()), o);
  EXPECT_THROW(r.fetch(0, [&](const FetchProgress&) { cancel = true; }), Cancelled);
}

TEST_F(RemoteStreamTest, NotFoundAndNotAStreamAreClearErrors) {
  test::writeBytes((root / "junk.swv").string(), std::vector<std::uint8_t>(100, 'x'));
  const std::string base = "http://127.0.0.1:" + std::to_string(server->port());
  try {
    readStream(base + "/missing.swv", 0, quick());
    FAIL();
  } catch (const NetError& e) {
    EXPECT_NE(std::string(e.what()).find("404"), std::string::npos) << e.what();
  }
  try {
    readStream(base + "/junk.swv", 0, quick());
    FAIL();
  } catch (const NetError& e) {
    EXPECT_NE(std::string(e.what()).find("bad magic"), std::string::npos) << e.what();
  }
}

TEST_F(RemoteStreamTest, CachedChannelsAreReusedOnlyWhileTheValidatorHolds) {
  RemoteOptions o = quick();
  o.cacheDir = (root.parent_path() / "client-cache").string();
  const stream::StreamHeader h = headerOf(s_bytes);
  {
    RemoteStream r;
    r.open(url(server->port()), o);
    r.fetch(h.channels.size() - 1);
  }
  RemoteStream again;
  again.open(url(server->port()), o);
  again.fetch(0);
  EXPECT_EQ(again.bytes(), s_bytes);
  EXPECT_GE(again.stats().bytesFromCache, endOfChannel(h, h.channels.size() - 1));
  EXPECT_LT(again.stats().bytesReceived, s_bytes.size() - endOfChannel(h, h.channels.size() - 1) + 64 * 1024 + 1);
  // Replace the object: the cached prefix must not be mixed with the new bytes.
  const std::vector<std::uint8_t> other = test::wavyStream(384, 22, 99);
  test::writeBytes((root / "w.swv").string(), other);
  RemoteStream fresh;
  fresh.open(url(server->port()), o);
  fresh.fetch(0);
  EXPECT_EQ(fresh.bytes(), other);
  EXPECT_EQ(fresh.stats().restarts, 1u);
}

} // namespace
} // namespace splinewave::net
