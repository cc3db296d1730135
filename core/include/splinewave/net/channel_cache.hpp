// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The client's optional on-disk cache of fetched channels: per URL one file holding the
/// object's strong validator, its size and the verified prefix (header, index and the complete
/// channels fetched so far). An entry is used only when the server confirms the validator
/// (If-Range), so a replaced object is never mixed with cached bytes.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace splinewave::net {

struct CachedPrefix {
  std::string validator;            ///< as sent by the server (ETag or Last-Modified)
  std::uint64_t objectSize = 0;
  std::vector<std::uint8_t> bytes;  ///< the object's first bytes.size() bytes
};

/// Reads the entry for \p url from \p dir; nullopt if absent or unreadable (a damaged entry is
/// ignored, never trusted: the stream decoder verifies every byte again).
std::optional<CachedPrefix> loadCachedPrefix(const std::string& dir, const std::string& url);

/// Stores \p prefix for \p url in \p dir (created if missing), atomically; a failure to write
/// the cache is not an error of the read (returns false).
bool storeCachedPrefix(const std::string& dir, const std::string& url, const CachedPrefix& prefix);

/// The entry's file name in \p dir (SHA-256 of the URL).
std::string cachedPrefixPath(const std::string& dir, const std::string& url);

} // namespace splinewave::net
