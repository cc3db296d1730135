// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Entropy coding of a stream's quantised channels with either coder: the paper's Huffman /
/// run-length coder (§3.2, one table for the stream, Coder::Paper) or the
/// context-modelling arithmetic coder (codec/context_coder.hpp, Coder::Context), which
/// codes the same integers in fewer bytes, or the embedded bit-plane coder
/// (codec/bitplane_coder.hpp, Coder::Bitplane), whose segments are rate-scalable. All keep every channel an independent segment that
/// needs only the previous channel, so progressive decoding is unchanged.
#include "splinewave/codec/bitplane_coder.hpp"
#include "splinewave/codec/huffman_table.hpp"
#include "splinewave/codec/status.hpp"
#include "splinewave/codec/coder_id.hpp"
#include "splinewave/wavelet/pyramid.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace splinewave::codec {

struct EncodedChannels {
  std::vector<std::vector<std::uint8_t>> segments; ///< one per channel
  std::vector<std::uint8_t> huffmanTable;          ///< codec::kTableBytes (EOB only unless Paper)
  std::vector<BitplanePasses> passes;              ///< one per channel for Bitplane, else empty
};

/// The bands of channel \p channel of \p layout (the coarse array for channel 0, else the
/// 2^D − 1 detail bands of level channel − 1), in the order the channel stores them.
std::vector<BandShape> channelBands(const wavelet::PyramidLayout& layout, std::size_t channel);

/// A valid Huffman table with the EOB symbol only: the header's table field of streams whose
/// coder is not the paper's.
std::vector<std::uint8_t> unusedHuffmanTable();

/// Codes all channels of \p channels (Fig. 7 order) for the pyramid \p layout.
EncodedChannels encodeChannels(Coder coder, const std::vector<std::vector<std::int32_t>>& channels,
                               const wavelet::PyramidLayout& layout);

/// Total payload bytes encodeChannels() would produce (exact; cheaper for the paper's coder).
std::uint64_t payloadBytes(Coder coder, const std::vector<std::vector<std::int32_t>>& channels,
                           const wavelet::PyramidLayout& layout);

/// Decodes channel \p channel from \p segment into \p out (its coefficient count follows from
/// \p layout). \p previous is channel − 1's decoded values (used by the context coder only);
/// \p passes is the channel's pass index (required for Bitplane, where \p segment may be any
/// prefix of the written segment; a missing index fails).
Status decodeChannel(Coder coder, const HuffmanTable& table, std::span<const std::uint8_t> segment,
                     std::size_t channel, const wavelet::PyramidLayout& layout, std::span<const std::int32_t> previous,
                     std::vector<std::int32_t>& out, const BitplanePasses* passes = nullptr);

} // namespace splinewave::codec
