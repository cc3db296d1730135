// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Writing a grid whose values arrive in pieces, in linear order (axis 0 fastest): a decoder
/// evaluating slab by slab writes the file without ever holding the grid's values. NIfTI
/// (`.nii`, `.nii.gz`), raw (`.raw` + `.json`) and GeoTIFF (`.tif`, `.tiff`, strip by strip)
/// stream: they hold a chunk of encoded samples, not the grid. The other formats (ESRI ASCII,
/// NRRD, MetaImage) collect the values and write them at finish() like writeGrid().
#include "splinewave/grid/grid.hpp"

#include <memory>
#include <span>
#include <string>

namespace splinewave::io {

class GridWriter {
public:
  virtual ~GridWriter() = default;
  /// Appends the next values.size() samples (at most the grid's size in all).
  virtual void append(std::span<const double> values) = 0;
  /// After every sample arrived: closes the file and renames it into place (atomically, like
  /// writeGrid). Throws FileError, also when fewer samples than the grid's size arrived. A
  /// writer destroyed without finish() leaves no file behind.
  virtual void finish() = 0;
};

/// A writer of \p shape (dims, spacing, origin, metadata, source type, no-data mask; its values
/// are ignored; pass it moved: the writer keeps the mask) to \p path, in the format writeGrid() chooses from the extension, with the same
/// conversions. Throws FileError for an inconsistent shape or a file that cannot be created.
std::unique_ptr<GridWriter> openGridWriter(grid::Grid shape, const std::string& path);

} // namespace splinewave::io
