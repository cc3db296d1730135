// SPDX-License-Identifier: AGPL-3.0-or-later
// On-disk cache of verified stream prefixes, keyed by URL and strong validator.
#include "splinewave/net/channel_cache.hpp"

#include "splinewave/util/atomic_file.hpp"
#include "splinewave/net/content_hash.hpp"

#include <filesystem>
#include <fstream>

namespace splinewave::net {

namespace {
constexpr const char* kMagic = "SWVCACHE1";
}

std::string cachedPrefixPath(const std::string& dir, const std::string& url) {
  return (std::filesystem::path(dir) / (sha256Hex(url).substr(0, 32) + ".swvcache")).string();
}

std::optional<CachedPrefix> loadCachedPrefix(const std::string& dir, const std::string& url) {
  std::ifstream in(cachedPrefixPath(dir, url), std::ios::binary);
  if (!in) return std::nullopt;
  std::string magic, storedUrl, validator, size, length;
  if (!std::getline(in, magic) || magic != kMagic || !std::getline(in, storedUrl) || storedUrl != url ||
      !std::getline(in, validator) || validator.empty() || !std::getline(in, size) || !std::getline(in, length))
    return std::nullopt;
  CachedPrefix p;
  p.validator = validator;
  try {
    p.objectSize = std::stoull(size);
    const std::uint64_t n = std::stoull(length);
    if (n == 0 || n > p.objectSize || n > (std::uint64_t(1) << 36)) return std::nullopt;
    p.bytes.resize(std::size_t(n));
  } catch (...) {
    return std::nullopt;
  }
  if (!in.read(reinterpret_cast<char*>(p.bytes.data()), std::streamsize(p.bytes.size()))) return std::nullopt;
  return p;
}

bool storeCachedPrefix(const std::string& dir, const std::string& url, const CachedPrefix& prefix) {
  if (prefix.validator.empty() || prefix.bytes.empty() || prefix.validator.find('\n') != std::string::npos ||
      url.find('\n') != std::string::npos)
    return false;
  try {
    std::filesystem::create_directories(dir);
    util::AtomicFile file(cachedPrefixPath(dir, url));
    {
      std::ofstream out(file.tempPath(), std::ios::binary);
      out << kMagic << "\n" << url << "\n" << prefix.validator << "\n" << prefix.objectSize << "\n" << prefix.bytes.size() << "\n";
      out.write(reinterpret_cast<const char*>(prefix.bytes.data()), std::streamsize(prefix.bytes.size()));
      if (!out.flush()) return false;
    }
    file.commit();
    return true;
  } catch (...) {
    return false;
  }
}

} // namespace splinewave::net
