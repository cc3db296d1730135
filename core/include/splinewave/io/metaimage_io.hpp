// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// MetaImage (ITK / VTK): `.mha` (header and data in one file) and `.mhd` (header with a
/// detached ElementDataFile), read and written here. Read: ObjectType Image, NDims, DimSize,
/// ElementType MET_CHAR … MET_DOUBLE (not 64-bit integers), ElementNumberOfChannels 1,
/// ElementSpacing, Offset (or Position / Origin), TransformMatrix (or Rotation / Orientation),
/// BinaryDataByteOrderMSB / ElementByteOrderMSB, CompressedData (zlib), HeaderSize (−1: data at
/// the end of the file), ElementDataFile LOCAL or one file name. Coordinates are LPS as ITK
/// writes them; 3-D images set Grid::medical from the index → RAS affine (medical_affine.hpp),
/// so orientation carries into NIfTI. Write: `.mha` with zlib-compressed data, `.mhd` with raw
/// data in NAME.raw; little endian; a slope/intercept (MetaImage has none) is applied and the
/// values stored in a type that holds them.
#include "splinewave/grid/grid.hpp"

#include <string>

namespace splinewave::io {

/// Reads a .mha or .mhd file. NaN samples are flagged in Grid::noData. Throws FileError naming
/// the file and, for a bad header, the line and field.
grid::Grid readMetaImage(const std::string& path);

/// Writes \p g as described above (atomic; the .mhd's data file first). Throws FileError.
void writeMetaImage(const grid::Grid& g, const std::string& path);

} // namespace splinewave::io
