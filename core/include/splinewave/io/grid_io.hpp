// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Reading and writing grids by file name. The format is chosen from the extension (and, for
/// reading, the content): `.nii` / `.nii.gz` → NIfTI-1/2, `.raw` or `.json` → raw binary with a
/// JSON sidecar (NAME.raw + NAME.json), anything else → GDAL (GeoTIFF, ESRI ASCII grid, SRTM
/// .hgt, ...). See gdal_io.hpp, nifti_io.hpp and raw_io.hpp for each format's details (row
/// order of rasters, NIfTI geometry, the sidecar's fields). Every failure throws
/// splinewave::FileError naming the file and the problem.
#include "splinewave/grid/grid.hpp"

#include <string>

namespace splinewave::io {

/// Reads any supported grid. No-data / NaN samples are flagged in Grid::noData (values kept as
/// read; fill them with grid::fillNoData before transforming). Throws FileError.
grid::Grid readGrid(const std::string& path);

/// Writes \p g in the format of \p path's extension (`.tif`/`.tiff` GeoTIFF with georeference,
/// `.asc` ESRI ASCII grid, `.nii`/`.nii.gz` NIfTI with header geometry, `.raw` raw + sidecar
/// `.json`), converting values to g.sourceType (rounded and clamped for integer types); no-data
/// samples get the no-data value (GeoTIFF, raw) or NaN / the type's minimum (NIfTI). Written
/// atomically (temporary file + rename). Throws FileError.
void writeGrid(const grid::Grid& g, const std::string& path);

} // namespace splinewave::io
