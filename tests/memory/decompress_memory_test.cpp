// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 12's memory bound for `decompress` of a 3-D grid, counted exactly: this executable
// replaces the global operator new / delete to track the live bytes of every C++ allocation and
// their peak, and checks that decoding a stream and writing the volume (app::writeDecodedGrid,
// what `splinewave decompress` runs) never holds more than 4× the float32 size of the samples
// (16 bytes a sample) beyond what was live before. Its own executable: the replacement would
// count every other test's allocations too. (Allocations inside C libraries — zlib's deflate
// state, a few hundred KB — are not counted.)
#include "splinewave/app/decoded_output.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/stream/stream_decoder.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <malloc.h>
#include <new>

namespace {

std::atomic<std::size_t> g_live{0}, g_peak{0};

void* counted(void* p) {
  if (!p) throw std::bad_alloc();
  const std::size_t now = g_live.fetch_add(malloc_usable_size(p)) + malloc_usable_size(p);
  std::size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
  return p;
}

void release(void* p) noexcept {
  if (!p) return;
  g_live.fetch_sub(malloc_usable_size(p));
  std::free(p);
}

void* alignedAlloc(std::size_t n, std::align_val_t a) {
  const std::size_t al = std::size_t(a);
  return std::aligned_alloc(al, (n + al - 1) / al * al);
}

} // namespace

void* operator new(std::size_t n) { return counted(std::malloc(n ? n : 1)); }
void* operator new[](std::size_t n) { return counted(std::malloc(n ? n : 1)); }
void* operator new(std::size_t n, std::align_val_t a) { return counted(alignedAlloc(n ? n : 1, a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted(alignedAlloc(n ? n : 1, a)); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }

namespace splinewave {
namespace {

/// A smooth int16 volume with some texture, compressing like the sample MRI does (a few bits a
/// voxel): 150 × 140 × 130 = 2.73 M voxels.
grid::Grid testVolume() {
  grid::Grid g = grid::Grid::filled({150, 140, 130});
  g.sourceType = grid::ValueType::Int16;
  for (std::size_t z = 0, i = 0; z < g.dims[2]; ++z)
    for (std::size_t y = 0; y < g.dims[1]; ++y)
      for (std::size_t x = 0; x < g.dims[0]; ++x, ++i) {
        const double r = std::hypot(double(x) - 75.0, double(y) - 70.0, double(z) - 60.0);
        g.values[i] = 800.0 * std::exp(-r * r / 2500.0) + 40.0 * std::sin(0.3 * double(x)) * std::cos(0.2 * double(y + z));
      }
  return g;
}

/// The stream, compressed once (at defaults: every coefficient kept, 12-bit quantisation).
const std::vector<std::uint8_t>& testStream() {
  static const std::vector<std::uint8_t> bytes = compress::compressGrid(testVolume(), compress::CompressSettings{});
  return bytes;
}

std::string outputPath(const std::string& name) {
  return (std::filesystem::path(SPLINEWAVE_TEST_OUTPUT_DIR) / name).string();
}

/// Peak bytes live above what was live at the start while \p run runs.
template <class F> std::size_t peakAbove(F&& run) {
  const std::size_t base = g_live.load();
  g_peak.store(base);
  run();
  return g_peak.load() - base;
}

constexpr std::size_t kSamples = 150 * 140 * 130;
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
