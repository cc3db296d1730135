// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A .swv stream read over HTTP(S) by byte ranges (libcurl multi interface), fed to the
/// progressive decoder as the bytes arrive (paper §1 Fig. 2: client and server; §3.2: the
/// stream progresses channel by channel). The first request asks for the first 64 KiB, which
/// holds the header and channel index of every stream seen so far (one more request only if the
/// index is longer); the channels then come by `Range` requests, adjacent channels merged into
/// a few requests in flight, never one per small piece. Works against any static server, CDN or
/// object store: a host that ignores Range (200) is read progressively, a wrong Content-Range,
/// a 416, a short body or a reset is retried from the last byte received intact (a channel
/// whose CRC fails is fetched again from its start), and an object replaced mid-read (new
/// ETag / Last-Modified, sent back with If-Range) is never mixed: the read restarts from the
/// header or stops with an error naming the URL and byte offset.
#include "splinewave/error.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace splinewave::net {

/// A remote read failed; what() starts with the URL and names the byte offset.
class NetError : public FileError {
public:
  NetError(const std::string& url, const std::string& problem) : FileError(url, problem) {}
};
/// The read was cancelled (RemoteOptions::cancel became true).
class Cancelled : public NetError {
public:
  using NetError::NetError;
};

/// What happens when the object changes while it is read.
enum class ChangePolicy { Restart, Stop };

struct RemoteOptions {
  std::size_t speculativeBytes = 64 * 1024; ///< first request: bytes 0 … this − 1
  int maxInFlight = 4;                      ///< concurrent range requests
  std::uint64_t minRequestBytes = 256 * 1024; ///< adjacent channels are merged up to at least this
  std::uint64_t maxRequestBytes = 8 << 20;  ///< a longer run is split (cheaper retries, CDN limits)
  int maxRetries = 5;                       ///< per open()/fetch() call, over all requests
  int retryDelayMs = 100;                   ///< first back-off, doubled per retry (capped at 2 s)
  ChangePolicy onChange = ChangePolicy::Restart;
  int maxRestarts = 1;                      ///< with Restart: then stop
  long connectTimeoutMs = 10000;
  long stallTimeoutMs = 30000;              ///< a request that delivers no byte for this long is retried
  long totalTimeoutMs = 0;                  ///< per open()/fetch(); 0 = none
  std::string cacheDir;                     ///< on-disk cache of fetched channels ("" = none)
  const std::atomic<bool>* cancel = nullptr; ///< set to true (any thread) to stop with Cancelled
  bool verifyTls = true;
};

/// Progress handed to the fetch callback after every chunk that reached the decoder.
struct FetchProgress {
  std::uint64_t bytesReceived = 0;  ///< contiguous bytes of the object held so far
  std::uint64_t bytesWanted = 0;    ///< bytes needed for the channels asked
  std::size_t channelsDecoded = 0;
  std::size_t channelsWanted = 0;
};

struct RemoteStats {
  std::uint64_t bytesReceived = 0;   ///< body bytes that came over the network (all requests)
  std::uint64_t bytesFromCache = 0;
  std::size_t requests = 0;          ///< HTTP requests issued (retries included)
  std::size_t retries = 0, restarts = 0;
  bool rangesIgnored = false;        ///< the server answered 200 to a range request
  double headerMs = 0;               ///< from open() to the parsed header + index
  std::vector<double> channelArrivalMs; ///< per decoded channel, from open()
};

/// A remote .swv stream. Not thread-safe (one thread drives it; cancel from any thread).
class RemoteStream {
public:
  RemoteStream();
  ~RemoteStream();
  RemoteStream(const RemoteStream&) = delete;
  RemoteStream& operator=(const RemoteStream&) = delete;

  /// Fetches the header and channel index of \p url (http:// or https://). Throws NetError
  /// (URL, HTTP status or transport error, byte offset) or Cancelled.
  void open(const std::string& url, const RemoteOptions& options = {});

  /// Header and index (after open()).
  const stream::StreamHeader& header() const;
  /// The progressive decoder holding everything received so far.
  const stream::StreamDecoder& decoder() const;
  /// Object size in bytes (after open()).
  std::uint64_t objectSize() const;

  /// Fetches the first \p channels channels (0 = all, constraints section included), calling
  /// \p onBytes after each chunk that reached the decoder (from this thread). Returns when the
  /// decoder holds them. Throws NetError / Cancelled.
  void fetch(std::size_t channels, const std::function<void(const FetchProgress&)>& onBytes = {});

  /// The contiguous prefix of the object received so far.
  const std::vector<std::uint8_t>& bytes() const;
  const RemoteStats& stats() const;
  const std::string& url() const;

  struct Impl; ///< opaque (libcurl state)

private:
  std::unique_ptr<Impl> m_impl;
};

/// True for http:// and https:// URLs (case-insensitive scheme).
bool isUrl(std::string_view path);

/// Reads the bytes of \p url needed for its first \p channels channels (0 = the whole stream):
/// header + index, mask and those channels, each CRC-checked (the result may run a little past
/// them: the speculative first request). Throws NetError naming the URL and byte offset.
std::vector<std::uint8_t> readStream(const std::string& url, std::size_t channels, const RemoteOptions& options = {});

} // namespace splinewave::net
