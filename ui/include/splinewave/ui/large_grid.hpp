// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Opening a grid file larger than the screen (issue 12): its cost follows the screen, not the
/// data. The file is first read on the display lattice only (io/grid_preview.hpp: GDAL rasters
/// and NIfTI volumes read row by row, skipping what the lattice does not need) — the first
/// picture; then, in the background, it is read whole, compressed with the project's settings,
/// its samples freed, and the stream opened for viewing (stream_view.hpp): from then on it is
/// shown and refined channel by channel exactly as a large .swv is. A change of a compression
/// setting reads and compresses the file again. `--full-resolution` opens it whole as before.
#include "splinewave/compress/compressor.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/ui/stream_view.hpp"

#include <QString>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace splinewave::ui {

/// A grid file opened on the display lattice (the document's dataset is its preview, then its
/// stream's view).
struct LargeGridSource {
  std::string path;
  io::ReadOptions read;
  std::vector<std::size_t> fullDims; ///< the file's grid
  app::ViewLattice lattice;          ///< the display lattice (preview and view)
  int viewportPixels = 0;            ///< what the lattice was chosen for
};

/// Reads \p path to be drawn in a viewport of \p viewportPixels: the whole grid when it fits the
/// display lattice or \p fullResolution is set (\p large unset), else its preview on the lattice
/// with \p large describing the file. Thread-safe. Throws FileError as io::readGrid.
std::shared_ptr<const grid::Grid> readForDisplay(const std::string& path, const io::ReadOptions& read,
                                                 int viewportPixels, bool fullResolution,
                                                 std::optional<LargeGridSource>& large);

/// What compressing a large grid file gives.
struct LargeGridCompression {
  std::shared_ptr<const std::vector<std::uint8_t>> stream;
  compress::CompressReport report;
  double ms = 0;                          ///< read + compress wall time
  StreamView view;                        ///< the stream opened on the source's lattice
  std::shared_ptr<const grid::Grid> first; ///< its first channel on the lattice
};

/// A step of compressLargeGrid() for a progress display (called on the worker thread).
using PhaseReport = std::function<void(const QString& what)>;

/// Reads \p source's file whole, compresses it with \p settings (in the file's sample
/// coordinates), frees the samples and opens the stream's view on \p source.lattice. Runs on a
/// worker thread; \p phase, if set, hears of each step. Throws FileError / Error.
LargeGridCompression compressLargeGrid(const LargeGridSource& source, const compress::CompressSettings& settings,
                                       const PhaseReport& phase = {});

} // namespace splinewave::ui
