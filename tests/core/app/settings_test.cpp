// SPDX-License-Identifier: AGPL-3.0-or-later
// The settings schema: defaults, validation errors that name the setting, text parsing, and the
// typed views the pipeline uses.
#include "splinewave/app/settings.hpp"
#include "splinewave/error.hpp"

#include <gtest/gtest.h>

#include <set>

namespace splinewave::app {
namespace {

std::string settingOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidSetting& e) {
    return e.setting() + ": " + e.what();
  }
  return "";
}

TEST(Settings, EveryNameIsUniqueAndEveryDefaultValidates) {
  std::set<std::string> names;
  for (const auto& s : schema()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    EXPECT_FALSE(s.help.empty()) << s.name;
    EXPECT_FALSE(s.label.empty()) << s.name;
  }
  for (auto g : {kCompression, kReconstruction, kImplicit}) EXPECT_EQ(validated(g, nlohmann::json::object()), defaults(g));
}

TEST(Settings, UnknownNamesWrongTypesAndRangesNameTheSetting) {
  EXPECT_EQ(settingOf([] { validated(kCompression, {{"bitz", 3}}); }),
            "bitz: compression: unknown setting \"bitz\"");
  EXPECT_EQ(settingOf([] { validated(kCompression, {{"bits", 40}}); }),
            "bits: quantisation bits must be 0…31, got 40");
  EXPECT_EQ(settingOf([] { validated(kCompression, {{"order", 2.5}}); }),
            "order: B-spline order must be an integer, got 2.5");
  EXPECT_EQ(settingOf([] { validated(kImplicit, {{"method", "marching_cubes"}}); }),
            "method: crossing method must be one of auto, bspline, linear, mc, bspline-mc, not \"marching_cubes\"");
  EXPECT_EQ(settingOf([] { validated(kReconstruction, {{"progressive", 1}}); }),
            "progressive: progressive refinement must be true or false");
  EXPECT_EQ(settingOf([] { validated(kCompression, {{"order", nullptr}}); }), "order: B-spline order must be set");
}

TEST(Settings, TextIsParsedByType) {
  EXPECT_EQ(parseSettingText(settingSpec(kCompression, "bits"), "12"), 12);
  EXPECT_EQ(parseSettingText(settingSpec(kReconstruction, "simplify"), "no"), false);
  EXPECT_EQ(parseSettingText(settingSpec(kImplicit, "isovalues"), "40,60.5"), nlohmann::json({40.0, 60.5}));
  EXPECT_EQ(settingOf([] { parseSettingText(settingSpec(kReconstruction, "epsilon"), "5m"); }),
            "epsilon: threshold ε must be a number, not \"5m\"");
  EXPECT_EQ(settingSpec(kImplicit, "isovalues").cliFlag(), "--tau");
  EXPECT_EQ(settingSpec(kReconstruction, "epsilon_rel").cliFlag(), "--epsilon-rel");
}

TEST(Settings, TypedViewsFollowTheSchema) {
  const compress::CompressSettings c = compressionSettings(validated(kCompression, {{"target", "psnr"}, {"target_value", 40}}));
  EXPECT_EQ(c.target, compress::TargetKind::Psnr);
  EXPECT_EQ(c.quantBits, 0); // searched
  EXPECT_EQ(c.coder, stream::Coder::Context);
  EXPECT_TRUE(c.coderAuto); // the default "auto": a PSNR target without regions takes the bit-plane coder
  EXPECT_EQ(compress::resolvedCoder(c), stream::Coder::Bitplane);
  compress::CompressSettings local = c;
  local.regions.push_back({});
  EXPECT_EQ(compress::resolvedCoder(local), stream::Coder::Context) << "the local oracle needs the oracle's coders";
  const compress::CompressSettings plain = compressionSettings(defaults(kCompression));
  EXPECT_EQ(compress::resolvedCoder(plain), stream::Coder::Context);
  const compress::CompressSettings rate = compressionSettings(validated(kCompression, {{"target", "bpp"}, {"target_value", 1}}));
  EXPECT_EQ(compress::resolvedCoder(rate), stream::Coder::Context);
  const compress::CompressSettings chosen =
      compressionSettings(validated(kCompression, {{"target", "psnr"}, {"target_value", 40}, {"coder", "context"}}));
  EXPECT_FALSE(chosen.coderAuto);
  EXPECT_EQ(compress::resolvedCoder(chosen), stream::Coder::Context);
  EXPECT_EQ(compressionSettings(defaults(kCompression)).quantBits, 12);
  EXPECT_EQ(settingOf([] { compressionSettings(validated(kCompression, {{"bits", 1}})); }).substr(0, 5), "bits:");

  const MeshSettings m = meshSettings(defaults(kReconstruction));
  EXPECT_TRUE(m.simplify);
  EXPECT_EQ(m.mesher, TerrainMethod::Greedy);
  EXPECT_EQ(meshSettings(validated(kReconstruction, {{"mesher", "quadtree"}})).mesher, TerrainMethod::Quadtree);
  EXPECT_FALSE(m.adaptive());
  EXPECT_TRUE(meshSettings(validated(kReconstruction, {{"epsilon", 5}})).adaptive());
  EXPECT_FALSE(meshSettings(validated(kReconstruction, {{"epsilon", 5}, {"triangulation", "full"}})).adaptive());
  EXPECT_EQ(settingOf([] { meshSettings(validated(kReconstruction, {{"epsilon", 5}, {"max_triangles", 9}})); }).substr(0, 8),
            "epsilon:");
  const ImplicitSettings i = implicitSettings(validated(kImplicit, {{"isovalues", {1, 2}}, {"side", "exterior"}}));
  EXPECT_EQ(i.isovalues, (std::vector<double>{1, 2}));
  EXPECT_FALSE(i.interior);
}

} // namespace
} // namespace splinewave::app
