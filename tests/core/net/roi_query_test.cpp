// SPDX-License-Identifier: AGPL-3.0-or-later
// ROI query parsing and its canonical (content-address) form.
#include "splinewave/net/roi_query.hpp"

#include "splinewave/error.hpp"

#include <gtest/gtest.h>

namespace splinewave::net {
namespace {

using Args = std::vector<std::pair<std::string, std::string>>;

TEST(RoiQuery, ParsesA2DRegionAndItsCanonicalFormIgnoresOrder) {
  const RoiQuery a = parseRoiQuery(Args{{"cx", "200"}, {"cy", "170.5"}, {"rx", "40"}, {"ry", "25"}, {"angle", "30"}, {"bpp", "1"}});
  const RoiQuery b = parseRoiQuery(Args{{"bpp", "1.0"}, {"ry", "25"}, {"rx", "4e1"}, {"angle", "30"}, {"cy", "170.5"}, {"cx", "200"}});
  EXPECT_EQ(canonicalRoiQuery(a), canonicalRoiQuery(b));
  EXPECT_EQ(a.center, (std::vector<double>{200, 170.5}));
  const oracle::Region r = roiRegion(a, 2);
  ASSERT_EQ(r.rotation.size(), 1u);
  EXPECT_NEAR(r.rotation[0], 0.5235987756, 1e-9);
  EXPECT_THROW(roiRegion(a, 3), InvalidArgument);
  const RoiQuery c = parseRoiQuery(Args{{"cx", "1"}, {"cy", "2"}, {"cz", "3"}, {"rx", "4"}, {"ry", "5"}, {"rz", "6"}});
  EXPECT_EQ(roiRegion(c, 3).semiAxes.size(), 3u);
  EXPECT_NE(canonicalRoiQuery(a), canonicalRoiQuery(parseRoiQuery(Args{{"cx", "200"}, {"cy", "170.5"}, {"rx", "40"}, {"ry", "25"}})));
}

TEST(RoiQuery, RejectsBadParametersNamingThem) {
  const Args base{{"cx", "1"}, {"cy", "2"}, {"rx", "3"}, {"ry", "4"}};
  auto with = [&](std::pair<std::string, std::string> extra) {
    Args a = base;
    a.push_back(extra);
    return a;
  };
  auto message = [](const Args& a) {
    try {
      parseRoiQuery(a);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(with({"zoom", "2"})).find("zoom"), std::string::npos);
  EXPECT_NE(message(with({"cx", "5"})).find("twice"), std::string::npos);
  EXPECT_NE(message(with({"falloff", "-1"})).find("falloff"), std::string::npos);
  EXPECT_NE(message(with({"psnr", "nan"})).find("psnr"), std::string::npos);
  EXPECT_NE(message(with({"bpp", "0"})).find("bpp"), std::string::npos);
  EXPECT_NE(message(with({"cz", "1"})).find("rz"), std::string::npos);
  EXPECT_NE(message(Args{{"cx", "1"}, {"cy", "2"}, {"rx", "3"}}).find("ry"), std::string::npos);
  EXPECT_NE(message(Args{{"cx", "1"}, {"cy", "2"}, {"rx", "0"}, {"ry", "1"}}).find("radii"), std::string::npos);
  EXPECT_NE(message(Args{{"cx", "1e999"}, {"cy", "2"}, {"rx", "1"}, {"ry", "1"}}).find("cx"), std::string::npos);
  Args both = with({"psnr", "40"});
  both.emplace_back("bpp", "1");
  EXPECT_NE(message(both).find("not both"), std::string::npos);
}

} // namespace
} // namespace splinewave::net
