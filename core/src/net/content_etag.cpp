// SPDX-License-Identifier: AGPL-3.0-or-later
// Content-hash ETags of served files (RFC 9110 §8.8.3 strong validators).
#include "splinewave/net/content_etag.hpp"

#include "splinewave/error.hpp"

#include <openssl/evp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <ctime>
#include <memory>
#include <vector>

namespace splinewave::net {

namespace {

std::string httpDate(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%a, %d %b %Y %H:%M:%S GMT", &tm);
  return buf;
}

std::string hashFd(int fd, std::uint64_t size) {
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) throw Error("SHA-256 init failed (OpenSSL)");
  std::vector<unsigned char> buf(1 << 16);
  std::uint64_t off = 0;
  while (off < size) {
    const ssize_t n = ::pread(fd, buf.data(), buf.size(), off_t(off));
    if (n <= 0) throw Error("cannot read a served file at byte offset " + std::to_string(off));
    EVP_DigestUpdate(ctx.get(), buf.data(), std::size_t(n));
    off += std::uint64_t(n);
  }
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_DigestFinal_ex(ctx.get(), digest, &len);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < 16 && i < len; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

} // namespace

FileVersion ContentEtags::of(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) throw Error("not a regular file");
  const auto key = std::make_tuple(std::uint64_t(st.st_dev), std::uint64_t(st.st_ino), std::uint64_t(st.st_size),
                                   std::int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec);
  FileVersion v;
  v.size = std::uint64_t(st.st_size);
  v.lastModified = httpDate(st.st_mtim.tv_sec);
  {
    std::lock_guard lock(m_mutex);
    if (auto it = m_hashes.find(key); it != m_hashes.end()) {
      v.etag = it->second;
      return v;
    }
  }
  v.etag = "\"sha256:" + hashFd(fd, v.size) + "\"";
  struct stat after {};
  if (::fstat(fd, &after) != 0 || after.st_size != st.st_size || after.st_mtim.tv_sec != st.st_mtim.tv_sec ||
      after.st_mtim.tv_nsec != st.st_mtim.tv_nsec)
    return v; // written while hashed: not remembered (the next request hashes the new version)
  std::lock_guard lock(m_mutex);
  if (m_hashes.size() > 4096) m_hashes.clear(); // bounded: versions of replaced files go away
  m_hashes[key] = v.etag;
  return v;
}

} // namespace splinewave::net
