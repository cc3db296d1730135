// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Whole-file reads and atomic writes of byte buffers.
#include <cstdint>
#include <string>
#include <vector>

namespace splinewave::util {

/// Reads all of \p path. Throws FileError ("file not found", "is a directory", "cannot open").
std::vector<std::uint8_t> readFileBytes(const std::string& path);

/// Writes \p bytes to \p path atomically (temporary + rename, umask permissions). Throws FileError.
void writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes);

} // namespace splinewave::util
