// SPDX-License-Identifier: AGPL-3.0-or-later
// Channel entropy coding with the paper's coder (§3.2) or the context-modelling coder.
#include "splinewave/codec/channel_coding.hpp"

#include "splinewave/codec/coefficient_coder.hpp"
#include "splinewave/codec/context_coder.hpp"

namespace splinewave::codec {

std::vector<BandShape> channelBands(const wavelet::PyramidLayout& layout, std::size_t channel) {
  std::vector<codec::BandShape> bands;
  if (channel == 0) {
    bands.push_back({layout.scalingDims(0)});
  } else {
    for (std::size_t b = 1; b <= layout.bandCount(); ++b) bands.push_back({layout.bandDims(int(channel) - 1, b)});
  }
  return bands;
}

std::vector<std::uint8_t> unusedHuffmanTable() {
  codec::SymbolHistogram eob{};
  eob[codec::kEobSymbol] = 1;
  return codec::serializeTable(codec::buildTable(eob));
}

EncodedChannels encodeChannels(Coder coder, const std::vector<std::vector<std::int32_t>>& channels,
                               const wavelet::PyramidLayout& layout) {
  EncodedChannels out;
  if (coder == Coder::Paper) {
    codec::SymbolHistogram hist{};
    for (const auto& ch : channels) codec::accumulateHistogram(ch, hist);
    const codec::HuffmanTable table = codec::buildTable(hist);
    for (const auto& ch : channels) out.segments.push_back(codec::encodeChannel(table, ch));
    out.huffmanTable = codec::serializeTable(table);
    return out;
  }
  if (coder == Coder::Bitplane) {
    for (std::size_t c = 0; c < channels.size(); ++c) {
      out.passes.emplace_back();
      out.segments.push_back(encodeChannelBitplane(channels[c], channelBands(layout, c), out.passes.back()));
    }
    out.huffmanTable = unusedHuffmanTable();
    return out;
  }
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const auto bands = channelBands(layout, c);
    const auto parentBands = c == 0 ? std::vector<codec::BandShape>{} : channelBands(layout, c - 1);
    const std::span<const std::int32_t> parent = c == 0 ? std::span<const std::int32_t>{} : std::span(channels[c - 1]);
    out.segments.push_back(codec::encodeChannelContext(channels[c], bands, parent, parentBands));
  }
  // The header's table field is unused by this coder: store a valid table (EOB only).
  out.huffmanTable = unusedHuffmanTable();
  return out;
}

std::uint64_t payloadBytes(Coder coder, const std::vector<std::vector<std::int32_t>>& channels,
                           const wavelet::PyramidLayout& layout) {
  if (coder == Coder::Paper) {
    // Exact from the histograms: code lengths plus value bits, padded per channel.
    codec::SymbolHistogram total{};
    std::vector<codec::SymbolHistogram> per(channels.size());
    for (std::size_t c = 0; c < channels.size(); ++c) {
      per[c] = {};
      codec::accumulateHistogram(channels[c], per[c]);
      for (int s = 0; s < codec::kSymbolCount; ++s) total[std::size_t(s)] += per[c][std::size_t(s)];
    }
    const codec::HuffmanTable table = codec::buildTable(total);
    std::uint64_t bytes = 0;
    for (const auto& h : per) {
      std::uint64_t bits = 0;
      for (int s = 0; s < codec::kSymbolCount; ++s) {
        bits += h[std::size_t(s)] * std::uint64_t(table.length(s));
        if (s < codec::kEobSymbol) bits += h[std::size_t(s)] * std::uint64_t(s + 1);
      }
      bytes += (bits + 7) / 8;
    }
    return bytes;
  }
  std::uint64_t bytes = 0;
  for (const auto& s : encodeChannels(coder, channels, layout).segments) bytes += s.size();
  return bytes;
}

codec::Status decodeChannel(Coder coder, const codec::HuffmanTable& table, std::span<const std::uint8_t> segment,
                            std::size_t channel, const wavelet::PyramidLayout& layout,
                            std::span<const std::int32_t> previous, std::vector<std::int32_t>& out,
                            const BitplanePasses* passes) {
  const auto bands = channelBands(layout, channel);
  if (coder == Coder::Bitplane) {
    if (!passes) {
      out.clear();
      return Status::failure("bit-plane channel without its pass index", 0);
    }
    return decodeChannelBitplane(segment, bands, *passes, out);
  }
  if (coder == Coder::Paper) {
    std::size_t count = 0;
    for (const auto& b : bands) count += grid::NdArray::count(b.dims);
    return codec::decodeChannel(table, segment, count, out);
  }
  const auto parentBands = channel == 0 ? std::vector<codec::BandShape>{} : channelBands(layout, channel - 1);
  return codec::decodeChannelContext(segment, bands, channel == 0 ? std::span<const std::int32_t>{} : previous, parentBands,
                                     out);
}

} // namespace splinewave::codec
