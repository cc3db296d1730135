// SPDX-License-Identifier: AGPL-3.0-or-later
// A stream's constraint polylines read from its bytes alone: the decoder's polylines bit for bit,
// none for a stream without them, and a damaged or truncated section named with its byte offset.
#include "splinewave/stream/stream_constraints.hpp"

#include "splinewave/compress/compressor.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/stream/swv_format.hpp"

#include <gtest/gtest.h>

namespace splinewave::stream {
namespace {

std::vector<std::uint8_t> streamWith(std::vector<constraint::Polyline> polylines) {
  grid::Grid g = grid::Grid::filled({40, 30}, 0.0);
  for (std::size_t i = 0; i < g.values.size(); ++i) g.values[i] = double((i * 7) % 23) + 0.1 * double(i % 40);
  compress::CompressSettings s;
  s.constraints = std::move(polylines);
  return compress::compressGrid(g, s);
}

constraint::Polyline road(std::vector<double> coords, double width, bool closed = false) {
  constraint::Polyline p;
  p.coords = std::move(coords);
  for (std::size_t v = 0; v < p.coords.size() / 2; ++v) p.values.push_back(10.0 + double(v)); // kept losslessly
  p.width = width;
  p.closed = closed;
  return p;
}

TEST(StreamConstraints, AreTheDecodersPolylinesWithoutDecodingAChannel) {
  const auto bytes = streamWith({road({1, 1, 20.5, 7, 35, 28}, 1.5), road({3, 25, 10, 3, 30, 12, 3, 25}, 0.5, true)});
  StreamDecoder d;
  ASSERT_TRUE(d.feed(bytes));
  ASSERT_TRUE(d.complete());
  std::vector<constraint::Polyline> read;
  const codec::Status st = readStreamConstraints(bytes, read);
  ASSERT_TRUE(st.ok) << st.message;
  ASSERT_EQ(read.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(read[i].coords, d.constraints()[i].coords);
    EXPECT_EQ(read[i].values, d.constraints()[i].values);
    EXPECT_EQ(read[i].width, d.constraints()[i].width);
    EXPECT_EQ(read[i].closed, d.constraints()[i].closed);
  }
  EXPECT_TRUE(read[1].closed);
  EXPECT_DOUBLE_EQ(read[0].coords[2], 20.5);
}

TEST(StreamConstraints, AStreamWithoutThemHasNone) {
  std::vector<constraint::Polyline> read{road({0, 0, 1, 1}, 1)};
  const codec::Status st = readStreamConstraints(streamWith({}), read);
  EXPECT_TRUE(st.ok) << st.message;
  EXPECT_TRUE(read.empty());
}

TEST(StreamConstraints, ADamagedOrTruncatedSectionIsNamedWithItsOffset) {
  auto bytes = streamWith({road({1, 1, 20, 7, 35, 28}, 1.5)});
  StreamHeader h;
  ASSERT_TRUE(parseHeader(bytes, h).ok);
  ASSERT_GT(h.constraints.length, 0u);
  std::vector<constraint::Polyline> read;
  auto damaged = bytes;
  damaged[std::size_t(h.constraints.offset + h.constraints.length / 2)] ^= 0x5A;
  codec::Status st = readStreamConstraints(damaged, read);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("constraints: CRC mismatch"), std::string::npos) << st.message;
  EXPECT_EQ(st.byteOffset, h.constraints.offset);
  EXPECT_TRUE(read.empty());
  const std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 3);
  st = readStreamConstraints(cut, read);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("constraints: the section ends at byte"), std::string::npos) << st.message;
  EXPECT_EQ(st.byteOffset, cut.size());
  st = readStreamConstraints(std::span(bytes).first(5), read);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("header"), std::string::npos) << st.message;
}

} // namespace
} // namespace splinewave::stream
