// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// A small HTTP fault proxy for tests, on 127.0.0.1 only: forwards each request (one per
// connection, `Connection: close`) to an upstream server on 127.0.0.1 and damages the next
// `times` responses: truncate the body after N bytes, reset the connection (RST) after N bytes,
// stall after N bytes, flip the bits of body byte N, rewrite Content-Range (shifted by one byte)
// or replace the ETag. Every
// socket has a receive timeout and every stall is bounded, so the proxy always stops.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace splinewave::test {

class FaultProxy {
public:
  enum class Kind { None, Truncate, Reset, Stall, RewriteContentRange, RewriteEtag, Corrupt };

  explicit FaultProxy(std::uint16_t upstreamPort) : m_upstream(upstreamPort) {
    m_listen = ::socket(AF_INET, SOCK_STREAM, 0);
    int one = 1;
    ::setsockopt(m_listen, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    if (::bind(m_listen, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(m_listen, 64) != 0) throw std::runtime_error("proxy: bind");
    socklen_t len = sizeof a;
    ::getsockname(m_listen, reinterpret_cast<sockaddr*>(&a), &len);
    m_port = ntohs(a.sin_port);
    m_accept = std::thread([this] { acceptLoop(); });
  }
  ~FaultProxy() {
    m_stop = true;
    ::shutdown(m_listen, SHUT_RDWR);
    ::close(m_listen);
    m_accept.join();
    std::lock_guard lock(m_mutex);
    for (auto& t : m_threads) t.join();
  }
  std::uint16_t port() const { return m_port; }
  /// Damages the next \p times responses (−1: all) with \p kind after \p afterBytes body bytes.
  void setFault(Kind kind, std::uint64_t afterBytes = 0, int times = 1, int stallMs = 3000) {
    std::lock_guard lock(m_mutex);
    m_kind = kind;
    m_after = afterBytes;
    m_times = times;
    m_stallMs = stallMs;
  }
  int requests() const { return m_requests; }
  int faultsApplied() const { return m_applied; }

private:
  static void setTimeout(int fd, int ms) {
    timeval tv{ms / 1000, (ms % 1000) * 1000};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  }
  static bool sendAll(int fd, const char* p, std::size_t n) {
    while (n > 0) {
      const ssize_t k = ::send(fd, p, n, MSG_NOSIGNAL);
      if (k <= 0) return false;
      p += k;
      n -= std::size_t(k);
    }
    return true;
  }
  /// Reads until CRLFCRLF; returns the head, leaves extra bytes in \p rest.
  static bool readHead(int fd, std::string& head, std::string& rest) {
    char buf[4096];
    std::string all;
    while (all.find("\r\n\r\n") == std::string::npos) {
      const ssize_t k = ::recv(fd, buf, sizeof buf, 0);
      if (k <= 0 || all.size() > 65536) return false;
      all.append(buf, std::size_t(k));
    }
    const auto e = all.find("\r\n\r\n") + 4;
    head = all.substr(0, e);
    rest = all.substr(e);
    return true;
  }
  static std::string withHeader(std::string head, const std::string& name, const std::string& value) {
    // Drops every `name:` line, adds `name: value` before the blank line.
    std::string out;
    std::size_t pos = 0;
    while (pos < head.size()) {
      const auto e = head.find("\r\n", pos);
      const std::string line = head.substr(pos, e - pos);
      pos = e + 2;
      if (line.empty()) break;
      if (line.size() > name.size() && strncasecmp(line.c_str(), name.c_str(), name.size()) == 0 && line[name.size()] == ':') continue;
      out += line + "\r\n";
    }
    if (!value.empty()) out += name + ": " + value + "\r\n";
    return out + "\r\n";
  }
  static std::string headerValue(const std::string& head, const std::string& name) {
    std::size_t pos = 0;
    while ((pos = head.find("\r\n", pos)) != std::string::npos) {
      pos += 2;
      if (strncasecmp(head.c_str() + pos, (name + ":").c_str(), name.size() + 1) == 0) {
        const auto e = head.find("\r\n", pos);
        std::string v = head.substr(pos + name.size() + 1, e - pos - name.size() - 1);
        while (!v.empty() && v.front() == ' ') v.erase(v.begin());
        return v;
      }
    }
    return "";
  }

  void acceptLoop() {
    while (!m_stop) {
      const int c = ::accept(m_listen, nullptr, nullptr);
      if (c < 0) {
        if (m_stop) return;
        continue;
      }
      std::lock_guard lock(m_mutex);
      m_threads.emplace_back([this, c] { serve(c); });
    }
  }

  void serve(int client) {
    setTimeout(client, 5000);
    std::string head, rest;
    if (!readHead(client, head, rest)) return (void)::close(client);
    ++m_requests;
    const int up = ::socket(AF_INET, SOCK_STREAM, 0);
    setTimeout(up, 5000);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(m_upstream);
    if (::connect(up, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(up);
      ::close(client);
      return;
    }
    const std::string req = withHeader(head, "Connection", "close");
    sendAll(up, req.data(), req.size());
    sendAll(up, rest.data(), rest.size());
    std::string rhead, body;
    if (!readHead(up, rhead, body)) {
      ::close(up);
      ::close(client);
      return;
    }
    Kind kind = Kind::None;
    std::uint64_t after = 0;
    int stallMs = 0;
    {
      std::lock_guard lock(m_mutex);
      if (m_times != 0 && m_kind != Kind::None) {
        kind = m_kind;
        after = m_after;
        stallMs = m_stallMs;
        if (m_times > 0) --m_times;
        ++m_applied;
      }
    }
    rhead = withHeader(rhead, "Connection", "close");
    if (kind == Kind::RewriteContentRange) {
      const std::string cr = headerValue(rhead, "Content-Range");
      unsigned long long f = 0, l = 0, t = 0;
      if (std::sscanf(cr.c_str(), "bytes %llu-%llu/%llu", &f, &l, &t) == 3)
        rhead = withHeader(rhead, "Content-Range", "bytes " + std::to_string(f + 1) + "-" + std::to_string(l + 1) + "/" + std::to_string(t));
    } else if (kind == Kind::RewriteEtag) {
      rhead = withHeader(rhead, "ETag", "\"replaced-" + std::to_string(m_applied.load()) + "\"");
    }
    sendAll(client, rhead.data(), rhead.size());
    const bool cut = kind == Kind::Truncate || kind == Kind::Reset || kind == Kind::Stall;
    std::uint64_t sent = 0;
    std::string flipped;
    auto forward = [&](const char* p, std::size_t n) {
      if (kind == Kind::Corrupt && after >= sent && after < sent + n) {
        flipped.assign(p, n);
        flipped[std::size_t(after - sent)] = char(~flipped[std::size_t(after - sent)]);
        p = flipped.data();
      }
      if (cut && sent + n > after) n = std::size_t(after - sent);
      if (n && !sendAll(client, p, n)) return false;
      sent += n;
      return !(cut && sent >= after);
    };
    bool more = forward(body.data(), body.size());
    char buf[16384];
    while (more) {
      const ssize_t k = ::recv(up, buf, sizeof buf, 0);
      if (k <= 0) break;
      more = forward(buf, std::size_t(k));
    }
    if (kind == Kind::Stall && !m_stop) std::this_thread::sleep_for(std::chrono::milliseconds(stallMs));
    if (kind == Kind::Reset) {
      linger lg{1, 0};
      ::setsockopt(client, SOL_SOCKET, SO_LINGER, &lg, sizeof lg);
    }
    ::close(up);
    ::close(client);
  }

  std::uint16_t m_upstream, m_port = 0;
  int m_listen = -1;
  std::atomic<bool> m_stop{false};
  std::thread m_accept;
  std::mutex m_mutex;
  std::vector<std::thread> m_threads;
  Kind m_kind = Kind::None;
  std::uint64_t m_after = 0;
  int m_times = 0, m_stallMs = 3000;
  std::atomic<int> m_requests{0}, m_applied{0};
};

} // namespace splinewave::test
