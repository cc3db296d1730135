// SPDX-License-Identifier: AGPL-3.0-or-later
// Component bundles: round trip, and every damage named by field and byte offset.
#include "splinewave/stream/component_bundle.hpp"

#include "splinewave/app/parametric_streams.hpp"
#include "splinewave/app/source.hpp"
#include "splinewave/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace splinewave;

namespace {

std::vector<std::uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

/// A torus patch as a parametric surface grid {nu, nv, 3}.
grid::Grid torus(std::size_t nu, std::size_t nv) {
  grid::Grid g = grid::Grid::filled({nu, nv, 3});
  g.components = {"x", "y", "z"};
  const std::size_t plane = nu * nv;
  for (std::size_t j = 0; j < nv; ++j)
    for (std::size_t i = 0; i < nu; ++i) {
      const double u = 2 * std::numbers::pi * double(i) / double(nu - 1), v = 2 * std::numbers::pi * double(j) / double(nv - 1);
      const double r = 3 + std::cos(v);
      g.values[i + nu * j] = r * std::cos(u);
      g.values[plane + i + nu * j] = r * std::sin(u);
      g.values[2 * plane + i + nu * j] = std::sin(v);
    }
  return g;
}

} // namespace

TEST(ComponentBundle, RoundTripsNamesAndRanges) {
  const auto a = bytesOf("first stream"), b = bytesOf("second"), c = bytesOf("3");
  const auto bundle = stream::writeComponentBundle({"x", "y", "zz"}, {a, b, c});
  ASSERT_TRUE(stream::isComponentBundle(bundle));
  std::vector<stream::BundleComponent> parts;
  ASSERT_TRUE(stream::readComponentBundle(bundle, parts).ok);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[2].name, "zz");
  EXPECT_EQ(std::vector<std::uint8_t>(bundle.begin() + std::ptrdiff_t(parts[1].offset),
                                      bundle.begin() + std::ptrdiff_t(parts[1].offset + parts[1].length)),
            b);
  EXPECT_EQ(parts[2].offset + parts[2].length, bundle.size());
}

TEST(ComponentBundle, RejectsDamageWithOffsets) {
  const auto a = bytesOf("abc");
  const auto bundle = stream::writeComponentBundle({"x"}, {a});
  std::vector<stream::BundleComponent> parts;
  // Truncated: the stream does not end at the end of the file.
  auto cut = bundle;
  cut.pop_back();
  auto st = stream::readComponentBundle(cut, parts);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("truncated"), std::string::npos) << st.message;
  // Trailing bytes.
  auto longer = bundle;
  longer.push_back(0);
  EXPECT_NE(stream::readComponentBundle(longer, parts).message.find("trailing"), std::string::npos);
  // A flipped directory byte: the CRC.
  auto flipped = bundle;
  flipped[9] ^= 1; // the name
  st = stream::readComponentBundle(flipped, parts);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("CRC"), std::string::npos) << st.message;
  // Count 0 at byte 6, version 2 at byte 4.
  auto zero = bundle;
  zero[6] = 0;
  st = stream::readComponentBundle(zero, parts);
  EXPECT_EQ(st.byteOffset, 6u) << st.message;
  auto version = bundle;
  version[4] = 2;
  st = stream::readComponentBundle(version, parts);
  EXPECT_EQ(st.byteOffset, 4u) << st.message;
  // Every prefix fails cleanly, never reads past the end.
  for (std::size_t n = 0; n < bundle.size(); ++n)
    EXPECT_FALSE(stream::readComponentBundle(std::span(bundle).first(n), parts).ok) << n;
  EXPECT_THROW(stream::writeComponentBundle({"x", "y"}, {a}), InvalidArgument);
  EXPECT_THROW(stream::writeComponentBundle({""}, {a}), InvalidArgument);
}

TEST(ComponentBundle, ParametricSurfaceSourceDecodesEachChannelCount) {
  const grid::Grid g = torus(40, 24);
  compress::CompressSettings s;
  s.target = compress::TargetKind::All;
  const app::ParametricStreams streams = app::compressSurface(g, s);
  const auto bundle = app::bundleSurface(streams);
  const app::Source all = app::surfaceSource(bundle, 0, "torus.swv");
  EXPECT_EQ(all.kind, app::DatasetKind::ParametricSurface);
  EXPECT_EQ(all.stepsAvailable, std::size_t(streams.channels));
  ASSERT_EQ(all.samples.dims, g.dims);
  double worst = 0;
  for (std::size_t i = 0; i < g.values.size(); ++i) worst = std::max(worst, std::abs(all.samples.values[i] - g.values[i]));
  EXPECT_LT(worst, 1e-2); // all coefficients, 12-bit quantisation
  const app::Source coarse = app::surfaceSource(bundle, 1, "torus.swv");
  EXPECT_EQ(coarse.stepsUsed, 1u);
  EXPECT_THROW(coarse.fieldAt(0), InvalidArgument);
  EXPECT_THROW(app::surfaceSource(bundle, std::size_t(streams.channels) + 1, "torus.swv"), InvalidSetting);
  // A damaged component stream is named with its offset in the bundle.
  auto damaged = bundle;
  damaged[damaged.size() - 3] ^= 0xff;
  try {
    app::surfaceSource(damaged, 0, "torus.swv");
    FAIL() << "damage not detected";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("component z"), std::string::npos) << e.what();
  }
}
