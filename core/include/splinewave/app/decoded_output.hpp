// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// `decompress`'s output: a decoded stream's samples written to a grid file slab by slab along
/// the last axis (StreamDecoder::evaluateSlabs into an io::GridWriter), so the grid's values are
/// never held whole — the decoder's compact channels, the level's coefficients and a few slabs
/// (about 12 bytes a sample, within issue 12's bound of 4× the float32 input).
#include "splinewave/grid/sub_lattice.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <cstddef>
#include <string>

namespace splinewave::app {

struct DecodedOutputTimes {
  double evaluateMs = 0; ///< reconstruction and evaluation at the samples
  double writeMs = 0;    ///< encoding and writing (the writer's time inside the slabs)
};

/// Writes the first \p channels channels of \p decoder's grid (values as StreamDecoder::grid()
/// gives them, bit for bit) to \p path in the format of its extension (io::writeGrid's, with its
/// conversions; atomically). Requires channels ≤ decoder.channelsDecoded(). Throws FileError.
DecodedOutputTimes writeDecodedGrid(const stream::StreamDecoder& decoder, std::size_t channels, const std::string& path);

/// Writes the continuous B-spline of the first \p channels channels of \p decoder evaluated on
/// \p lattice (a window of the grid, grid::windowLattice, or the whole domain at a coarser step,
/// grid::subLattice) to \p path, with the geometry placed on the lattice (a GeoTIFF or NIfTI of
/// a window lands where the window is) — `decompress --window / --max-side`. Costs the lattice's
/// points, not the grid's samples (plus the decoder's coefficients). Throws as writeDecodedGrid.
DecodedOutputTimes writeDecodedView(const stream::StreamDecoder& decoder, std::size_t channels,
                                    const grid::SubLattice& lattice, const std::string& path);

} // namespace splinewave::app
