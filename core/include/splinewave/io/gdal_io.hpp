// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Rasters through GDAL: any raster format GDAL reads (GeoTIFF, ESRI ASCII grid, SRTM .hgt, ...)
/// and GeoTIFF / ESRI ASCII grid output.
///
/// Row order: GDAL row 0 is the top (usually north) row of the image; it is stored as-is, so
/// the grid's y index j is the GDAL row and x index i the GDAL column. The world position of
/// sample (i, j) is gt[0] + (i + ½)·gt[1] + (j + ½)·gt[2], gt[3] + (i + ½)·gt[4] + (j + ½)·gt[5]
/// with gt = Grid::geo->geoTransform; Grid::spacing = {|gt[1]|, |gt[5]|} and Grid::origin is the
/// world position of sample (0, 0) (a pixel centre). For a north-up raster gt[5] < 0, so world y
/// decreases with j — the geotransform, not spacing, is authoritative for orientation.
#include "splinewave/grid/grid.hpp"
#include "splinewave/grid/sub_lattice.hpp"
#include "splinewave/io/grid_writer.hpp"

#include <string>

namespace splinewave::io {

/// Reads band 1 of a GDAL raster into a 2-D grid {columns, rows} (other bands are ignored),
/// keeping the geotransform and projection WKT in Grid::geo and the band's data type in
/// Grid::sourceType (64-bit integers become Float64). Samples equal to the band's no-data value
/// and NaNs are flagged in Grid::noData, and the value is kept in Grid::noDataValue. GDAL errors
/// (e.g. a truncated file) are captured and thrown as one FileError with GDAL's message.
grid::Grid readGdal(const std::string& path);

/// readGdal() of the samples nearest the points of the lattice \p choose picks for the raster's
/// {columns, rows} (stored in \p fullDims): only the lattice's rows are read, one at a time, so a
/// preview of a large raster costs a fraction of its read. The grid's spacing and geotransform
/// are scaled to the lattice (sample 0 stays in place: grid::scaleSampleGeometry). Throws as
/// readGdal().
grid::Grid readGdalLattice(const std::string& path, const grid::LatticeChoice& choose, std::vector<std::size_t>& fullDims);

/// Writes a 2-D grid (dims {nx, ny}, or {nx} / {nx, ny, 1, ...}) with GDAL's driver
/// \p driverName ("GTiff", "AAIGrid", ...) as one band of g.sourceType (rounded and clamped),
/// with g.geo's geotransform and WKT (or, without g.geo, a north-up transform from spacing and
/// origin, gt[5] = −spacing[1], so reading it back gives the same origin, spacing and row
/// order), and the band's no-data value set when the grid has no-data cells or a noDataValue.
/// Atomic. Throws FileError.
void writeGdal(const grid::Grid& g, const std::string& path, const std::string& driverName = "GTiff");
/// writeGdal() to GeoTIFF of \p shape's values arriving in pieces, strip by strip (grid_writer.hpp).
std::unique_ptr<GridWriter> openTiffWriter(grid::Grid shape, const std::string& path);

} // namespace splinewave::io
