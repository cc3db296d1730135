// SPDX-License-Identifier: AGPL-3.0-or-later
// Opening a source: a stream opened by openSource is the only holder of its decoder, so reading
// its samples once (Source::readSamplesOnce) builds the final field from the same synthesis and
// lets the decoded channels go; a source over a decoder that others hold never touches it.
#include "splinewave/app/source.hpp"
#include "splinewave/compress/compressor.hpp"

#include "core/test_data.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace splinewave::app {
namespace {

grid::Grid smallVolume() {
  grid::Grid g = grid::Grid::filled({21, 18, 15});
  for (std::size_t i = 0; i < g.values.size(); ++i) g.values[i] = double((i * 37) % 101) + 0.01 * double(i);
  return g;
}

std::vector<std::uint8_t> smallStream() { return compress::compressGrid(smallVolume(), compress::CompressSettings{}); }

std::vector<double> slabValues(const stream::StreamDecoder& d, std::size_t channels) {
  std::vector<double> v;
  d.evaluateSlabs(channels, [&](std::size_t, std::span<const double> s) { v.insert(v.end(), s.begin(), s.end()); });
  return v;
}

TEST(Source, AnOpenedStreamReadsItsSamplesOnceWithItsFinalFieldAndReleasesTheChannels) {
  const auto bytes = smallStream();
  const std::string path = test::testOutputPath("source_release.swv");
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  stream::StreamDecoder reference;
  ASSERT_TRUE(reference.feed(bytes));
  const std::size_t channels = reference.header().channels.size();

  const Source s = openSource(path, 0, false);
  ASSERT_TRUE(s.ownDecoder);
  EXPECT_EQ(s.ownDecoder.get(), s.decoder.get());
  std::vector<double> values;
  s.readSamplesOnce([&](std::size_t first, std::span<const double> v) {
    EXPECT_EQ(first, values.size());
    values.insert(values.end(), v.begin(), v.end());
  });
  EXPECT_EQ(values, slabValues(reference, channels));
  EXPECT_TRUE(s.decoder->channelsReleased());
  // The field came from the same synthesis, bit for bit; the header still answers.
  EXPECT_EQ(s.finalField().coefficients().data, reference.field(channels).coefficients().data);
  EXPECT_EQ(s.decoder->channelsDecoded(), channels);
  EXPECT_EQ(s.decoder->header().valueMax, reference.header().valueMax);
}

TEST(Source, ASourceOverASharedDecoderLeavesItsChannelsAlone) {
  const auto bytes = smallStream();
  auto decoder = std::make_shared<stream::StreamDecoder>();
  ASSERT_TRUE(decoder->feed(bytes));
  const std::size_t channels = decoder->header().channels.size();
  const std::vector<double> before = slabValues(*decoder, channels);
  const Source s = streamSource(decoder, 0, "shared", false, false);
  EXPECT_FALSE(s.ownDecoder);
  std::vector<double> values;
  s.readSamplesOnce([&](std::size_t, std::span<const double> v) { values.insert(values.end(), v.begin(), v.end()); });
  EXPECT_EQ(values, before);
  EXPECT_FALSE(decoder->channelsReleased());
  EXPECT_EQ(s.finalField().coefficients().data, decoder->field(channels).coefficients().data);
  EXPECT_EQ(slabValues(*decoder, channels), before); // the studio's decoder still decodes
}

} // namespace
} // namespace splinewave::app
