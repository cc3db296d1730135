// SPDX-License-Identifier: AGPL-3.0-or-later
// Whole-file reads and atomic writes (temporary + rename).
#include "splinewave/util/file_bytes.hpp"

#include "splinewave/error.hpp"
#include "splinewave/util/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>

namespace splinewave::util {

std::vector<std::uint8_t> readFileBytes(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError(path, "file not found");
  if (std::filesystem::is_directory(path, ec)) throw FileError(path, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  const std::streamoff size = in.tellg();
  if (size < 0) throw FileError(path, "cannot determine the file size");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) throw FileError(path, "read error");
  return bytes;
}

void writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  util::AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary | std::ios::trunc);
    if (!out) throw FileError(path, std::string("cannot write: ") + std::strerror(errno));
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    out.flush();
    if (!out) throw FileError(path, "write error (disk full?)");
  }
  // The temporary is created 0600; give the result the usual umask-based permissions.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  std::error_code ec;
  std::filesystem::permissions(file.tempPath(), std::filesystem::perms(0666 & ~mask), ec);
  file.commit();
}

} // namespace splinewave::util
