// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// `decompress`'s output: a decoded stream's samples written to a grid file slab by slab along
/// the last axis (StreamDecoder::evaluateSlabs into an io::GridWriter), so the grid's values are
/// never held whole — the decoder's compact channels, the level's coefficients and a few slabs
/// (about 12 bytes a sample, within issue 12's bound of 4× the float32 input).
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

} // namespace splinewave::app
