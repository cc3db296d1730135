// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Strong ETags of served files: the SHA-256 of the content (a true strong validator, unlike
/// nginx's mtime-size or S3's upload-dependent ETag), computed once per file version — keyed by
/// device, inode, size and modification time — and then remembered.
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

namespace splinewave::net {

struct FileVersion {
  std::uint64_t size = 0;
  std::string etag;         ///< `"sha256:<first 32 hex digits>"`
  std::string lastModified; ///< HTTP-date (RFC 9110 §5.6.7)
};

class ContentEtags {
public:
  /// The version of the open regular file \p fd (read with pread; the file position is not
  /// used). Throws Error if the file cannot be read. Thread-safe.
  FileVersion of(int fd);

private:
  std::mutex m_mutex;
  std::map<std::tuple<std::uint64_t, std::uint64_t, std::uint64_t, std::int64_t>, std::string> m_hashes;
};

} // namespace splinewave::net
