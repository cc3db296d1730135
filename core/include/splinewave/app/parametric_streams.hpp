// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Parametric surfaces (dims {nu, nv, 3}, components x, y, z; paper §4.3, Fig. 17) compressed
/// and streamed in the studio: each coordinate grid x(u, v), y(u, v), z(u, v) is compressed as a
/// 2-D grid of its own (one .swv stream each: the transform then has levels along u and v, while
/// the {nu, nv, 3} grid as one volume gets none because of its 3-sample axis), and channel c of
/// the surface is channel c of all three, meshed by the core's parametric point insertion. The
/// studio and the command line (compress of a parametric surface) share it.
#include "splinewave/compress/compressor.hpp"
#include "splinewave/grid/grid.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace splinewave::app {

/// The three coordinate streams of one surface.
struct ParametricStreams {
  std::array<std::shared_ptr<const std::vector<std::uint8_t>>, 3> coordinates;
  std::array<compress::CompressReport, 3> reports;
  /// Channels of the surface: the fewest of the three streams'.
  int channels = 0;
  /// All bytes of the three streams.
  std::uint64_t totalBytes() const;
};

/// Coordinate \p c (0 … 2) of surface \p g as an nu × nv grid.
grid::Grid coordinateGrid(const grid::Grid& g, std::size_t c);

/// Compresses the three coordinate grids of \p surface with \p settings (constraints dropped).
/// Throws InvalidArgument if \p surface is not a parametric surface, and what the core throws.
ParametricStreams compressSurface(const grid::Grid& surface, const compress::CompressSettings& settings);

/// The surface from the first \p channels channels (clamped to 1 … channels) of each stream.
struct DecodedSurface {
  grid::Grid surface;          ///< dims {nu, nv, 3}, components x, y, z
  std::uint64_t bytes = 0;     ///< bytes of the three streams up to the end of that channel
  int channels = 0;
};
/// Decodes \p streams up to \p channels. Throws splinewave::Error if a stream does not decode.
DecodedSurface decodeSurface(const ParametricStreams& streams, int channels);

/// One report for the three streams: sizes, coefficient and per-channel counts summed, errors
/// (PSNR, RMSE, max) of \p decoded against \p original over all three coordinates; the rest
/// (levels, bits, timings) as the x stream's.
compress::CompressReport combinedReport(const ParametricStreams& streams, const grid::Grid& original,
                                        const grid::Grid& decoded);

/// compressSurface() with the surface decoded from all channels and their combinedReport() —
/// what the command line and the studio report after compressing a parametric surface.
struct CompressedSurface {
  ParametricStreams streams;
  DecodedSurface decoded;
  compress::CompressReport report;
};
CompressedSurface compressSurfaceReported(const grid::Grid& surface, const compress::CompressSettings& settings);

/// The three streams as one file: a component bundle (stream/component_bundle.hpp) with the
/// components x, y, z — what `compress` writes for a parametric surface.
std::vector<std::uint8_t> bundleSurface(const ParametricStreams& streams);

/// The streams of the bundle \p bytes read from \p name (reports left empty). Throws FileError
/// naming \p name and the byte offset (of the bundle, or of the component stream that does not
/// decode), or when the components are not x, y, z.
ParametricStreams surfaceFromBundle(std::span<const std::uint8_t> bytes, const std::string& name);

} // namespace splinewave::app
