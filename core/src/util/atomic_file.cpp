// SPDX-License-Identifier: AGPL-3.0-or-later
// Temporary file + rename (see atomic_file.hpp).
#include "splinewave/util/atomic_file.hpp"

#include "splinewave/error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace splinewave::util {

namespace {
/// The process umask, read without changing it (Linux /proc; 022 if unavailable).
mode_t processUmask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("Umask:", 0) == 0) return mode_t(std::stoul(line.substr(6), nullptr, 8));
  return 022;
}
} // namespace

AtomicFile::AtomicFile(std::string targetPath, const std::string& suffix)
    : m_targetPath(std::move(targetPath)) {
  std::string pattern = m_targetPath + ".tmp-XXXXXX" + suffix;
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  const int fd = mkstemps(buf.data(), int(suffix.size()));
  if (fd < 0)
    throw FileError(m_targetPath, std::string("cannot create a temporary file next to it: ") +
                                      std::strerror(errno));
  ::close(fd);
  m_tempPath.assign(buf.data());
}

AtomicFile::~AtomicFile() {
  if (!m_committed && !m_tempPath.empty()) std::remove(m_tempPath.c_str());
}

void AtomicFile::commit() {
  // mkstemp creates 0600; give the result the mode a plain create would (or the replaced
  // file's mode), so atomic saves do not change who can read the user's files.
  struct stat existing;
  const mode_t mode = ::stat(m_targetPath.c_str(), &existing) == 0 ? (existing.st_mode & 07777) : (0666 & ~processUmask());
  ::chmod(m_tempPath.c_str(), mode);
  if (std::rename(m_tempPath.c_str(), m_targetPath.c_str()) != 0)
    throw FileError(m_targetPath, std::string("cannot rename the temporary file into place: ") +
                                      std::strerror(errno));
  m_committed = true;
}

void writeFileAtomically(const std::string& path, std::initializer_list<std::string_view> parts) {
  AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary);
    for (std::string_view part : parts) out.write(part.data(), static_cast<std::streamsize>(part.size()));
    out.close();
    if (!out) throw FileError(path, "write failed (disk full?)");
  }
  file.commit();
}

} // namespace splinewave::util
