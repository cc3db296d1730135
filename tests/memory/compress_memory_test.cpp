// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 12's memory bound for `compress`: `splinewave compress` of an int16 volume or terrain at
// the defaults — reading the file, transforming, searching nothing, coding, verifying — peaks at
// most 4× the float32 size of the samples (16 bytes a sample) above the process's own footprint
// (`splinewave settings`), measured as scripts/bench_scale.py measures it: the peak resident
// size of the command, run as a child process.
//
// Resident size, not an allocation count: the final quantisation gives the Mallat array's pages
// back as it reads them (codec::quantizeConsuming), which counting allocations cannot see — it
// would count the array whole until it is freed, about 1.5 bytes a sample over the bound. And
// the command as it ships, with its allocator settings (util::tuneAllocator) and reader.
#include "command_peak.hpp"
#include "test_grids.hpp"

#include "splinewave/compress/compressor.hpp"
#include "splinewave/io/grid_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace splinewave {
namespace {

std::string outputPath(const std::string& name) {
  return (std::filesystem::path(SPLINEWAVE_TEST_OUTPUT_DIR) / name).string();
}

struct Case {
  const char* name;
  grid::Grid (*make)();
  std::size_t samples;
};

// About 10 M samples, as the large data are: below a few million, fixed costs (the libraries'
// buffers, the allocator's 64 MiB heap step) are a visible share of the peak.
grid::Grid volume() { return testing::testVolume(240, 220, 200); }
grid::Grid terrain() { return testing::testTerrain(3400, 3000); }

class CompressMemory : public ::testing::TestWithParam<Case> {};

TEST_P(CompressMemory, CompressStaysWithinFourTimesTheFloat32Input) {
  const Case& c = GetParam();
  const std::string input = outputPath(std::string("compress_memory_") + c.name + ".raw");
  io::writeGrid(c.make(), input);
  // The process's own footprint (libraries loaded), as scripts/bench_scale.py counts it.
  const std::optional<std::size_t> base = testing::commandBase();
  const std::optional<std::size_t> peak = testing::commandPeak({"compress", input, "-o", input + ".swv"});
  ASSERT_TRUE(base && peak) << SPLINEWAVE_CLI << " did not run";
  const std::size_t added = *peak > *base ? *peak - *base : 0, bound = 4 * sizeof(float) * c.samples;
  EXPECT_LE(added, bound) << "peak " << double(added) / double(c.samples) << " bytes a sample";
  // The measure sees the work: the transform's one float64 array alone is 8 bytes a coefficient.
  EXPECT_GE(added, 8 * c.samples);
  std::cout << c.name << ": `splinewave compress` peaks " << added << " bytes above `splinewave settings`, "
            << double(added) / double(c.samples) << " bytes a sample (bound 16)\n";
}

INSTANTIATE_TEST_SUITE_P(Grids, CompressMemory,
                         ::testing::Values(Case{"volume", volume, 240 * 220 * 200}, Case{"terrain", terrain, 3400 * 3000}),
                         [](const auto& info) { return std::string(info.param.name); });

/// compressGrid(Grid&&) gives the stream and report of compressGrid(const Grid&).
void expectTakingTheGridChangesNothing(grid::Grid (*make)()) {
  compress::CompressReport taken, kept;
  const std::vector<std::uint8_t> bytes = compress::compressGrid(make(), compress::CompressSettings{}, &taken);
  const grid::Grid g = make();
  EXPECT_EQ(bytes, compress::compressGrid(g, compress::CompressSettings{}, &kept));
  EXPECT_EQ(taken.psnrDb, kept.psnrDb);
  EXPECT_EQ(taken.rmse, kept.rmse);
  EXPECT_EQ(taken.maxAbsError, kept.maxAbsError);
}

TEST(CompressTakingTheGrid, SameStreamAndReportForAVolume) {
  expectTakingTheGridChangesNothing([] { return testing::testVolume(); });
}

TEST(CompressTakingTheGrid, SameStreamAndReportForATerrain) {
  expectTakingTheGridChangesNothing([] { return testing::testTerrain(1700, 1500); });
}

} // namespace
} // namespace splinewave
