// SPDX-License-Identifier: AGPL-3.0-or-later
// Hostile input for the .swv decoder: every truncation offset, a flipped bit in every byte,
// out-of-range header fields, and the golden bytes that pin the format.
#include "splinewave/codec/crc32.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/stream/swv_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace splinewave::stream {
namespace {

std::vector<std::uint8_t> smallStream(bool withConstraint = true, Coder coder = Coder::Paper) {
  grid::Grid g = grid::Grid::filled({11, 9}, 0.0);
  for (std::size_t j = 0; j < 9; ++j)
    for (std::size_t i = 0; i < 11; ++i) g.values[i + 11 * j] = double((i * 7 + j * 13) % 17) + 0.25 * double(i);
  g.sourceType = grid::ValueType::Int16;
  compress::CompressSettings s;
  s.order = 4;
  s.levels = 2;
  s.quantBits = 10;
  s.coder = coder;
  if (withConstraint) {
    constraint::Polyline p;
    p.coords = {1, 1, 5, 7, 9.5, 2};
    p.values = {1.0, 2.0, 3.0};
    p.width = 1.5;
    s.constraints = {p};
  }
  return compress::compressGrid(g, s);
}

TEST(StreamDecoder, EveryTruncationDecodesTheCompleteChannelsAndReportsTheRest) {
  const auto bytes = smallStream();
  StreamDecoder full;
  ASSERT_TRUE(full.feed(bytes));
  ASSERT_TRUE(full.complete());
  ASSERT_TRUE(full.finish().ok);
  const StreamHeader h = full.header();
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    StreamDecoder d;
    EXPECT_TRUE(d.feed(std::span(bytes).first(cut))) << "cut " << cut << ": " << d.status().message;
    std::size_t expected = 0;
    if (cut >= h.headerSize && cut >= h.mask.offset + h.mask.length)
      while (expected < h.channels.size() && h.channels[expected].offset + h.channels[expected].length <= cut) ++expected;
    EXPECT_EQ(d.channelsDecoded(), expected) << "cut " << cut;
    const codec::Status st = d.finish();
    EXPECT_FALSE(st.ok) << "cut " << cut;
    EXPECT_NE(st.message.find("stream ends at byte " + std::to_string(cut)), std::string::npos) << st.message;
    if (cut >= h.headerSize && expected < h.channels.size() && cut >= h.mask.offset + h.mask.length) {
      EXPECT_NE(st.message.find("inside channel " + std::to_string(expected)), std::string::npos) << st.message;
    }
    if (expected > 0) {
      EXPECT_EQ(d.grid(expected).values, full.grid(expected).values);
    }
  }
}

TEST(StreamDecoder, ByteByByteDecodesAsOneChunkAndTrailingBytesAreCountedAndReported) {
  // The decoder lets its copy of the bytes go once every section is decoded: what arrives later
  // is only counted, and finish() still reports it.
  const auto bytes = smallStream();
  StreamDecoder whole;
  ASSERT_TRUE(whole.feed(bytes));
  StreamDecoder d;
  for (std::uint8_t b : bytes) ASSERT_TRUE(d.feed(std::span(&b, 1)));
  ASSERT_TRUE(d.complete());
  ASSERT_TRUE(d.finish().ok) << d.finish().message;
  EXPECT_EQ(d.bytesReceived(), bytes.size());
  const std::size_t channels = d.header().channels.size();
  EXPECT_EQ(d.grid(channels).values, whole.grid(channels).values);
  const std::vector<std::uint8_t> extra{1, 2, 3};
  EXPECT_TRUE(d.feed(extra));
  EXPECT_EQ(d.bytesReceived(), bytes.size() + 3);
  const codec::Status st = d.finish();
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("trailing bytes"), std::string::npos) << st.message;
  EXPECT_EQ(st.byteOffset, bytes.size());
  // The same when the trailing bytes come in the stream's last chunk.
  std::vector<std::uint8_t> longer = bytes;
  longer.insert(longer.end(), extra.begin(), extra.end());
  StreamDecoder one;
  EXPECT_TRUE(one.feed(longer));
  EXPECT_EQ(one.finish().message, st.message);
}

TEST(StreamDecoder, ReleasedChannelsLeaveTheHeaderMaskAndConstraints) {
  const auto bytes = smallStream();
  StreamDecoder d;
  ASSERT_TRUE(d.feed(bytes));
  const StreamHeader header = d.header();
  const std::size_t channels = d.channelsDecoded();
  const grid::Grid shape = d.gridShape();
  const std::vector<constraint::Polyline> constraints = d.constraints();
  ASSERT_EQ(constraints.size(), 1u);
  EXPECT_FALSE(d.channelsReleased());
  d.releaseChannels();
  EXPECT_TRUE(d.channelsReleased());
  d.releaseChannels(); // a second call does nothing
  EXPECT_EQ(d.channelsDecoded(), channels);
  EXPECT_EQ(d.header().channels.size(), header.channels.size());
  EXPECT_EQ(d.header().valueMin, header.valueMin);
  EXPECT_EQ(d.header().valueMax, header.valueMax);
  EXPECT_EQ(d.gridShape().dims, shape.dims);
  ASSERT_EQ(d.constraints().size(), 1u);
  EXPECT_EQ(d.constraints()[0].coords, constraints[0].coords);
  EXPECT_TRUE(d.complete());
  EXPECT_TRUE(d.finish().ok);
}

TEST(StreamDecoder, TakingTheSlabsAndTheFieldGivesBothBitForBitFromOneSynthesis) {
  const auto bytes = smallStream();
  StreamDecoder reference;
  ASSERT_TRUE(reference.feed(bytes));
  for (std::size_t channels = 1; channels <= reference.header().channels.size(); ++channels) {
    StreamDecoder taken;
    ASSERT_TRUE(taken.feed(bytes));
    std::vector<double> values;
    const wavelet::BSplineField field = taken.takeSlabsAndField(channels, [&](std::size_t first, std::span<const double> v) {
      EXPECT_EQ(first, values.size());
      values.insert(values.end(), v.begin(), v.end());
    });
    EXPECT_TRUE(taken.channelsReleased());
    EXPECT_EQ(values, reference.grid(channels).values) << channels << " channels";
    const wavelet::BSplineField expected = reference.field(channels);
    EXPECT_EQ(field.coefficients().dims, expected.coefficients().dims);
    EXPECT_EQ(field.coefficients().data, expected.coefficients().data) << channels << " channels";
  }
}

/// Every prefix of \p bytes is reported as cut, and the channels it holds decode as the whole stream's.
void expectEveryTruncationReported(const std::vector<std::uint8_t>& bytes) {
  StreamDecoder full;
  ASSERT_TRUE(full.feed(bytes));
  ASSERT_TRUE(full.finish().ok) << full.finish().message;
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    StreamDecoder d;
    d.feed(std::span(bytes).first(cut));
    EXPECT_FALSE(d.finish().ok) << "cut " << cut;
    if (d.channelsDecoded() > 0) {
      EXPECT_EQ(d.grid(d.channelsDecoded()).values, full.grid(d.channelsDecoded()).values);
    }
  }
}

TEST(StreamDecoder, EveryTruncationOfAContextCodedStreamIsReported) {
  const auto bytes = smallStream(true, Coder::Context);
  expectEveryTruncationReported(bytes);
}

TEST(StreamDecoder, AFlippedBitInAnyByteIsReported) {
  const auto bytes = smallStream();
  StreamDecoder ref;
  ref.feed(bytes);
  const StreamHeader h = ref.header();
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    auto bad = bytes;
    bad[i] ^= std::uint8_t(1u << (i % 8));
    StreamDecoder d;
    d.feed(bad);
    const codec::Status st = d.finish();
    ASSERT_FALSE(st.ok) << "flip in byte " << i << " went unnoticed";
    for (std::size_t c = 0; c < h.channels.size(); ++c)
      if (i >= h.channels[c].offset && i < h.channels[c].offset + h.channels[c].length) {
        EXPECT_NE(st.message.find("channel " + std::to_string(c) + ": CRC mismatch"), std::string::npos) << st.message;
        EXPECT_EQ(st.byteOffset, h.channels[c].offset);
        EXPECT_EQ(d.channelsDecoded(), c);
      }
    if (i >= h.constraints.offset) {
      EXPECT_NE(st.message.find("constraints"), std::string::npos) << st.message;
    }
  }
}

/// Rewrites a header field and re-seals the header CRC, so the validation behind the CRC runs.
std::vector<std::uint8_t> patched(std::vector<std::uint8_t> bytes, std::size_t offset, const void* value, std::size_t size) {
  std::memcpy(bytes.data() + offset, value, size);
  std::uint32_t headerSize;
  std::memcpy(&headerSize, bytes.data() + 6, 4);
  const std::uint32_t crc = codec::crc32(std::span(bytes).first(headerSize - 4));
  std::memcpy(bytes.data() + headerSize - 4, &crc, 4);
  return bytes;
}

codec::Status parse(const std::vector<std::uint8_t>& bytes) {
  StreamHeader h;
  return parseHeader(bytes, h);
}

TEST(StreamDecoder, RejectsOutOfRangeHeaderFieldsBeforeAllocating) {
  const auto bytes = smallStream(false);
  ASSERT_TRUE(parse(bytes).ok);
  const std::uint8_t levels31 = 31, bits32 = 32, order1 = 1, coder9 = 9;
  EXPECT_NE(parse(patched(bytes, 13, &levels31, 1)).message.find("levels"), std::string::npos);
  EXPECT_NE(parse(patched(bytes, 14, &bits32, 1)).message.find("quantBits"), std::string::npos);
  EXPECT_NE(parse(patched(bytes, 12, &order1, 1)).message.find("order"), std::string::npos);
  EXPECT_NE(parse(patched(bytes, 15, &coder9, 1)).message.find("coder"), std::string::npos);
  const std::uint64_t huge = std::uint64_t(1) << 35;
  const auto st = parse(patched(bytes, 18, &huge, 8));
  EXPECT_NE(st.message.find("2^34"), std::string::npos) << st.message;
  EXPECT_EQ(st.byteOffset, 18u);
  // An invalid Huffman table: every code length 1 (Kraft sum 32 > 1).
  StreamHeader h;
  ASSERT_TRUE(parseHeader(bytes, h).ok);
  const std::size_t tableAt = h.headerSize - 4 - 20 /*constraints*/ - 20 * h.channels.size() - 4 - 20 /*mask*/ - 40;
  std::vector<std::uint8_t> ones(40, 0x08); // 5-bit fields 00001 repeated: 0000 1000 0100 0010 0001 ...
  for (std::size_t b = 0; b < 40; b += 5) {
    ones[b] = 0x08, ones[b + 1] = 0x42, ones[b + 2] = 0x10, ones[b + 3] = 0x84, ones[b + 4] = 0x21;
  }
  const auto st2 = parse(patched(bytes, tableAt, ones.data(), 40));
  EXPECT_NE(st2.message.find("Huffman"), std::string::npos) << st2.message;
  // Not a stream at all.
  std::vector<std::uint8_t> junk(100, 'x');
  StreamDecoder d;
  EXPECT_FALSE(d.feed(junk));
  EXPECT_NE(d.status().message.find("magic"), std::string::npos);
}

TEST(StreamDecoder, EveryTruncationOfABitplaneStreamIsReported) {
  const auto bytes = smallStream(true, Coder::Bitplane);
  EXPECT_EQ(bytes[4], 2); // version 2
  expectEveryTruncationReported(bytes);
}

TEST(StreamDecoder, AFlippedBitInAnyByteOfABitplaneStreamIsReported) {
  const auto bytes = smallStream(true, Coder::Bitplane);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    auto bad = bytes;
    bad[i] ^= std::uint8_t(1u << (i % 8));
    StreamDecoder d;
    d.feed(bad);
    ASSERT_FALSE(d.finish().ok) << "flip in byte " << i << " went unnoticed";
  }
}

TEST(StreamDecoder, RejectsABitplaneCoderInAVersionOneStream) {
  auto bytes = smallStream(false, Coder::Bitplane);
  const std::uint16_t v1 = 1;
  const auto st = parse(patched(bytes, 4, &v1, 2));
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("version"), std::string::npos) << st.message;
  EXPECT_EQ(st.byteOffset, 15u);
  // And a context stream claiming version 2.
  auto ctx = smallStream(false, Coder::Context);
  const std::uint16_t v2 = 2;
  EXPECT_FALSE(parse(patched(ctx, 4, &v2, 2)).ok);
}

TEST(StreamDecoder, RejectsABadPassTable) {
  const auto bytes = smallStream(false, Coder::Bitplane);
  StreamHeader h;
  ASSERT_TRUE(parseHeader(bytes, h).ok);
  ASSERT_FALSE(h.passes.empty());
  // The pass table ends the header: its first entry starts after the constraints entry. Find the
  // first channel's top-plane byte by searching back from the CRC for the serialised table.
  std::size_t tableBytes = 0;
  for (const auto& p : h.passes) {
    tableBytes += 2; // top plane, count (< 128)
    std::uint64_t last = 0;
    for (auto e : p.ends) tableBytes += e - last < 128 ? 1 : e - last < 16384 ? 2 : 3, last = e;
  }
  const std::size_t at = h.headerSize - 4 - tableBytes;
  ASSERT_EQ(std::int8_t(bytes[at]), h.passes[0].topPlane);
  const std::int8_t top31 = 31;
  const auto st = parse(patched(bytes, at, &top31, 1));
  EXPECT_NE(st.message.find("pass table"), std::string::npos) << st.message;
  EXPECT_EQ(st.byteOffset, at);
  // A first pass end beyond the channel's segment.
  const std::uint8_t far = 0x7F;
  const auto st2 = parse(patched(bytes, at + 2, &far, 1));
  if (h.channels[0].length < 0x7F) {
    EXPECT_NE(st2.message.find("outside"), std::string::npos) << st2.message;
  }
}

TEST(StreamDecoder, GoldenBytesPinTheFormat) {
  const auto bytes = smallStream();
  // Magic, version 1, then rank 2, active rank 2, order 4, levels 2, quantBits 10, coder 0,
  // oracle 0 (none: keep all), sourceType int16 (3), dims 11 and 9 as u64.
  const std::vector<std::uint8_t> prefix{'S', 'W', 'V', '1', 1, 0};
  EXPECT_TRUE(std::equal(prefix.begin(), prefix.end(), bytes.begin()));
  const std::vector<std::uint8_t> fields{2, 2, 4, 2, 10, 0, 0, 3, 11, 0, 0, 0, 0, 0, 0, 0, 9, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 2, 0, 0, 0};
  EXPECT_TRUE(std::equal(fields.begin(), fields.end(), bytes.begin() + 10));
  // The whole stream, pinned: any change to the format, the coder or the encoder's choices changes
  // this CRC (last changed when the encoder began zeroing the coefficients no sample sees,
  // compress/unsampled_coefficients.hpp: same size, different channel bytes).
  EXPECT_EQ(bytes.size(), 726u);
  EXPECT_EQ(codec::crc32(bytes), 1833074942u);
}

} // namespace
} // namespace splinewave::stream
