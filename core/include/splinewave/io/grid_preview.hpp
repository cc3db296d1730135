// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// A first picture of a grid file of any size (issue 12): the samples nearest a lattice no finer
/// than the screen, read without reading the whole grid where the format allows — GDAL rasters
/// row by row (gdal_io.hpp), NIfTI volumes row by row with the others skipped (nifti_io.hpp).
/// Other formats (NRRD, MetaImage, raw, DICOM) are read whole and then picked from.
#include "splinewave/grid/grid.hpp"
#include "splinewave/grid/sub_lattice.hpp"
#include "splinewave/io/grid_io.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace splinewave::io {

/// A grid read on a lattice.
struct GridPreview {
  grid::Grid grid;                    ///< the lattice's samples, geometry scaled (the file's if full)
  std::vector<std::size_t> fullDims;  ///< the file's dims
  grid::SubLattice lattice;           ///< what was read (full(): every sample, grid is the file's)
  /// True if the file is larger than the lattice (grid is not the whole file).
  bool reduced() const { return !lattice.full(); }
};

/// Reads \p path on grid::subLattice(file dims, \p maxPerAxis, \p maxPoints): the whole grid
/// when it fits (as readGrid), else the samples nearest the lattice's points, with spacing,
/// georeference and NIfTI axes scaled so the preview sits where the file's grid does; no-data
/// flags of the samples read. Throws FileError as readGrid (InvalidArgument if maxPerAxis < 2).
GridPreview readGridPreview(const std::string& path, std::size_t maxPerAxis, std::size_t maxPoints = 0,
                            const ReadOptions& options = {});
/// readGridPreview() on the lattice \p choose picks for the file's dims (a full lattice: the
/// whole grid).
GridPreview readGridPreview(const std::string& path, const grid::LatticeChoice& choose, const ReadOptions& options = {});

} // namespace splinewave::io
