// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Reading and writing grids by file name. The format is chosen from the extension (and, for
/// reading, the content): `.nii` / `.nii.gz` → NIfTI-1/2, `.raw` or `.json` → raw binary with a
/// JSON sidecar (NAME.raw + NAME.json), `.nrrd` / `.nhdr` → NRRD, `.mha` / `.mhd` → MetaImage,
/// a folder or a file with the DICOM preamble → a DICOM series, anything else → GDAL (GeoTIFF, ESRI ASCII grid, SRTM
/// .hgt, ...). See gdal_io.hpp, nifti_io.hpp and raw_io.hpp for each format's details (row
/// order of rasters, NIfTI geometry, the sidecar's fields), nrrd_io.hpp, metaimage_io.hpp and
/// dicom_series.hpp. Every failure throws
/// splinewave::FileError naming the file and the problem.
#include "splinewave/grid/grid.hpp"

#include <string>

namespace splinewave::io {

/// Choices a reader needs beyond the path.
struct ReadOptions {
  std::string dicomSeries; ///< SeriesInstanceUID of the DICOM series to read from a folder of several
};

/// Reads any supported grid. No-data / NaN samples are flagged in Grid::noData (values kept as
/// read; fill them with grid::fillNoData before transforming). Throws FileError (for a folder of
/// several DICOM series and no options.dicomSeries: io::SeveralDicomSeries, listing them).
grid::Grid readGrid(const std::string& path, const ReadOptions& options = {});

/// Writes \p g in the format of \p path's extension (`.tif`/`.tiff` GeoTIFF with georeference,
/// `.asc` ESRI ASCII grid, `.nii`/`.nii.gz` NIfTI with header geometry, `.nrrd` (gzip) / `.nhdr`
/// (+ raw NAME.raw) NRRD and `.mha` (zlib) / `.mhd` (+ raw NAME.raw) MetaImage with orientation,
/// `.raw` raw + sidecar `.json`), converting values to g.sourceType (rounded and clamped for integer types); no-data
/// samples get the no-data value (GeoTIFF, raw) or NaN / the type's minimum (NIfTI). Written
/// atomically (temporary file + rename). Throws FileError.
void writeGrid(const grid::Grid& g, const std::string& path);

} // namespace splinewave::io
