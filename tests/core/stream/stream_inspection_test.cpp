// SPDX-License-Identifier: AGPL-3.0-or-later
// Whole-stream inspection: a valid stream's index and counts, the quantised integers it returns,
// and damage reported per section with byte offsets (never thrown).
#include "splinewave/compress/compressor.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/stream/stream_inspection.hpp"

#include <gtest/gtest.h>

namespace splinewave::stream {
namespace {

std::vector<std::uint8_t> stream(Coder coder) {
  grid::Grid g = grid::Grid::filled({17, 13}, 0.0);
  for (std::size_t j = 0; j < 13; ++j)
    for (std::size_t i = 0; i < 17; ++i) g.values[i + 17 * j] = double((i * 5 + j * 11) % 13) + 0.5 * double(j);
  compress::CompressSettings s;
  s.levels = 2;
  s.quantBits = 10;
  s.coder = coder;
  return compress::compressGrid(g, s);
}

TEST(StreamInspection, AValidStreamHasEveryChannelOkAndItsCounts) {
  for (Coder coder : {Coder::Paper, Coder::Context}) {
    const auto bytes = stream(coder);
    StreamInspection in;
    std::vector<std::vector<std::int32_t>> q;
    ASSERT_TRUE(inspectStream(bytes, in, &q).ok);
    EXPECT_TRUE(in.valid());
    EXPECT_EQ(in.header.coder, coder);
    ASSERT_EQ(in.channels.size(), 3u);
    std::size_t total = 0;
    for (std::size_t c = 0; c < in.channels.size(); ++c) {
      EXPECT_TRUE(in.channels[c].ok);
      EXPECT_EQ(q[c].size(), in.channels[c].coefficients);
      std::size_t nonzero = 0;
      for (auto v : q[c]) nonzero += v != 0;
      EXPECT_EQ(nonzero, in.channels[c].nonzero);
      total += in.channels[c].coefficients;
    }
    EXPECT_EQ(total, in.totalCoefficients);
  }
}

TEST(StreamInspection, AFlippedByteInAChannelNamesThatChannelAndItsOffset) {
  auto bytes = stream(Coder::Paper);
  StreamInspection clean;
  ASSERT_TRUE(inspectStream(bytes, clean).ok);
  const Section s = clean.header.channels[1];
  bytes[std::size_t(s.offset + s.length / 2)] ^= 0x5a;
  StreamInspection in;
  ASSERT_TRUE(inspectStream(bytes, in).ok);
  EXPECT_FALSE(in.valid());
  ASSERT_EQ(in.badChannels, std::vector<std::size_t>{1});
  EXPECT_NE(in.channels[1].problem.find("CRC mismatch"), std::string::npos);
  EXPECT_NE(in.channels[1].problem.find("byte offset " + std::to_string(s.offset)), std::string::npos);
}

TEST(StreamInspection, RejectsWhatIsNotAStreamWithAnOffset) {
  std::vector<std::uint8_t> junk(100, 7);
  StreamInspection in;
  const codec::Status st = inspectStream(junk, in);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("bad magic"), std::string::npos);
  auto bytes = stream(Coder::Paper);
  bytes.resize(10);
  EXPECT_FALSE(inspectStream(bytes, in).ok);
}

TEST(StreamInspection, TrailingBytesAreAProblem) {
  auto bytes = stream(Coder::Context);
  bytes.push_back(0);
  StreamInspection in;
  ASSERT_TRUE(inspectStream(bytes, in).ok);
  ASSERT_EQ(in.problems.size(), 1u);
  EXPECT_NE(in.problems[0].find("trailing"), std::string::npos);
}

} // namespace
} // namespace splinewave::stream
