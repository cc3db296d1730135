// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 12's memory bound for `iso` of a volume: `splinewave iso` of a default stream on the
// full lattice (bspline-mc, the surfaces streamed to an OBJ file) peaks at most 4× the float32
// size of the samples (16 bytes a sample) above the process's own footprint (`splinewave
// settings`), measured as scripts/bench_scale.py measures it: the peak resident size of the
// command, run as a child process. The volume has the sample MRI's dims (181 × 217 × 181, 7.1 M
// voxels), the size at which the fixed costs and the decoder's leftovers took it over the bound.
#include "command_peak.hpp"
#include "test_grids.hpp"

#include "splinewave/io/grid_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace splinewave {
namespace {

std::string outputPath(const std::string& name) {
  return (std::filesystem::path(SPLINEWAVE_TEST_OUTPUT_DIR) / name).string();
}

/// testing::testVolume with a texture of ±20 on every voxel (a hash of its index): its finest
/// channel is as busy as the MRI's, whose decoding leaves the largest temporaries.
grid::Grid texturedVolume(std::size_t nx, std::size_t ny, std::size_t nz) {
  grid::Grid g = testing::testVolume(nx, ny, nz);
  for (std::size_t i = 0; i < g.values.size(); ++i) {
    const std::uint64_t h = (std::uint64_t(i) + 1) * 0x9E3779B97F4A7C15ull;
    g.values[i] += double((h >> 40) % 41) - 20.0;
  }
  return g;
}

TEST(IsoMemory, IsosurfaceOfAnMriSizedVolumeStaysWithinFourTimesTheFloat32Input) {
  constexpr std::size_t nx = 181, ny = 217, nz = 181, samples = nx * ny * nz;
  const std::string input = outputPath("iso_memory_volume.raw"), stream = input + ".swv";
  io::writeGrid(texturedVolume(nx, ny, nz), input);
  ASSERT_TRUE(testing::commandPeak({"compress", input, "-o", stream})) << SPLINEWAVE_CLI << " compress did not run";
  const std::optional<std::size_t> base = testing::commandBase();
  const std::optional<std::size_t> peak = testing::commandPeak({"iso", stream, "-o", outputPath("iso_memory.obj"), "--tau", "400"});
  ASSERT_TRUE(base && peak) << SPLINEWAVE_CLI << " did not run";
  const std::size_t added = *peak > *base ? *peak - *base : 0, bound = 4 * sizeof(float) * samples;
  EXPECT_LE(added, bound) << "peak " << double(added) / double(samples) << " bytes a sample";
  // The measure sees the work: the final field alone is 8 bytes a coefficient.
  EXPECT_GE(added, 8 * samples);
  std::cout << "`splinewave iso` peaks " << added << " bytes above `splinewave settings`, "
            << double(added) / double(samples) << " bytes a sample (bound 16)\n";
}

} // namespace
} // namespace splinewave
