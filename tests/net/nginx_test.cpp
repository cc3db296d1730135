// SPDX-License-Identifier: AGPL-3.0-or-later
// The range-reading client against a real nginx on 127.0.0.1 (CTest fixture nginx, see
// nginx_fixture.sh): bit-for-bit equality with local decoding, the bytes nginx really sent
// (its access log), a limit_rate link, max_ranges 0 (200 instead of 206), a file replaced
// while it is read, and a reset through the fault proxy.
#include "net/fault_proxy.hpp"
#include "splinewave/net/remote_stream.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

namespace splinewave::net {
namespace {

const std::filesystem::path kWork = SPLINEWAVE_NET_WORK;

std::vector<std::uint8_t> readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

std::uint16_t nginxPort() {
  std::ifstream in(kWork / "server" / "port");
  int port = 0;
  in >> port;
  return std::uint16_t(port);
}

std::string base() { return "http://127.0.0.1:" + std::to_string(nginxPort()); }

RemoteOptions quick() {
  RemoteOptions o;
  o.retryDelayMs = 10;
  o.stallTimeoutMs = 2000;
  o.totalTimeoutMs = 60000;
  return o;
}

/// Access-log lines ("URI STATUS BYTES \"RANGE\"") written after \p from bytes of the log;
/// waits (bounded) until \p expected lines are there — nginx logs a request when it finishes.
std::vector<std::string> logLinesAfter(std::uintmax_t from, std::size_t expected) {
  std::vector<std::string> lines;
  for (int i = 0; i < 200; ++i) {
    lines.clear();
    std::ifstream in(kWork / "server" / "access.log");
    in.seekg(std::streamoff(from));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    if (lines.size() >= expected) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return lines;
}

std::uint64_t bytesSent(const std::vector<std::string>& lines) {
  std::uint64_t sum = 0;
  for (const auto& l : lines) {
    std::istringstream s(l);
    std::string uri;
    int status = 0;
    std::uint64_t bytes = 0;
    s >> uri >> status >> bytes;
    sum += bytes;
  }
  return sum;
}

std::uintmax_t logSize() {
  std::error_code ec;
  const auto n = std::filesystem::file_size(kWork / "server" / "access.log", ec);
  return ec ? 0 : n;
}

std::uint64_t endOfChannel(const stream::StreamHeader& h, std::size_t k) { return h.channels[k - 1].offset + h.channels[k - 1].length; }

TEST(Nginx, UrlDecodeEqualsLocalDecodeBitForBitAndOnlyTheBytesNeededAreSent) {
  for (const char* name : {"dem.swv", "synth.swv"}) {
    const std::vector<std::uint8_t> file = readFile(kWork / "data" / name);
    stream::StreamDecoder local;
    local.feed(file);
    ASSERT_TRUE(local.complete()) << name;
    const std::size_t channels = local.header().channels.size();
    for (std::size_t k : {std::size_t(0), std::size_t(2), channels - 1}) {
      const auto before = logSize();
      RemoteStream r;
      r.open(base() + "/" + name, quick());
      r.fetch(k);
      const std::size_t used = k == 0 ? channels : k;
      ASSERT_GE(r.decoder().channelsDecoded(), used);
      const grid::Grid a = r.decoder().grid(used), b = local.grid(used);
      EXPECT_EQ(a.dims, b.dims);
      EXPECT_EQ(a.values, b.values) << name << " channels " << k; // bit for bit
      const std::uint64_t needed = k == 0 ? file.size() : endOfChannel(local.header(), k);
      const std::uint64_t expected = std::min<std::uint64_t>(file.size(), std::max<std::uint64_t>(65536, needed));
      const auto lines = logLinesAfter(before, r.stats().requests);
      EXPECT_EQ(lines.size(), r.stats().requests);
      EXPECT_EQ(bytesSent(lines), expected) << name << " channels " << k;
      EXPECT_EQ(r.stats().bytesReceived, expected);
    }
  }
}

TEST(Nginx, SlowLinkDeliversTheChannelsInOrderAsTheyArrive) {
  const std::vector<std::uint8_t> file = readFile(kWork / "data" / "synth.swv");
  RemoteStream r;
  r.open(base() + "/slow/synth.swv", quick());
  std::vector<std::size_t> seen;
  r.fetch(0, [&](const FetchProgress& p) {
    if (seen.empty() || seen.back() != p.channelsDecoded) seen.push_back(p.channelsDecoded);
  });
  EXPECT_EQ(r.bytes(), file);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GE(seen.size(), 3u); // the picture refined several times during the read, not once at the end
  const auto& t = r.stats().channelArrivalMs;
  ASSERT_EQ(t.size(), r.header().channels.size());
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
  EXPECT_LT(t.front(), t.back());
}

TEST(Nginx, MaxRangesZeroAnswers200AndTheStreamIsReadProgressively) {
  const std::vector<std::uint8_t> file = readFile(kWork / "data" / "synth.swv");
  RemoteStream r;
  r.open(base() + "/norange/synth.swv", quick());
  r.fetch(0);
  EXPECT_TRUE(r.stats().rangesIgnored);
  EXPECT_EQ(r.bytes(), file);
  EXPECT_EQ(r.stats().requests, 1u); // the one 200 response brought everything
  RemoteStream prefix;
  prefix.open(base() + "/norange/synth.swv", quick());
  prefix.fetch(3);
  EXPECT_GE(prefix.decoder().channelsDecoded(), 3u);
}

/// Reads a copy of synth.swv over the slow link and replaces it by dem.swv (another size, so
/// another nginx ETag) once 40 KB arrived.
void readWhileReplaced(RemoteStream& r, ChangePolicy policy) {
  const auto data = kWork / "data";
  std::filesystem::copy_file(data / "synth.swv", data / "replaced.swv", std::filesystem::copy_options::overwrite_existing);
  RemoteOptions o = quick();
  o.onChange = policy;
  o.speculativeBytes = 4096;
  o.maxInFlight = 1;
  o.minRequestBytes = o.maxRequestBytes = 16 * 1024; // several requests, each with If-Range
  r.open(base() + "/slow/replaced.swv", o);
  bool replaced = false;
  r.fetch(0, [&](const FetchProgress& p) {
    if (!replaced && p.bytesReceived > 40000) {
      std::filesystem::copy_file(data / "dem.swv", data / "replaced.swv.tmp", std::filesystem::copy_options::overwrite_existing);
      std::filesystem::rename(data / "replaced.swv.tmp", data / "replaced.swv");
      replaced = true;
    }
  });
}

TEST(Nginx, AFileReplacedMidReadRestartsFromTheHeaderNeverMixed) {
  RemoteStream r;
  readWhileReplaced(r, ChangePolicy::Restart);
  EXPECT_EQ(r.stats().restarts, 1u);
  EXPECT_EQ(r.bytes(), readFile(kWork / "data" / "dem.swv"));
}

TEST(Nginx, AFileReplacedMidReadStopsClearlyWhenAskedTo) {
  RemoteStream r;
  try {
    readWhileReplaced(r, ChangePolicy::Stop);
    FAIL() << "no error";
  } catch (const NetError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("changed"), std::string::npos) << m;
    EXPECT_NE(m.find("byte offset"), std::string::npos) << m;
  }
}

TEST(Nginx, AResetThroughTheFaultProxyResumes) {
  const std::vector<std::uint8_t> file = readFile(kWork / "data" / "synth.swv");
  test::FaultProxy proxy(nginxPort());
  RemoteStream r;
  r.open("http://127.0.0.1:" + std::to_string(proxy.port()) + "/synth.swv", quick());
  proxy.setFault(test::FaultProxy::Kind::Reset, 100000, 1);
  r.fetch(0);
  EXPECT_EQ(r.bytes(), file);
  EXPECT_EQ(r.stats().retries, 1u);
}

} // namespace
} // namespace splinewave::net
