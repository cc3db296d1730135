// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 12's memory bound for `decompress` of a 3-D grid, counted exactly: this executable
// replaces the global operator new / delete (allocation_counter.hpp) to track the live bytes of
// every C++ allocation and their peak, and checks that decoding a stream and writing the volume (app::writeDecodedGrid,
// what `splinewave decompress` runs) never holds more than 4× the float32 size of the samples
// (16 bytes a sample) beyond what was live before. Its own executable: the replacement would
// count every other test's allocations too. (Allocations inside C libraries — zlib's deflate
// state, a few hundred KB — are not counted.)
#include "allocation_counter.hpp"
#include "test_grids.hpp"

#include "splinewave/app/decoded_output.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace splinewave {
namespace {

using testing::testVolume;

/// The stream, compressed once (at defaults: every coefficient kept, 12-bit quantisation).
const std::vector<std::uint8_t>& testStream() {
  static const std::vector<std::uint8_t> bytes = compress::compressGrid(testVolume(), compress::CompressSettings{});
  return bytes;
}

std::string outputPath(const std::string& name) {
  return (std::filesystem::path(SPLINEWAVE_TEST_OUTPUT_DIR) / name).string();
}

using testing::peakAbove;

constexpr std::size_t kSamples = testing::kVolumeSamples;
constexpr std::size_t kBound = 4 * sizeof(float) * kSamples; // issue 12: 4× the float32 input

class DecompressMemory : public ::testing::TestWithParam<std::string> {};

TEST_P(DecompressMemory, DecodeAndWriteStayWithinFourTimesTheFloat32Input) {
  const auto& bytes = testStream();
  const std::string path = outputPath("decompress_memory." + GetParam());
  const std::size_t peak = peakAbove([&] {
    stream::StreamDecoder decoder;
    decoder.feed(bytes);
    ASSERT_TRUE(decoder.finish().ok);
    app::writeDecodedGrid(decoder, decoder.header().channels.size(), path);
  });
  EXPECT_LE(peak, kBound) << "peak " << double(peak) / double(kSamples) << " bytes a sample";
  std::cout << "stream: " << bytes.size() << " bytes\n";
  std::cout << "decompress to ." << GetParam() << ": peak " << peak << " bytes, " << double(peak) / double(kSamples)
            << " bytes a sample (bound " << kBound / kSamples << ")\n";

  // What was written is what the whole-grid decode gives, rounded to the source type.
  const grid::Grid written = io::readGrid(path);
  const grid::Grid decoded = stream::decodeGrid(bytes, "test");
  ASSERT_EQ(written.values.size(), decoded.values.size());
  for (std::size_t i = 0; i < decoded.values.size(); ++i)
    ASSERT_EQ(written.values[i], decoded.outputValue(decoded.values[i])) << "sample " << i;
}

INSTANTIATE_TEST_SUITE_P(Formats, DecompressMemory, ::testing::Values("nii.gz", "raw"));

TEST(DecompressMemoryCount, TheCounterSeesAWholeGrid) {
  // The instrument can fail: holding the decoded grid (float64 values, 8 bytes a sample) and
  // writing it the pre-issue-12 way shows up in the count.
  const auto& bytes = testStream();
  const std::size_t peak = peakAbove([&] {
    const grid::Grid g = stream::decodeGrid(bytes, "test");
    io::writeGrid(g, outputPath("decompress_memory_whole.nii"));
  });
  EXPECT_GE(peak, 8 * kSamples);
}

} // namespace
} // namespace splinewave
