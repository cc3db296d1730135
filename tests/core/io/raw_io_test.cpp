// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/io/raw_io.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "core/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

using namespace splinewave;
using splinewave::test::testOutputPath;

namespace {

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

void writeBytes(const std::string& path, std::size_t count) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  std::string zeros(count, '\0');
  out.write(zeros.data(), std::streamsize(zeros.size()));
}

/// The FileError message readGrid throws for \p path ("" if none).
using splinewave::test::readError;

grid::Grid rampGrid(std::vector<std::size_t> dims, grid::ValueType type) {
  grid::Grid g = grid::Grid::filled(std::move(dims));
  for (std::size_t i = 0; i < g.values.size(); ++i) g.values[i] = double(i % 200) - 50.0;
  g.sourceType = type;
  for (std::size_t a = 0; a < g.rank(); ++a) g.spacing[a] = 0.5 + a, g.origin[a] = -1.0 * a;
  return g;
}

} // namespace

TEST(RawIo, RawSidecarRoundTripIsExactForEveryType) {
  using grid::ValueType;
  for (ValueType t : {ValueType::Int8, ValueType::Int16, ValueType::Int32, ValueType::Float32,
                      ValueType::Float64}) {
    grid::Grid g = rampGrid({5, 4, 3}, t);
    const std::string path = testOutputPath(std::string("raw_roundtrip_") + grid::valueTypeName(t) + ".raw");
    io::writeGrid(g, path);
    const grid::Grid r = io::readGrid(path);
    EXPECT_EQ(r.dims, g.dims);
    EXPECT_EQ(r.sourceType, t);
    EXPECT_EQ(r.spacing, g.spacing);
    EXPECT_EQ(r.origin, g.origin);
    if (t == ValueType::Int8) {
      for (std::size_t i = 0; i < g.values.size(); ++i)
        ASSERT_EQ(r.values[i], std::clamp(g.values[i], -128.0, 127.0)) << i;
    } else {
      EXPECT_EQ(r.values, g.values);
    }
    EXPECT_TRUE(r.noData.empty());
  }
}

TEST(RawIo, UnsignedTypesRoundAndClamp) {
  grid::Grid g = grid::Grid::filled({4});
  g.values = {-3.0, 2.4, 2.6, 1e6};
  g.sourceType = grid::ValueType::UInt8;
  const std::string path = testOutputPath("raw_clamp_uint8.raw");
  io::writeGrid(g, path);
  EXPECT_EQ(io::readGrid(path).values, (std::vector<double>{0, 2, 3, 255}));
  g.sourceType = grid::ValueType::UInt16;
  io::writeGrid(g, path);
  EXPECT_EQ(io::readGrid(path).values, (std::vector<double>{0, 2, 3, 65535}));
  g.sourceType = grid::ValueType::UInt32;
  io::writeGrid(g, path);
  EXPECT_EQ(io::readGrid(path).values, (std::vector<double>{0, 2, 3, 1e6}));
}

TEST(RawIo, NoDataPositionsSurviveRoundTrip) {
  for (grid::ValueType t : {grid::ValueType::Int16, grid::ValueType::Float32}) {
    grid::Grid g = rampGrid({6, 5}, t);
    g.noData.assign(g.size(), 0);
    g.noData[0] = g.noData[7] = g.noData[29] = 1;
    const std::string path = testOutputPath("raw_nodata.raw");
    io::writeGrid(g, path);
    const grid::Grid r = io::readGrid(path);
    EXPECT_EQ(r.noData, g.noData);
    ASSERT_TRUE(r.noDataValue.has_value());
    if (t == grid::ValueType::Int16) {
      EXPECT_EQ(*r.noDataValue, -32768.0);
    }
    for (std::size_t i = 0; i < g.size(); ++i)
      if (!g.noData[i]) {
        EXPECT_EQ(r.values[i], g.values[i]);
      }
  }
}

TEST(RawIo, ReadsBigEndianAndAcceptsEitherFileName) {
  const std::string base = testOutputPath("raw_big_endian");
  writeText(base + ".json", R"({"dims": [2], "type": "int16", "byte_order": "big", "extra": {"ignored": true}})");
  {
    std::ofstream out(base + ".raw", std::ios::binary);
    const unsigned char bytes[] = {0x01, 0x02, 0xff, 0xfe}; // 258, -2
    out.write(reinterpret_cast<const char*>(bytes), 4);
  }
  for (const std::string& name : {base + ".raw", base + ".json"}) {
    const grid::Grid g = io::readGrid(name);
    EXPECT_EQ(g.values, (std::vector<double>{258, -2}));
    EXPECT_EQ(g.spacing, (std::vector<double>{1.0}));
    EXPECT_EQ(g.origin, (std::vector<double>{0.0}));
  }
}

TEST(RawIo, ComponentsAreKeptAndWritten) {
  grid::Grid g = rampGrid({3, 2, 3}, grid::ValueType::Float64);
  g.components = {"x", "y", "z"};
  const std::string path = testOutputPath("raw_components.raw");
  io::writeGrid(g, path);
  EXPECT_EQ(io::readGrid(path).components, g.components);
}

TEST(RawIo, SidecarIsWrittenLastAndNoTemporariesRemain) {
  grid::Grid g = rampGrid({8}, grid::ValueType::Float64);
  const std::string path = testOutputPath("raw_atomic.raw");
  io::writeGrid(g, path);
  for (const auto& entry : std::filesystem::directory_iterator(SPLINEWAVE_TEST_OUTPUT_DIR))
    EXPECT_EQ(entry.path().string().find("raw_atomic.raw.tmp-"), std::string::npos) << entry.path();
  EXPECT_LE(std::filesystem::last_write_time(path),
            std::filesystem::last_write_time(testOutputPath("raw_atomic.json")));
}

TEST(RawIo, RejectsSizeMismatchStatingBothNumbers) {
  const std::string base = testOutputPath("raw_bad_size");
  writeText(base + ".json", R"({"dims": [10, 10, 10], "type": "int16"})");
  writeBytes(base + ".raw", 1999);
  const std::string msg = readError(base + ".raw");
  EXPECT_NE(msg.find("raw_bad_size.raw"), std::string::npos) << msg;
  EXPECT_NE(msg.find("size mismatch"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2000"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1999"), std::string::npos) << msg;
}

TEST(RawIo, RejectsZeroDim) {
  const std::string base = testOutputPath("raw_zero_dim");
  writeText(base + ".json", R"({"dims": [10, 0], "type": "uint8"})");
  writeBytes(base + ".raw", 0);
  const std::string msg = readError(base + ".raw");
  EXPECT_NE(msg.find("raw_zero_dim.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("invalid dims 10x0"), std::string::npos) << msg;
}

TEST(RawIo, RejectsHugeDimsBeforeAllocating) {
  const std::string base = testOutputPath("raw_huge_dims");
  writeText(base + ".json", R"({"dims": [1099511627776], "type": "float64"})"); // 2^40
  writeBytes(base + ".raw", 8);
  const std::string msg = readError(base + ".json");
  EXPECT_NE(msg.find("raw_huge_dims.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("invalid dims 1099511627776"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2^34"), std::string::npos) << msg;
}

TEST(RawIo, RejectsUnsupportedTypeNamingIt) {
  const std::string base = testOutputPath("raw_bad_type");
  writeText(base + ".json", R"({"dims": [4], "type": "complex64"})");
  writeBytes(base + ".raw", 32);
  const std::string msg = readError(base + ".raw");
  EXPECT_NE(msg.find("raw_bad_type.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unsupported value type \"complex64\""), std::string::npos) << msg;
}

TEST(RawIo, RejectsMissingSidecar) {
  const std::string base = testOutputPath("raw_no_sidecar");
  std::filesystem::remove(base + ".json");
  writeBytes(base + ".raw", 8);
  const std::string msg = readError(base + ".raw");
  EXPECT_NE(msg.find("raw_no_sidecar.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing sidecar"), std::string::npos) << msg;
}

TEST(RawIo, RejectsMalformedJsonWithBytePosition) {
  const std::string base = testOutputPath("raw_bad_json");
  writeText(base + ".json", R"({"dims": [4], "type": })");
  writeBytes(base + ".raw", 4);
  const std::string msg = readError(base + ".raw");
  EXPECT_NE(msg.find("raw_bad_json.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed JSON at byte 23"), std::string::npos) << msg;
}

TEST(RawIo, RejectsMissingDataFile) {
  const std::string base = testOutputPath("raw_missing");
  std::filesystem::remove(base + ".raw");
  writeText(base + ".json", R"({"dims": [4], "type": "uint8"})");
  const std::string msg = readError(base + ".json");
  EXPECT_NE(msg.find("raw_missing.raw"), std::string::npos) << msg;
  EXPECT_NE(msg.find("file not found"), std::string::npos) << msg;
}

TEST(RawIo, RejectsSpacingOfWrongLength) {
  const std::string base = testOutputPath("raw_bad_spacing");
  writeText(base + ".json", R"({"dims": [2, 2], "type": "uint8", "spacing": [1]})");
  writeBytes(base + ".raw", 4);
  const std::string msg = readError(base + ".raw");
  EXPECT_NE(msg.find("\"spacing\" must be an array of 2 numbers"), std::string::npos) << msg;
}

TEST(RawIo, ReadsTheGeneratedGobletControlMesh) {
  const grid::Grid g = io::readGrid(test::sampleDataPath("parametric/goblet.json"));
  EXPECT_EQ(g.dims, (std::vector<std::size_t>{100, 100, 3}));
  EXPECT_EQ(g.components, (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(g.sourceType, grid::ValueType::Float64);
  const auto [lo, hi] = g.valueRange();
  EXPECT_LT(lo, -1.0);
  EXPECT_GT(hi, 2.0); // the cup rim is above z = 2
}

TEST(RawIo, ReadsTheGeneratedCurves) {
  const grid::Grid s = io::readGrid(test::sampleDataPath("curve/spiral.raw"));
  EXPECT_EQ(s.dims, (std::vector<std::size_t>{1000}));
  EXPECT_NEAR(s.values[0], 1.0, 1e-12);
  const grid::Grid c = io::readGrid(test::sampleDataPath("curve/spiral_xy.raw"));
  EXPECT_EQ(c.dims, (std::vector<std::size_t>{500, 2}));
  EXPECT_EQ(c.components, (std::vector<std::string>{"x", "y"}));
}
