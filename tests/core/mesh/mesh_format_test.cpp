// SPDX-License-Identifier: AGPL-3.0-or-later
// Mesh output by extension: every format read back by VTK's own reader (python3-vtk9, see
// tests/export/mesh_summary.py) with the counts the writer reports and the OBJ's corners; PLY's
// float64 points checked at UTM magnitude from the bytes; STL normals; clear errors.
#include "core/command_output.hpp"
#include "core/mesh/export_test_support.hpp"
#include "core/test_data.hpp"
#include "splinewave/error.hpp"
#include "splinewave/mesh/mesh_format.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace splinewave::mesh {
namespace {

using test::smallTerrain;

nlohmann::json meshSummary(const std::string& path, const std::string& compareWith = "") {
  const std::string script = (std::filesystem::path(SPLINEWAVE_VTK_SUMMARY).parent_path() / "mesh_summary.py").string();
  std::string command = std::string(SPLINEWAVE_VTK_PYTHON) + " " + script + " '" + path + "'";
  if (!compareWith.empty()) command += " --compare '" + compareWith + "'";
  return splinewave::test::commandJson(command, " (is python3-vtk9 installed? scripts/install_deps.sh)");
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// A volume-like transform (spacing and a negative origin, as an MRI in millimetres).
WorldTransform volumeTransform() {
  WorldTransform t;
  t.linear = {{{0.8, 0, 0}, {0, 1.2, 0}, {0, 0, 1.5}}};
  t.offset = {-90.0, -126.0, -72.0};
  return t;
}

TEST(MeshFormat, ExtensionPicksTheFormatCaseInsensitively) {
  EXPECT_EQ(meshFormatOf("a/b.obj"), MeshFormat::Obj);
  EXPECT_EQ(meshFormatOf("head.STL"), MeshFormat::Stl);
  EXPECT_EQ(meshFormatOf("x.Ply"), MeshFormat::Ply);
  EXPECT_EQ(meshFormatOf("x.vtp"), MeshFormat::Vtp);
  EXPECT_EQ(meshFormatOf("x.vtu"), MeshFormat::Vtu);
  EXPECT_FALSE(meshFormatOf("x.off").has_value());
  EXPECT_FALSE(meshFormatOf("dir.stl/mesh").has_value());
  EXPECT_FALSE(meshFormatOf("noextension").has_value());
}

TEST(MeshFormat, EveryFormatReadsBackInVtkWithTheWrittenCountsAndTheObjCorners) {
  const TriMesh terrain = smallTerrain();
  const std::vector<std::array<double, 3>> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const std::vector<std::array<std::uint32_t, 3>> tris = {{0, 1, 2}, {1, 3, 2}};
  const std::vector<TriangleSet> sets = {{points, tris, 40.0}};
  const MeshContent content{&terrain, nullptr, {}, sets};
  const std::string obj = test::testOutputPath("formats_ref.obj");
  const MeshCounts objCounts = writeMesh(obj, content, volumeTransform());
  EXPECT_EQ(objCounts.points, 9u + 4u);
  EXPECT_EQ(objCounts.triangles, 8u + 2u);
  for (const char* ext : {"vtp", "ply", "stl", "vtu"}) {
    SCOPED_TRACE(ext);
    const std::string path = test::testOutputPath(std::string("formats.") + ext);
    const MeshCounts c = writeMesh(path, content, volumeTransform());
    const nlohmann::json s = meshSummary(path, obj);
    ASSERT_TRUE(s.is_object() && s.contains("triangles")) << s.dump();
    EXPECT_EQ(s["triangles"], c.triangles);
    EXPECT_EQ(c.triangles, 10u);
    EXPECT_LT(s["max_corner_rel_diff"].get<double>(), 1e-6) << "corners differ from the OBJ's";
    if (std::string(ext) == "stl") {
      EXPECT_EQ(c.points, 30u); // three corners per triangle, as stored
    } else {
      EXPECT_EQ(s["points"], c.points);
    }
    if (std::string(ext) == "vtp" || std::string(ext) == "vtu") {
      EXPECT_DOUBLE_EQ(s["value_min"].get<double>(), 40.0);
      EXPECT_DOUBLE_EQ(s["value_max"].get<double>(), 122.0);
    }
  }
}

TEST(MeshFormat, VtpHoldsPolylinesWithTheirValue) {
  const std::vector<Polyline3> lines = {{{{0.5, 0.5, 0.0}, {1.5, 0.5, 0.0}, {1.0, 1.5, 0.0}}, true, 7.0},
                                        {{{0.0, 0.0, 0.0}, {1.0, 1.0, 0.0}}, false, 9.0}};
  const std::string path = test::testOutputPath("formats_lines.vtp");
  const MeshCounts c = writeMesh(path, {nullptr, nullptr, lines, {}}, WorldTransform{});
  EXPECT_EQ(c.polylines, 2u);
  EXPECT_EQ(c.points, 5u);
  const nlohmann::json s = meshSummary(path);
  ASSERT_TRUE(s.contains("polylines")) << s.dump();
  EXPECT_EQ(s["polylines"], 2);
  EXPECT_EQ(s["triangles"], 0);
  EXPECT_EQ(s["points"], 5);
  EXPECT_DOUBLE_EQ(s["value_min"].get<double>(), 7.0);
  EXPECT_DOUBLE_EQ(s["value_max"].get<double>(), 9.0);
}

TEST(MeshFormat, PlyKeepsUtmCoordinatesInFloat64) {
  const TriMesh terrain = smallTerrain();
  WorldTransform utm; // a north-up GeoTIFF at UTM magnitude: float32 would round by 0.25 m
  utm.linear = {{{30.0, 0, 0}, {0, -30.0, 0}, {0, 0, 1}}};
  utm.offset = {500015.123, 3999985.456, 0.0};
  const std::string path = test::testOutputPath("formats_utm.ply");
  writeMesh(path, {&terrain, nullptr, {}, {}}, utm);
  const std::string bytes = fileBytes(path);
  const std::string end = "end_header\n";
  const auto body = bytes.find(end);
  ASSERT_NE(body, std::string::npos);
  EXPECT_NE(bytes.find("property double x\n"), std::string::npos);
  EXPECT_NE(bytes.find("element face 8\n"), std::string::npos);
  double first[4];
  std::memcpy(first, bytes.data() + body + end.size(), sizeof first);
  EXPECT_DOUBLE_EQ(first[0], 500015.123);
  EXPECT_DOUBLE_EQ(first[1], 3999985.456);
  EXPECT_DOUBLE_EQ(first[2], 100.0);
  EXPECT_DOUBLE_EQ(first[3], 100.0); // value
  EXPECT_EQ(bytes.size(), body + end.size() + 9 * 32 + 8 * 13);
}

TEST(MeshFormat, StlNormalsPointUpUnderAMirroringTransform) {
  const TriMesh terrain = smallTerrain();
  WorldTransform northUp;
  northUp.linear[1][1] = -1.0; // rows run south: mirrors, so the writer reverses the winding
  const std::string path = test::testOutputPath("formats_mirror.stl");
  const MeshCounts c = writeMesh(path, {&terrain, nullptr, {}, {}}, northUp);
  const std::string bytes = fileBytes(path);
  ASSERT_EQ(bytes.size(), 84u + 50u * c.triangles);
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  EXPECT_EQ(count, 8u);
  for (std::uint32_t t = 0; t < count; ++t) {
    float n[3], p[9];
    std::memcpy(n, bytes.data() + 84 + 50 * t, sizeof n);
    std::memcpy(p, bytes.data() + 84 + 50 * t + 12, sizeof p);
    const float u[3] = {p[3] - p[0], p[4] - p[1], p[5] - p[2]}, v[3] = {p[6] - p[0], p[7] - p[1], p[8] - p[2]};
    const float c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const float len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    EXPECT_GT(c[2], 0.0f) << "triangle " << t << " is clockwise seen from above";
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(n[k], c[k] / len, 1e-6) << "triangle " << t << " normal " << k;
  }
  EXPECT_NE(bytes.rfind("solid", 0), 0u) << "a binary STL must not start with \"solid\"";
}

TEST(MeshFormat, FormatsRejectWhatTheyCannotHold) {
  const TetMesh tets{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 0, 0, 0}, {{0, 1, 2, 3}}};
  const std::vector<Polyline3> lines = {{{{0, 0, 0}, {1, 1, 0}}, false, 1.0}};
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (const char* ext : {"obj", "vtp", "ply", "stl"}) {
    const std::string path = test::testOutputPath(std::string("reject_tets.") + ext);
    const std::string m = message([&] { writeMesh(path, {nullptr, &tets, {}, {}}, WorldTransform{}); });
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(".vtu"), std::string::npos) << m;
    EXPECT_FALSE(std::filesystem::exists(path)) << path;
  }
  for (const char* ext : {"ply", "stl"}) {
    const std::string m = message([&] { writeMesh(std::string("lines.") + ext, {nullptr, nullptr, lines, {}}, {}); });
    EXPECT_NE(m.find("polylines need a .obj, .vtu or .vtp"), std::string::npos) << m;
  }
  const std::string unknown = message([] { checkMeshOutput("x.off", {}); });
  EXPECT_NE(unknown.find("--output x.off: unknown extension (use .obj, .vtu, .vtp, .ply or .stl)"), std::string::npos)
      << unknown;
  EXPECT_NE(message([] { writeMesh(test::testOutputPath("empty.stl"), {}, {}); }).find("nothing to export"),
            std::string::npos);
  EXPECT_NE(message([] { writeMesh(test::testOutputPath("empty.vtp"), {}, {}); }).find("nothing to export"),
            std::string::npos);
}

} // namespace
} // namespace splinewave::mesh
