// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The input of every reconstruction: a .swv stream (decoded progressively) or any grid the
/// readers know (transformed losslessly), as a sequence of continuous B-spline functions, one per
/// progressive step (level), plus the samples errors are measured against. A source is opened
/// from a path (the command line), from a stream decoder that already holds the bytes (the
/// studio, a network client) or from an in-memory grid.
#include "splinewave/app/dataset_kind.hpp"
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/wavelet/bspline_field.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace splinewave::app {

struct Source {
  std::string name;            ///< path or URL, for messages and reports
  DatasetKind kind = DatasetKind::Unsupported;
  bool fromStream = false;
  /// Reference samples with the input's metadata (world transform, no-data): the grid itself,
  /// or for a stream the decode of the channels used.
  grid::Grid samples;
  /// False for a stream opened without its samples (openSource(…, false)): samples then holds
  /// the shape, metadata and no-data mask but no values, and decoder delivers them slab by slab.
  bool samplesDecoded = true;
  /// A stream's decoder (null for a grid): decoder->evaluateSlabs(stepsUsed, …) gives the
  /// samples' values, bit for bit, without holding them.
  std::shared_ptr<const stream::StreamDecoder> decoder;
  /// The same decoder when the source is its only holder (openSource); null otherwise (a grid,
  /// or streamSource() over a decoder that others may hold). Shared by copies of the source.
  std::shared_ptr<stream::StreamDecoder> ownDecoder;
  /// Progressive steps available (M + 1 levels); steps used (≤ available).
  std::size_t stepsAvailable = 0, stepsUsed = 0;
  /// The function after step s = 0 … stepsUsed − 1, in data units.
  std::function<wavelet::BSplineField(std::size_t step)> fieldAt;
  /// The transform plan (levels, padded sizes) of the function.
  wavelet::TransformPlan plan;
  /// The original data's value range (a stream header's min / max); unset for a grid, whose
  /// samples are the original.
  std::optional<double> range;
  /// Constraint polylines carried by the stream (empty for a grid).
  std::vector<constraint::Polyline> constraints;
  /// Problems that did not stop the opening (a damaged stream whose first channels are intact).
  std::vector<std::string> warnings;
  /// The function after the last step used, computed on first use and shared by copies of the
  /// source (not thread-safe).
  const wavelet::BSplineField& finalField() const {
    if (!*finalCache) *finalCache = std::make_shared<const wavelet::BSplineField>(fieldAt(stepsUsed - 1));
    return **finalCache;
  }
  /// The samples' values slab by slab to \p sink (decoder->evaluateSlabs(stepsUsed, sink)), and
  /// finalField() built. For a source that owns its decoder (openSource), from one synthesis,
  /// the decoded channels released as soon as it is done (StreamDecoder::takeSlabsAndField): the
  /// pass and what follows hold the field's coefficients, not the channels; after it neither
  /// decoder->evaluateSlabs nor fieldAt may be called, by this source or a copy (the header
  /// stays). Otherwise the two in turn, the decoder untouched. For a stream opened without its
  /// samples that reads them once (the interior flags of `iso`).
  void readSamplesOnce(const stream::StreamDecoder::SlabSink& sink) const;
  /// finalField()'s slot (one per opened source, shared by its copies).
  std::shared_ptr<std::shared_ptr<const wavelet::BSplineField>> finalCache =
      std::make_shared<std::shared_ptr<const wavelet::BSplineField>>();
};

/// True for a path the stream decoder reads (.swv).
bool isStreamPath(const std::string& path);

/// The bytes of the stream \p path: a file, or an http(s):// URL of which only the header, index
/// and the first \p channels channels are fetched (0: all; net::readStream). Throws FileError /
/// net::NetError naming the file or URL and the byte offset.
std::vector<std::uint8_t> readStreamBytes(const std::string& path, std::size_t channels = 0);

/// Opens \p path (.swv, an http(s):// URL of a stream, or a grid file); \p channels = 0 uses every step. A cut or damaged stream
/// serves the channels that arrived intact when no more are asked for (with a warning).
/// Throws FileError naming the file and byte offset, InvalidSetting("channels") when more
/// channels are asked for than there are.
Source openSource(const std::string& path, std::size_t channels = 0);
/// The same; for a stream with \p decodeSamples false, the samples are not decoded (see
/// Source::samplesDecoded): for commands that read them once, slab by slab (`iso`), at a
/// fraction of the memory. A grid file is read whole either way.
Source openSource(const std::string& path, std::size_t channels, bool decodeSamples);

/// A source over \p decoder (which has been fed; its complete channels are used), first
/// \p channels channels (0: all decoded). \p prefixOnly: only those channels were fetched (a URL),
/// so the missing rest is no damage worth a warning. Throws like openSource.
Source streamSource(std::shared_ptr<const stream::StreamDecoder> decoder, std::size_t channels, std::string name,
                    bool prefixOnly = false, bool decodeSamples = true);

/// A source over a parametric surface's component bundle \p bytes (bundleSurface): samples are
/// the surface from the first \p channels channels of its three coordinate streams (0: all);
/// it has no single field (fieldAt throws InvalidArgument). Throws like openSource.
Source surfaceSource(std::span<const std::uint8_t> bytes, std::size_t channels, std::string name);

/// A source over the in-memory grid \p grid (transformed losslessly), first \p channels steps.
Source gridSource(grid::Grid grid, std::size_t channels, std::string name);

} // namespace splinewave::app
