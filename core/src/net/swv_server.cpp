// SPDX-License-Identifier: AGPL-3.0-or-later
// The HTTP server of `splinewave serve` (paper §1 Fig. 2; RFC 9110 ranges §14, conditional
// requests §13, CORS per the Fetch standard). libmicrohttpd does the HTTP/1.1 framing, limits and
// timeouts; the routing, ranges, validators and path checks are ours (fuzzed).
#include "splinewave/net/swv_server.hpp"

#include "splinewave/error.hpp"
#include "splinewave/net/http_range.hpp"
#include "splinewave/net/request_path.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <microhttpd.h>
#include <netinet/in.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstring>

namespace splinewave::net {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void cors(HttpResponse& r) {
  r.headers.emplace_back("Access-Control-Allow-Origin", "*");
  r.headers.emplace_back("Access-Control-Expose-Headers", "Content-Range, Content-Length, ETag, Accept-Ranges, Location");
}

HttpResponse text(int status, const std::string& message) {
  HttpResponse r;
  r.status = status;
  r.body = message + "\n";
  r.headers.emplace_back("Content-Type", "text/plain; charset=utf-8");
  r.headers.emplace_back("Cache-Control", "no-store");
  cors(r);
  return r;
}

constexpr const char* kRoiStreams = "/roi-streams/";

} // namespace

HttpResponse::HttpResponse(HttpResponse&& o) noexcept { *this = std::move(o); }
HttpResponse& HttpResponse::operator=(HttpResponse&& o) noexcept {
  if (this != &o) {
    if (fd >= 0) ::close(fd);
    status = o.status;
    headers = std::move(o.headers);
    body = std::move(o.body);
    fd = o.fd;
    offset = o.offset;
    length = o.length;
    o.fd = -1;
  }
  return *this;
}
HttpResponse::~HttpResponse() {
  if (fd >= 0) ::close(fd);
}
std::string HttpResponse::header(const std::string& name) const {
  for (const auto& [k, v] : headers)
    if (k == name) return v;
  return "";
}

SwvServer::SwvServer(ServeOptions options) : m_options(std::move(options)) {
  std::error_code ec;
  if (!std::filesystem::is_directory(m_options.dir, ec)) throw FileError(m_options.dir, "not a folder");
  m_root = std::filesystem::canonical(m_options.dir, ec);
  m_cacheDir = m_options.cacheDir.empty() ? m_root / ".splinewave-roi" : std::filesystem::path(m_options.cacheDir);
  m_roi = std::make_unique<RoiService>(m_root, m_cacheDir, m_options.maxJobs, m_options.roiWorkers, m_etags);
}

SwvServer::~SwvServer() { stop(); }

HttpResponse SwvServer::handle(const HttpRequest& r) {
  if (r.method == "OPTIONS") {
    HttpResponse o;
    o.status = 204;
    o.headers.emplace_back("Access-Control-Allow-Origin", "*");
    o.headers.emplace_back("Access-Control-Allow-Methods", "GET, HEAD, OPTIONS");
    o.headers.emplace_back("Access-Control-Allow-Headers", "Range, If-Range, If-None-Match");
    o.headers.emplace_back("Access-Control-Max-Age", "86400");
    return o;
  }
  if (r.method != "GET" && r.method != "HEAD") {
    HttpResponse e = text(405, "method not allowed: only GET, HEAD and OPTIONS");
    e.headers.emplace_back("Allow", "GET, HEAD, OPTIONS");
    return e;
  }
  if (r.path == "/" || r.path.empty()) return catalogue();
  if (r.path.rfind("/roi/", 0) == 0) {
    const auto name = safeRelativePath(r.path.substr(4));
    if (!name) return text(403, "forbidden path");
    return roi(r, *name);
  }
  const bool roiStream = r.path.rfind(kRoiStreams, 0) == 0;
  const auto rel = safeRelativePath(roiStream ? r.path.substr(std::strlen(kRoiStreams) - 1) : r.path);
  if (!rel) return text(403, "forbidden path");
  if (!endsWith(*rel, ".swv")) return text(404, "not found (only .swv streams are served)");
  const auto file = resolveInside(roiStream ? m_cacheDir : m_root, *rel);
  if (!file) return text(404, "not found");
  return serveFile(r, *file, roiStream);
}

HttpResponse SwvServer::serveFile(const HttpRequest& r, const std::filesystem::path& file, bool immutable) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return text(404, "not found");
  HttpResponse out;
  out.fd = fd; // closed by out unless handed to the HTTP layer
  FileVersion v;
  try {
    v = m_etags.of(fd);
  } catch (const std::exception&) {
    return text(500, "cannot read the file");
  }
  out.headers.emplace_back("ETag", v.etag);
  out.headers.emplace_back("Last-Modified", v.lastModified);
  out.headers.emplace_back("Accept-Ranges", "bytes");
  out.headers.emplace_back("Content-Type", "application/octet-stream");
  out.headers.emplace_back("Cache-Control", immutable ? "public, max-age=31536000, immutable" : "no-cache");
  cors(out);
  if (!r.ifNoneMatch.empty() && (r.ifNoneMatch == v.etag || trimOws(r.ifNoneMatch) == "*")) {
    out.status = 304;
    ::close(out.fd);
    out.fd = -1;
    return out;
  }
  // If-Range (RFC 9110 §13.1.5): the range applies only to the representation named (strong
  // ETag comparison, or the exact Last-Modified date); otherwise the whole file.
  const bool rangeApplies = r.ifRange.empty() || r.ifRange == v.etag || r.ifRange == v.lastModified;
  const RangeRequest range = rangeApplies ? parseRangeHeader(r.range, v.size) : RangeRequest{};
  switch (range.kind) {
  case RangeKind::Single:
    out.status = 206;
    out.offset = range.first;
    out.length = range.last - range.first + 1;
    out.headers.emplace_back("Content-Range", formatContentRange(range.first, range.last, v.size));
    return out;
  case RangeKind::Unsatisfiable: {
    HttpResponse e = text(416, "range not satisfiable: the file has " + std::to_string(v.size) + " bytes");
    e.headers.emplace_back("Content-Range", "bytes */" + std::to_string(v.size));
    e.headers.emplace_back("ETag", v.etag);
    return e;
  }
  case RangeKind::None:
  case RangeKind::Ignored: break;
  }
  out.status = 200;
  out.offset = 0;
  out.length = v.size;
  return out;
}

HttpResponse SwvServer::catalogue() {
  nlohmann::json streams = nlohmann::json::array(), grids = nlohmann::json::array();
  std::error_code ec;
  std::vector<std::filesystem::directory_entry> entries;
  for (auto it = std::filesystem::directory_iterator(m_root, ec); !ec && it != std::filesystem::directory_iterator(); it.increment(ec))
    entries.push_back(*it);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.path().filename() < b.path().filename(); });
  for (const auto& e : entries) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.' || !resolveInside(m_root, name)) continue;
    std::error_code fe;
    const auto size = std::filesystem::file_size(e.path(), fe);
    if (fe) continue;
    if (endsWith(name, ".swv")) {
      streams.push_back({{"name", name}, {"url", "/" + name}, {"bytes", size}, {"roi", "/roi/" + name}});
    } else {
      for (const char* ext : {".tif", ".tiff", ".nii.gz", ".nii", ".raw", ".asc"})
        if (endsWith(name, ext)) {
          grids.push_back({{"name", name}, {"bytes", size}, {"roi", "/roi/" + name}});
          break;
        }
    }
  }
  HttpResponse r;
  r.status = 200;
  r.body = nlohmann::json{{"streams", streams},
                          {"grids", grids},
                          {"roi_parameters", "cx, cy[, cz], rx, ry[, rz] (sample-index units), angle (degrees), falloff "
                                             "(samples), psnr (dB) or bpp (bits per value)"}}
               .dump(2) +
           "\n";
  r.headers.emplace_back("Content-Type", "application/json");
  r.headers.emplace_back("Cache-Control", "no-cache");
  cors(r);
  return r;
}

HttpResponse SwvServer::roi(const HttpRequest& r, const std::string& name) {
  RoiQuery q;
  try {
    q = parseRoiQuery(r.query);
  } catch (const InvalidArgument& e) {
    return text(400, e.what());
  }
  const RoiResult res = m_roi->request(name, q);
  switch (res.kind) {
  case RoiResult::Kind::Ready: {
    HttpResponse o = text(303, "see " + std::string(kRoiStreams) + res.file);
    o.headers.emplace_back("Location", kRoiStreams + res.file);
    return o;
  }
  case RoiResult::Kind::Busy: {
    HttpResponse o = text(429, res.message);
    o.headers.emplace_back("Retry-After", "2");
    return o;
  }
  case RoiResult::Kind::BadRequest: return text(400, res.message);
  case RoiResult::Kind::NotFound: return text(404, res.message);
  case RoiResult::Kind::Failed: break;
  }
  return text(500, res.message);
}

// ---- libmicrohttpd glue ----------------------------------------------------------------------

namespace {

MHD_Result collectArgument(void* cls, MHD_ValueKind, const char* key, const char* value) {
  auto* args = static_cast<std::vector<std::pair<std::string, std::string>>*>(cls);
  if (args->size() < 64) args->emplace_back(key ? key : "", value ? value : "");
  return MHD_YES;
}

std::string headerValue(MHD_Connection* c, const char* name) {
  const char* v = MHD_lookup_connection_value(c, MHD_HEADER_KIND, name);
  return v ? v : "";
}

MHD_Result accessHandler(void* cls, MHD_Connection* connection, const char* url, const char* method, const char*,
                         const char*, size_t* uploadSize, void** state) {
  static int started;
  if (*state == nullptr) { // headers received; a body (if any) comes next
    *state = &started;
    return MHD_YES;
  }
  auto* server = static_cast<SwvServer*>(cls);
  HttpResponse res;
  if (*uploadSize != 0) {
    *uploadSize = 0; // GET/HEAD carry no body: refuse it
    return MHD_YES;
  }
  HttpRequest req;
  req.method = method ? method : "";
  req.path = url ? url : "";
  req.range = headerValue(connection, MHD_HTTP_HEADER_RANGE);
  req.ifRange = headerValue(connection, MHD_HTTP_HEADER_IF_RANGE);
  req.ifNoneMatch = headerValue(connection, MHD_HTTP_HEADER_IF_NONE_MATCH);
  MHD_get_connection_values(connection, MHD_GET_ARGUMENT_KIND, &collectArgument, &req.query);
  try {
    res = server->handle(req);
  } catch (const std::exception& e) {
    res = HttpResponse{};
    res.status = 500;
    res.body = std::string(e.what()) + "\n";
  }
  MHD_Response* response = nullptr;
  if (res.fd >= 0) {
    response = MHD_create_response_from_fd_at_offset64(res.length, res.fd, res.offset);
    if (response) res.fd = -1; // libmicrohttpd closes it
  } else {
    response = MHD_create_response_from_buffer(res.body.size(), res.body.data(), MHD_RESPMEM_MUST_COPY);
  }
  if (!response) return MHD_NO;
  for (const auto& [k, v] : res.headers) MHD_add_response_header(response, k.c_str(), v.c_str());
  const MHD_Result ok = MHD_queue_response(connection, unsigned(res.status), response);
  MHD_destroy_response(response);
  return ok;
}

} // namespace

void SwvServer::start() {
  if (m_daemon) return;
  sockaddr_in v4{};
  sockaddr_in6 v6{};
  const sockaddr* addr = nullptr;
  unsigned flags = MHD_USE_THREAD_PER_CONNECTION | MHD_USE_INTERNAL_POLLING_THREAD;
  if (inet_pton(AF_INET, m_options.bind.c_str(), &v4.sin_addr) == 1) {
    v4.sin_family = AF_INET;
    v4.sin_port = htons(std::uint16_t(m_options.port));
    addr = reinterpret_cast<const sockaddr*>(&v4);
  } else if (inet_pton(AF_INET6, m_options.bind.c_str(), &v6.sin6_addr) == 1) {
    v6.sin6_family = AF_INET6;
    v6.sin6_port = htons(std::uint16_t(m_options.port));
    addr = reinterpret_cast<const sockaddr*>(&v6);
    flags |= MHD_USE_IPv6;
  } else {
    throw InvalidArgument("--bind: \"" + m_options.bind + "\" is not an IPv4 or IPv6 address");
  }
  if (m_options.port < 0 || m_options.port > 65535) throw InvalidArgument("--port: " + std::to_string(m_options.port) + " is not 0…65535");
  MHD_Daemon* d = MHD_start_daemon(flags, std::uint16_t(m_options.port), nullptr, nullptr, &accessHandler, this,
                                   MHD_OPTION_SOCK_ADDR, addr,
                                   MHD_OPTION_CONNECTION_TIMEOUT, m_options.connectionTimeoutS,
                                   MHD_OPTION_CONNECTION_LIMIT, m_options.maxConnections,
                                   MHD_OPTION_CONNECTION_MEMORY_LIMIT, m_options.requestMemoryLimit,
                                   MHD_OPTION_END);
  if (!d)
    throw Error("serve: cannot listen on " + m_options.bind + ":" + std::to_string(m_options.port) + " (in use, or not allowed)");
  m_daemon = d;
  const MHD_DaemonInfo* info = MHD_get_daemon_info(d, MHD_DAEMON_INFO_BIND_PORT);
  m_port = info ? info->port : std::uint16_t(m_options.port);
}

std::uint16_t SwvServer::port() const { return m_port; }

void SwvServer::stop() {
  if (m_daemon) MHD_stop_daemon(static_cast<MHD_Daemon*>(m_daemon));
  m_daemon = nullptr;
}

} // namespace splinewave::net
