// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// NRRD (teem's "nearly raw raster data", 3D Slicer's own format), read and written here from
/// the NRRD0001–NRRD0005 specification: `.nrrd` (header and data in one file) and `.nhdr`
/// (header with a detached `data file`). Read: every scalar `type` but 64-bit integers,
/// `encoding` raw, gzip and text (ascii), `endian`, `byte skip` (−1 for raw), `line skip`,
/// `space` (anatomical names or `space dimension`), `space directions` (`none` for non-spatial
/// axes after the spatial ones), `space origin`, or the per-axis `spacings` / `axis mins`.
/// Anatomical spaces (RAS, LPS, LAS, scanner-xyz) set Grid::medical from the index → RAS affine
/// (medical_affine.hpp), so orientation carries into NIfTI; other spaces set spacing (direction
/// lengths) and origin only. Write: `.nrrd` gzip-encoded, `.nhdr` with raw data in NAME.raw next
/// to it; rank-3 grids get `space: right-anterior-superior` with directions and origin from
/// indexToWorld(), other ranks `spacings` and `axis mins`. Little endian; a slope/intercept
/// (NRRD has none) is applied and the values stored in a type that holds them.
#include "splinewave/grid/grid.hpp"

#include <string>

namespace splinewave::io {

/// Reads a .nrrd or .nhdr file. NaN samples are flagged in Grid::noData. Throws FileError naming
/// the file and, for a bad header, the line and field (unknown type or encoding, missing
/// required field, sizes not matching the dimension, malformed vectors, missing or short data).
grid::Grid readNrrd(const std::string& path);

/// Writes \p g as described above (atomic; the .nhdr's data file first). Throws FileError.
void writeNrrd(const grid::Grid& g, const std::string& path);

} // namespace splinewave::io
