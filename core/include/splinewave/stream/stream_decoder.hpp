// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Progressive .swv decoding (paper §3.2 "progression is achieved channel by channel", §4.2):
/// feed bytes in chunks of any size (down to one byte); each channel is verified (CRC-32),
/// entropy-decoded and dequantised as soon as its last byte arrives. Decoding channels
/// 0 … s gives exactly the coefficients of a full decode with the finer channels dropped.
/// The same decoder serves files, the studio's simulated network and a real client.
#include "splinewave/codec/status.hpp"
#include "splinewave/constraint/polyline.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/stream/swv_format.hpp"
#include "splinewave/wavelet/channel_layout.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace splinewave::stream {

class StreamDecoder {
public:
  StreamDecoder();
  ~StreamDecoder();

  /// Appends \p chunk and decodes everything that became complete. Returns false once the
  /// stream is known to be bad (status() says why and where); further bytes are ignored.
  bool feed(std::span<const std::uint8_t> chunk);

  /// True once the header and channel index are parsed.
  bool headerReady() const;
  const StreamHeader& header() const;
  /// Number of channels decoded so far (a prefix 0 … channelsDecoded() − 1).
  std::size_t channelsDecoded() const;
  /// True when the whole stream, constraints included, is decoded.
  bool complete() const;
  /// Bytes received so far (the decoder keeps them only until the whole stream is decoded).
  std::uint64_t bytesReceived() const;
  /// Failure status (ok while nothing is wrong).
  const codec::Status& status() const;
  /// Call at end of input: returns status() if it failed, otherwise a failure naming the first
  /// incomplete section and the byte offset where the stream was cut, or success.
  codec::Status finish() const;

  /// The transform plan of the stream's data (requires headerReady()).
  const wavelet::TransformPlan& plan() const;
  /// Pyramid (normalised units) from the first \p channels channels (≤ channelsDecoded()); finer
  /// channels are zero.
  wavelet::Pyramid pyramid(std::size_t channels) const;
  /// The continuous function of the first \p channels channels, in data units (denormalised).
  wavelet::BSplineField field(std::size_t channels) const;
  /// Samples on the original grid (dims, metadata, no-data restored) from the first
  /// \p channels channels.
  grid::Grid grid(std::size_t channels) const;
  /// grid()'s dims, spacing, origin, metadata, source type and no-data mask, without values
  /// (requires headerReady() and the mask section).
  grid::Grid gridShape() const;
  /// Receives consecutive samples of grid(): \p first is the linear index of values[0].
  using SlabSink = std::function<void(std::size_t first, std::span<const double> values)>;
  /// grid(channels)'s values, bit for bit, slab by slab along the last axis (each slab a
  /// contiguous run of the linear order, passed to \p sink in order). Holds the level's
  /// coefficients (one float64 array, built in place from the compact channels) and a few
  /// slabs, never the whole grid: decoding straight to a file costs about 12 bytes a sample.
  void evaluateSlabs(std::size_t channels, const SlabSink& sink) const;
  /// The same with slabs of about \p slabSamples samples (at least 8 planes; the default is 1/16
  /// of the grid): smaller slabs hold less, each re-reading the k − 1 coefficient planes it
  /// shares with the next. The values do not depend on the slab size.
  void evaluateSlabs(std::size_t channels, const SlabSink& sink, std::size_t slabSamples) const;
  /// evaluateSlabs(channels, sink), then field(channels) returned, both bit for bit, from one
  /// synthesis of the level's coefficients, the decoded channels released (releaseChannels())
  /// as soon as it is done, before the slabs: the pass holds the level's coefficients (one
  /// float64 array, which becomes the field's), a few slabs and what the sink keeps. For the
  /// only user of a decoder that reads the samples once, then the function (`iso`).
  wavelet::BSplineField takeSlabsAndField(std::size_t channels, const SlabSink& sink);
  /// Drops the decoded channels' values (the header, plan, mask and constraints stay, and
  /// channelsDecoded() still counts the channels) and gives the freed pages back to the system:
  /// for the only user of a decoder once it has built every field and read every slab it needs.
  /// pyramid(), field(), grid() and evaluateSlabs() must not be called after it; bytes fed after
  /// it are counted, not decoded. A second call does nothing.
  void releaseChannels();
  /// True once releaseChannels() ran.
  bool channelsReleased() const;
  /// Decoded constraint polylines (empty until complete()).
  const std::vector<constraint::Polyline>& constraints() const;
  /// No-data mask of the original grid (empty if none; valid once headerReady() and the mask
  /// section arrived).
  const std::vector<std::uint8_t>& noDataMask() const;

private:
  struct State;
  std::unique_ptr<State> m_state;
};

/// Decodes a complete in-memory stream; throws FileError(\p name, message with byte offset) on
/// any problem. \p channels = 0 means all.
grid::Grid decodeGrid(std::span<const std::uint8_t> bytes, const std::string& name, std::size_t channels = 0);

} // namespace splinewave::stream
