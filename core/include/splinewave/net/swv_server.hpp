// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// `splinewave serve DIR`: the server of paper §1 Fig. 2 over HTTP/1.1 (libmicrohttpd, one
/// thread per connection). Routes:
///   GET /                 JSON catalogue of the folder's .swv streams and grids
///   GET /NAME.swv         the stream, with single and suffix ranges (206), If-Range, 416 with
///                         `Content-Range: bytes */N`, a content-hash strong ETag, CORS headers,
///                         never Content-Encoding
///   GET /roi/NAME?cx=..   a stream compressed for a region of interest (roi_query.hpp) → 303 to
///   GET /roi-streams/F    the stored, content-addressed result (Cache-Control: immutable)
///   OPTIONS *             CORS preflight
/// Nothing outside DIR is ever served (request_path.hpp); request line and headers are limited
/// to 16 KiB, idle connections time out, the number of connections is bounded.
#include "splinewave/net/content_etag.hpp"
#include "splinewave/net/roi_service.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace splinewave::net {

struct ServeOptions {
  std::string dir;                       ///< the served folder
  std::string bind = "127.0.0.1";        ///< IPv4 or IPv6 literal
  int port = 8080;                       ///< 0 = any free port (see SwvServer::port())
  std::string cacheDir;                  ///< ROI results ("" = DIR/.splinewave-roi)
  std::size_t maxJobs = 4;               ///< distinct ROI compressions queued or running
  int roiWorkers = 1;
  unsigned connectionTimeoutS = 30;      ///< idle connection (slow client) timeout
  unsigned maxConnections = 256;
  std::size_t requestMemoryLimit = 16 * 1024; ///< request line + headers per connection
};

/// A request as the router sees it (path percent-decoded, query split and decoded).
struct HttpRequest {
  std::string method, path;
  std::string range, ifRange, ifNoneMatch; ///< header values ("" = absent)
  std::vector<std::pair<std::string, std::string>> query;
};

/// A response: a text body, or \p length bytes of an open file from \p offset.
struct HttpResponse {
  int status = 500;
  std::vector<std::pair<std::string, std::string>> headers;
  std::string body;
  int fd = -1; ///< owned: closed by the destructor unless released
  std::uint64_t offset = 0, length = 0;

  HttpResponse() = default;
  HttpResponse(HttpResponse&& o) noexcept;
  HttpResponse& operator=(HttpResponse&& o) noexcept;
  ~HttpResponse();
  /// The header \p name's value ("" if absent; case-sensitive as set by the router).
  std::string header(const std::string& name) const;
};

class SwvServer {
public:
  /// Checks that \p options.dir is a folder; throws FileError otherwise.
  explicit SwvServer(ServeOptions options);
  ~SwvServer();
  SwvServer(const SwvServer&) = delete;
  SwvServer& operator=(const SwvServer&) = delete;

  /// Starts listening; throws Error naming the address if it cannot bind.
  void start();
  /// The port listened on (after start()).
  std::uint16_t port() const;
  /// Stops listening and closes connections (also done by the destructor).
  void stop();

  /// Routes one request (what the HTTP layer calls; public for tests and the fuzzer).
  HttpResponse handle(const HttpRequest& request);
  /// The region-of-interest jobs (counters for tests and monitoring).
  const RoiService& roiService() const { return *m_roi; }

private:
  HttpResponse serveFile(const HttpRequest& r, const std::filesystem::path& file, bool immutable);
  HttpResponse catalogue();
  HttpResponse roi(const HttpRequest& r, const std::string& name);

  ServeOptions m_options;
  std::filesystem::path m_root, m_cacheDir;
  ContentEtags m_etags;
  std::unique_ptr<RoiService> m_roi;
  void* m_daemon = nullptr;
  std::uint16_t m_port = 0;
};

} // namespace splinewave::net
