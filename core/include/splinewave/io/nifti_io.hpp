// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// NIfTI-1 and NIfTI-2 volumes (.nii, .nii.gz; NIfTI-1 .hdr/.img pairs are read too).
/// NIfTI-1 headers are read with niftiio (nifti_image_read); NIfTI-2 headers (niftiio 1 cannot)
/// are parsed here from nifti2.h's struct. Grid::dims = dim[1..ndim], Grid::spacing =
/// |pixdim[1..ndim]|, Grid::origin = (qoffset_x, qoffset_y, qoffset_z, 0, ...) (the sform offset
/// if only the sform is set), and the full qform/sform/units/scaling in Grid::medical.
#include "splinewave/grid/grid.hpp"
#include "splinewave/grid/sub_lattice.hpp"
#include "splinewave/io/grid_writer.hpp"

#include <string>

namespace splinewave::io {

/// Reads a NIfTI-1/2 volume. scl_slope/scl_inter are applied when the slope is non-zero; NaN
/// samples are flagged in Grid::noData. Sizes are checked against the header before reading
/// data: vox_offset + data size must fit in the file (for .nii.gz, in the decompressed stream).
/// Throws FileError naming the file and what is wrong (not NIfTI, unsupported datatype, data
/// past the end of the file, ...).
grid::Grid readNifti(const std::string& path);

/// readNifti() of the voxels nearest the points of the lattice \p choose picks for the file's dims
/// (stored in \p fullDims): only the x rows the lattice needs are decoded, the rest skipped (a
/// .nii.gz is still decompressed to the last row needed), so a preview of a large volume holds
/// only the lattice. Spacing and sform axes are scaled to the lattice (grid::scaleSampleGeometry).
grid::Grid readNiftiLattice(const std::string& path, const grid::LatticeChoice& choose, std::vector<std::size_t>& fullDims);

/// Writes \p g as a single-file NIfTI (`.nii`, or gzip-compressed when \p path ends in `.gz`),
/// NIfTI-2 when g.medical->niftiVersion == 2 or a dim exceeds 32767, else NIfTI-1; rank 1..7.
/// Datatype from g.sourceType (integers rounded and clamped, g.medical's scaling re-applied);
/// header geometry from g.medical (or from spacing/origin with an identity qform, code 1, if
/// absent). No-data samples become NaN (float types) or the type's minimum (integer types).
/// Atomic. Throws FileError.
void writeNifti(const grid::Grid& g, const std::string& path);
/// writeNifti() of \p shape's values arriving in pieces (grid_writer.hpp).
std::unique_ptr<GridWriter> openNiftiWriter(grid::Grid shape, const std::string& path);

} // namespace splinewave::io
