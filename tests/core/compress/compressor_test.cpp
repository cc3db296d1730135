// SPDX-License-Identifier: AGPL-3.0-or-later
// The compression pipeline end to end: targets, prefixes, metadata, no-data, constraints.
#include "splinewave/compress/compressor.hpp"
#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/wavelet/sample_transform.hpp"

#include "core/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

namespace splinewave::compress {
namespace {

grid::Grid synthetic(std::vector<std::size_t> dims, unsigned seed = 1) {
  grid::Grid g = grid::Grid::filled(dims, 0.0);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    std::size_t rest = i;
    double v = 0.0;
    for (std::size_t a = 0; a < dims.size(); ++a) {
      const double x = double(rest % dims[a]) / double(dims[a]);
      rest /= dims[a];
      v += 100.0 * std::sin(4.0 * x + double(a)) + 30.0 * std::cos(11.0 * x * x);
    }
    g.values[i] = v + noise(rng);
  }
  g.sourceType = grid::ValueType::Float32;
  return g;
}

TEST(Compressor, KeepAllRoundTripIsNearLosslessAtHighBits) {
  const grid::Grid g = synthetic({53, 41});
  CompressSettings s;
  s.quantBits = 24;
  CompressReport r;
  const auto bytes = compressGrid(g, s, &r);
  const grid::Grid d = stream::decodeGrid(bytes, "test");
  ASSERT_EQ(d.dims, g.dims);
  EXPECT_GT(compareGrids(g, d).psnrDb, 100.0);
  EXPECT_EQ(r.compressedBytes, bytes.size());
  EXPECT_EQ(r.keptCoefficients, r.totalCoefficients);
}

TEST(Compressor, KeepFractionKeepsThatManyCoefficients) {
  const grid::Grid g = synthetic({65, 49});
  CompressSettings s;
  s.target = TargetKind::KeepFraction;
  s.targetValue = 0.1;
  CompressReport r;
  compressGrid(g, s, &r);
  EXPECT_NEAR(double(r.keptCoefficients) / double(r.totalCoefficients), 0.1, 0.002);
  std::size_t nonzero = 0;
  for (const auto& c : r.channels) nonzero += c.nonzero;
  EXPECT_LE(nonzero, r.keptCoefficients);
}

/// Target-PSNR mode on a real file: every target met within ±0.1 dB, as measured on the decode.
/// \p g decoded from \p bytes as `decompress` writes it: in the source's value type.
grid::Grid decodedAsWritten(const grid::Grid& g, const std::vector<std::uint8_t>& bytes) {
  grid::Grid d = stream::decodeGrid(bytes, "test");
  for (double& v : d.values) v = g.outputValue(v);
  return d;
}

void expectPsnrTargetsMet(const std::string& relative, std::initializer_list<double> targets,
                          OracleMethod oracle = OracleMethod::Greedy, int levels = -1,
                          stream::Coder coder = stream::Coder::Paper) {
  const std::string path = test::sampleDataPath(relative);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const grid::Grid g = io::readGrid(path);
  for (double target : targets) {
    CompressSettings s;
    s.target = TargetKind::Psnr;
    s.targetValue = target;
    s.quantBits = 0;
    s.oracle = oracle;
    s.levels = levels;
    s.coder = coder;
    CompressReport r;
    const auto bytes = compressGrid(g, s, &r);
    const double measured = compareGrids(g, decodedAsWritten(g, bytes)).psnrDb;
    EXPECT_NEAR(measured, target, 0.1) << relative << ", target " << target;
    EXPECT_NEAR(r.psnrDb, measured, 1e-9);
  }
}

TEST(Compressor, TargetPsnrLandsWithinATenthOfADecibelOnTheDem) {
  expectPsnrTargetsMet("terrain/jacksboro_fault_dem.tif", {35.0, 42.0, 50.0});
}

TEST(Compressor, TargetPsnrLandsWithinATenthOfADecibelOnTheMri) {
  // One target and the magnitude oracle: the greedy oracle's 7.7 M-coefficient run is what
  // GreedyOracle.GreedyErrorIsAtMostMagnitudeErrorOnFullMri exercises; here the point is the
  // quantisation-aware landing, and it keeps the test near a minute.
  // The default levels are given explicitly: the level search (tried with M and M + 1, covered on
  // the DEM) would double the run.
  expectPsnrTargetsMet("volume/colin27_t1_1mm.nii.gz", {44.0}, OracleMethod::Magnitude, 3);
}

TEST(Compressor, BitplanePsnrTargetLandsWithinATenthOfADecibelOnTheDecodedDem) {
  expectPsnrTargetsMet("terrain/jacksboro_fault_dem.tif", {35.0, 42.0, 50.0}, OracleMethod::Greedy, -1,
                       stream::Coder::Bitplane);
}

TEST(Compressor, BitplanePsnrTargetLandsWithinATenthOfADecibelOnTheDecodedMri) {
  expectPsnrTargetsMet("volume/colin27_t1_1mm.nii.gz", {44.0}, OracleMethod::Greedy, 3, stream::Coder::Bitplane);
}

TEST(Compressor, BitplaneRateTargetIsMetByTruncationFromBelow) {
  const grid::Grid g = synthetic({257, 193});
  double previous = 0;
  for (double bpp : {0.25, 0.5, 1.0, 2.0}) {
    CompressSettings s;
    s.target = TargetKind::Bpp;
    s.targetValue = bpp;
    s.quantBits = 0;
    s.coder = stream::Coder::Bitplane;
    CompressReport r;
    const auto bytes = compressGrid(g, s, &r);
    EXPECT_LE(r.bitsPerValue, bpp) << bpp;
    EXPECT_GE(r.bitsPerValue, 0.995 * bpp) << bpp;
    // More bytes, more dB — up to the synthetic noise floor (σ = 1, ≈ 53 dB), where it saturates.
    EXPECT_GT(r.psnrDb, std::min(previous, 52.0)) << bpp;
    previous = r.psnrDb;
    EXPECT_NEAR(compareGrids(g, decodedAsWritten(g, bytes)).psnrDb, r.psnrDb, 1e-9);
  }
}

TEST(Compressor, BitplaneStreamIsVersionTwoWithAPassTable) {
  const grid::Grid g = synthetic({65, 49});
  CompressSettings s;
  s.coder = stream::Coder::Bitplane;
  s.quantBits = 16;
  const auto bytes = compressGrid(g, s);
  stream::StreamHeader h;
  ASSERT_TRUE(stream::parseHeader(bytes, h).ok);
  EXPECT_EQ(bytes[4], 2);
  EXPECT_EQ(h.coder, stream::Coder::Bitplane);
  ASSERT_EQ(h.passes.size(), h.channels.size());
  for (std::size_t c = 0; c < h.channels.size(); ++c) {
    EXPECT_EQ(h.passes[c].ends.size(), codec::bitplanePassCount(h.passes[c].topPlane));
    EXPECT_EQ(h.passes[c].ends.empty() ? 0u : h.passes[c].ends.back(), h.channels[c].length);
  }
  EXPECT_GT(compareGrids(g, stream::decodeGrid(bytes, "test")).psnrDb, 60.0);
  // The paper's and the context coder's streams stay version 1.
  s.coder = stream::Coder::Context;
  EXPECT_EQ(compressGrid(g, s)[4], 1);
}

TEST(Compressor, RateTargetIsMetFromBelowWithinTwoPercent) {
  const grid::Grid g = synthetic({257, 193});
  for (double bpp : {0.25, 0.5, 1.0, 2.0}) {
    CompressSettings s;
    s.target = TargetKind::Bpp;
    s.targetValue = bpp;
    s.quantBits = 0;
    CompressReport r;
    compressGrid(g, s, &r);
    EXPECT_LE(r.bitsPerValue, bpp) << bpp;
    EXPECT_GE(r.bitsPerValue, 0.98 * bpp) << bpp;
  }
}

TEST(Compressor, RateTargetKeepsTheBetterOfTheDefaultAndOneMoreLevel) {
  // Without --levels a rate target tries M and M + 1 and keeps the higher PSNR: the result
  // equals the better of the two runs with the levels given.
  // 403 × 344 (the DEM's size): M = 5 pads 7 %, M = 6 pads 17 % but still keeps n_0 ≥ 3.
  const grid::Grid g = synthetic({403, 344});
  const int m = wavelet::defaultLevels({403, 344}, 4);
  ASSERT_EQ(m, 5);
  auto run = [&](int levels) {
    CompressSettings s;
    s.target = TargetKind::Bpp;
    s.targetValue = 0.5;
    s.quantBits = 0;
    s.levels = levels;
    CompressReport r;
    compressGrid(g, s, &r);
    return r;
  };
  const CompressReport automatic = run(-1), atM = run(m), atM1 = run(m + 1);
  EXPECT_EQ(automatic.psnrDb, std::max(atM.psnrDb, atM1.psnrDb));
  EXPECT_EQ(automatic.levels, atM.psnrDb >= atM1.psnrDb ? m : m + 1);
}

TEST(Compressor, BitplanePsnrTargetKeepsTheSmallerOfTheDefaultAndOneMoreLevel) {
  // The second level count is searched only below the first one's payload (one decode at that
  // payload decides whether it can win): the result is the smaller of the two runs with the
  // levels given, up to the searches' own ±0.02 dB stopping band, and always meets the target.
  const std::string path = test::sampleDataPath("terrain/jacksboro_fault_dem.tif");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const grid::Grid g = io::readGrid(path);
  const int m = wavelet::defaultLevels({g.dims[0], g.dims[1]}, 4);
  for (double target : {37.53, 52.9}) { // at these two the default M, then M + 1, is the smaller
    auto run = [&](int levels) {
      CompressSettings s;
      s.target = TargetKind::Psnr;
      s.targetValue = target;
      s.quantBits = 0;
      s.levels = levels;
      s.coder = stream::Coder::Bitplane;
      CompressReport r;
      const auto bytes = compressGrid(g, s, &r);
      EXPECT_GE(compareGrids(g, decodedAsWritten(g, bytes)).psnrDb, target - 1e-9) << levels;
      return r;
    };
    const CompressReport automatic = run(-1), atM = run(m), atM1 = run(m + 1);
    const double smaller = double(std::min(atM.compressedBytes, atM1.compressedBytes));
    EXPECT_LE(double(automatic.compressedBytes), 1.003 * smaller) << target;
    EXPECT_GE(double(automatic.compressedBytes), 0.997 * smaller) << target;
  }
}

TEST(Compressor, RateSearchOverBitsFindsTheBestWidthOnTheDem) {
  // The --bpp search walks a few bit widths from an estimate instead of trying all of them; on
  // the real DEM it must find what trying every width 6…16 finds (same levels, context coder).
  const std::string path = test::sampleDataPath("terrain/jacksboro_fault_dem.tif");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const grid::Grid g = io::readGrid(path);
  for (double bpp : {0.25, 1.0}) {
    auto run = [&](int bits) {
      CompressSettings s;
      s.target = TargetKind::Bpp;
      s.targetValue = bpp;
      s.quantBits = bits;
      s.levels = 5;
      s.coder = stream::Coder::Context;
      CompressReport r;
      compressGrid(g, s, &r);
      EXPECT_LE(r.bitsPerValue, bpp);
      return r.psnrDb;
    };
    double exhaustive = 0;
    for (int bits = 6; bits <= 16; ++bits) exhaustive = std::max(exhaustive, run(bits));
    EXPECT_GE(run(0), exhaustive - 1e-9) << bpp;
  }
}

TEST(Compressor, PrefixDecodingEqualsTruncatedFullDecoding) {
  const grid::Grid g = synthetic({45, 38});
  CompressSettings s;
  s.target = TargetKind::KeepFraction;
  s.targetValue = 0.3;
  const auto bytes = compressGrid(g, s);
  stream::StreamDecoder full;
  ASSERT_TRUE(full.feed(bytes));
  const auto& h = full.header();
  for (std::size_t c = 1; c <= h.channels.size(); ++c) {
    stream::StreamDecoder prefix;
    const std::size_t end = std::size_t(h.channels[c - 1].offset + h.channels[c - 1].length);
    // Feed one byte at a time.
    for (std::size_t i = 0; i < end; ++i) prefix.feed(std::span(bytes).subspan(i, 1));
    ASSERT_EQ(prefix.channelsDecoded(), c);
    const auto a = prefix.pyramid(c), b = full.pyramid(c);
    EXPECT_EQ(a.coarse.data, b.coarse.data);
    for (std::size_t j = 0; j < a.details.size(); ++j)
      for (std::size_t band = 0; band < a.details[j].size(); ++band) EXPECT_EQ(a.details[j][band].data, b.details[j][band].data);
    EXPECT_EQ(prefix.grid(c).values, full.grid(c).values);
  }
}

TEST(Compressor, ContextCoderIsSmallerAndDecodesProgressively) {
  const grid::Grid g = synthetic({97, 81});
  CompressSettings s;
  s.target = TargetKind::KeepFraction;
  s.targetValue = 0.2;
  const auto paper = compressGrid(g, s);
  s.coder = stream::Coder::Context;
  const auto context = compressGrid(g, s);
  EXPECT_LT(context.size(), paper.size());
  // Same quantised coefficients, so the same reconstruction.
  EXPECT_EQ(stream::decodeGrid(context, "ctx").values, stream::decodeGrid(paper, "paper").values);
  stream::StreamDecoder d;
  for (std::size_t i = 0; i < context.size(); i += 7) d.feed(std::span(context).subspan(i, std::min<std::size_t>(7, context.size() - i)));
  EXPECT_TRUE(d.finish().ok) << d.finish().message;
  EXPECT_EQ(d.header().coder, stream::Coder::Context);
}

TEST(Compressor, NoDataComesBackAsNoData) {
  grid::Grid g = synthetic({40, 30});
  g.noData.assign(g.size(), 0);
  for (std::size_t i = 300; i < 420; ++i) g.noData[i] = 1, g.values[i] = -9999;
  g.values[700] = std::nan("");
  const auto bytes = compressGrid(g, CompressSettings{});
  const grid::Grid d = stream::decodeGrid(bytes, "test");
  ASSERT_EQ(d.noData.size(), g.size());
  EXPECT_EQ(d.noDataCount(), 121u);
  EXPECT_TRUE(d.noData[700]);
  // The fill never poisons valid neighbours: PSNR stays high at 12 bits.
  grid::Grid valid = g;
  valid.noData[700] = 1;
  EXPECT_GT(compareGrids(valid, d).psnrDb, 50.0);
}

TEST(Compressor, KeepsGeoreferenceAndNiftiGeometry) {
  grid::Grid g = synthetic({20, 18});
  g.geo = grid::GeoReference{{-84.5, 0.001, 0, 36.5, 0, -0.001}, "GEOGCS[\"WGS 84\"]"};
  g.noDataValue = -32768;
  grid::Grid d = stream::decodeGrid(compressGrid(g, CompressSettings{}), "test");
  ASSERT_TRUE(d.geo);
  EXPECT_EQ(d.geo->geoTransform, g.geo->geoTransform);
  EXPECT_EQ(d.geo->projectionWkt, g.geo->projectionWkt);
  EXPECT_EQ(d.noDataValue, g.noDataValue);
  EXPECT_EQ(d.sourceType, g.sourceType);
}

TEST(Compressor, ConstraintsRoundTripBitExactly) {
  const grid::Grid g = synthetic({33, 29});
  CompressSettings s;
  constraint::Polyline line;
  line.coords = {1.5, 2.25, 10.0, 20.0, 10.0, 20.0, 31.999999999, 0.1};
  line.values = {std::nan(""), std::nan(""), std::nan(""), std::nan("")};
  line.width = 2.5;
  constraint::Polyline one;
  one.coords = {1e300, -1e-300};
  one.values = {123.456};
  s.constraints = {line, one};
  const auto bytes = compressGrid(g, s);
  stream::StreamDecoder d;
  d.feed(bytes);
  ASSERT_TRUE(d.complete());
  ASSERT_EQ(d.constraints().size(), 2u);
  EXPECT_EQ(d.constraints()[0].coords, line.coords);
  EXPECT_EQ(d.constraints()[0].width, 2.5);
  EXPECT_EQ(d.constraints()[1].coords, one.coords);
  EXPECT_EQ(d.constraints()[1].values, one.values);
  // Values were extracted from the data: the vertex at (10, 20) is a sample site.
  EXPECT_NEAR(d.constraints()[0].values[1], g.values[10 + 33 * 20], 1e-9);
}

TEST(Compressor, RejectsNanConstraintCoordinates) {
  const grid::Grid g = synthetic({20, 20});
  CompressSettings s;
  constraint::Polyline bad;
  bad.coords = {1, 2, std::nan(""), 3};
  bad.values = {0, 0};
  s.constraints = {bad};
  try {
    compressGrid(g, s);
    FAIL() << "expected an error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 1"), std::string::npos) << e.what();
  }
}

TEST(Compressor, WorksInOneAndThreeDimensions) {
  for (auto dims : {std::vector<std::size_t>{300}, std::vector<std::size_t>{21, 1, 17, 13}}) {
    const grid::Grid g = synthetic(dims);
    CompressSettings s;
    s.quantBits = 20;
    const grid::Grid d = stream::decodeGrid(compressGrid(g, s), "test");
    EXPECT_EQ(d.dims, g.dims);
    EXPECT_GT(compareGrids(g, d).psnrDb, 80.0);
  }
}

TEST(Compressor, CompressesTheRealDem) {
  const std::string path = test::sampleDataPath("terrain/jacksboro_fault_dem.tif");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no DEM";
  const grid::Grid g = io::readGrid(path);
  CompressSettings s;
  s.target = TargetKind::KeepFraction;
  s.targetValue = 0.05;
  s.levels = 7;
  s.quantBits = 10;
  CompressReport r;
  compressGrid(g, s, &r);
  EXPECT_GT(r.ratio, 10.0);
  EXPECT_GT(r.psnrDb, 35.0);
}

} // namespace
} // namespace splinewave::compress
