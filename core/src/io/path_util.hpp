// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// File-name helpers shared by the readers and writers (internal to core/src/io).
#include <string>

namespace splinewave::io::detail {

/// True if \p s ends with \p suffix (case-sensitive).
inline bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The reader readGrid() chooses for a path (grid_io.cpp): by extension, then by content.
enum class InputFormat { Raw, Dicom, Nifti, Nrrd, MetaImage, Gdal };
/// Throws FileError if \p path does not exist (a raw name is left to its reader).
InputFormat inputFormat(const std::string& path);

} // namespace splinewave::io::detail
