// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Atomic file replacement: write to a unique temporary next to the target, then rename it over
/// the target, so a reader never sees a half-written file and a failed write leaves the old one.
#include <initializer_list>
#include <string>
#include <string_view>

namespace splinewave::util {

/// A temporary file `PATH.tmp-XXXXXX[suffix]` in the target's directory. The constructor creates
/// it (empty, so the name is reserved); commit() renames it to the target; the destructor removes
/// it if commit() was not reached. Throws FileError (naming the target) when the temporary cannot
/// be created or renamed.
class AtomicFile {
public:
  /// \p suffix is appended after the random part (e.g. ".nii.gz" for libraries that pick the
  /// format from the extension).
  explicit AtomicFile(std::string targetPath, const std::string& suffix = "");
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Where to write the content.
  const std::string& tempPath() const { return m_tempPath; }
  /// The final name.
  const std::string& targetPath() const { return m_targetPath; }
  /// Renames the temporary over the target (std::rename). Throws FileError on failure.
  void commit();

private:
  std::string m_targetPath;
  std::string m_tempPath;
  bool m_committed = false;
};

/// Writes the concatenation of \p parts to \p path atomically (an AtomicFile, then commit).
/// Throws FileError naming \p path when it cannot be written.
void writeFileAtomically(const std::string& path, std::initializer_list<std::string_view> parts);

} // namespace splinewave::util
