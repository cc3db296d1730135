// SPDX-License-Identifier: AGPL-3.0-or-later
// OBJ and VTU export: read back by independent readers (OpenMesh's OBJ reader, VTK's
// vtkXMLUnstructuredGridReader through python3-vtk9) and checked for counts, values,
// world coordinates and orientation.
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "core/command_output.hpp"
#include "core/mesh/export_test_support.hpp"
#include "core/test_data.hpp"
#include "splinewave/mesh/obj_writer.hpp"
#include "splinewave/mesh/vtu_writer.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace splinewave::mesh {
namespace {

using test::smallTerrain;

/// The unit cube as 2 of its 6 Kuhn tetrahedra (positively oriented), values = x + y + z.
TetMesh twoTets() {
  TetMesh t;
  t.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 0}};
  for (const auto& p : t.points) t.values.push_back(p[0] + p[1] + p[2]);
  t.tets = {{0, 1, 2, 3}, {0, 2, 4, 3}};
  return t;
}

nlohmann::json vtkSummary(const std::string& path) {
  return splinewave::test::commandJson(std::string(SPLINEWAVE_VTK_PYTHON) + " " + SPLINEWAVE_VTK_SUMMARY + " '" + path + "'",
                                       " (is python3-vtk9 installed? scripts/install_deps.sh)");
}

grid::Grid northUpGeoGrid() {
  grid::Grid g = grid::Grid::filled({3, 3});
  g.geo = grid::GeoReference{{500000.123, 30.0, 0.0, 4000000.456, 0.0, -30.0}, ""}; // UTM-sized: float would round
  return g;
}

TEST(MeshExport, WorldTransformUsesPixelCentresAndDetectsMirroring) {
  const WorldTransform t = WorldTransform::forGrid(northUpGeoGrid());
  const auto p = t.apply({2.0, 1.0, 123.0});
  EXPECT_DOUBLE_EQ(p[0], 500000.123 + 2.5 * 30.0);
  EXPECT_DOUBLE_EQ(p[1], 4000000.456 - 1.5 * 30.0);
  EXPECT_DOUBLE_EQ(p[2], 123.0);
  EXPECT_TRUE(t.mirrors());

  grid::Grid volume = grid::Grid::filled({4, 5, 6});
  volume.spacing = {0.5, 2.0, 3.0};
  volume.origin = {-90.0, -126.0, -72.0};
  const WorldTransform v = WorldTransform::forGrid(volume);
  const auto q = v.apply({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(q[0], -89.5);
  EXPECT_DOUBLE_EQ(q[1], -122.0);
  EXPECT_DOUBLE_EQ(q[2], -63.0);
  EXPECT_FALSE(v.mirrors());
}

TEST(MeshExport, VtuOfTrianglesTetsAndLinesReadsBackInVtk) {
  const TriMesh terrain = smallTerrain();
  const TetMesh tets = twoTets();
  const std::vector<Polyline3> lines = {{{{0.5, 0.5, 0.0}, {1.5, 0.5, 0.0}, {1.0, 1.5, 0.0}}, true, 7.0},
                                        {{{0.0, 0.0, 0.0}, {1.0, 1.0, 0.0}}, false, 9.0}};
  const std::string path = test::testOutputPath("export_all.vtu");
  writeVtu(path, {&terrain, &tets, lines, {}}, WorldTransform{});
  const nlohmann::json s = vtkSummary(path);
  ASSERT_TRUE(s.is_object() && s.contains("points")) << s.dump();
  EXPECT_EQ(s["points"], 9 + 5 + 5);
  EXPECT_EQ(s["cells"], 8 + 2 + 2);
  EXPECT_EQ(s["types"]["5"], 8);
  EXPECT_EQ(s["types"]["10"], 2);
  EXPECT_EQ(s["types"]["4"], 2);
  EXPECT_NEAR(s["tet_volume"].get<double>(), 2.0 / 6.0, 1e-12);
  EXPECT_EQ(s["nonpositive_tets"], 0);
  EXPECT_DOUBLE_EQ(s["value_min"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(s["value_max"].get<double>(), 122.0);
  double expectedSum = 0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) expectedSum += 100.0 + i + 10.0 * j;
  for (double v : tets.values) expectedSum += v;
  expectedSum += 3 * 7.0 + 2 * 9.0;
  EXPECT_NEAR(s["value_sum"].get<double>(), expectedSum, 1e-9);
}

TEST(MeshExport, MirroringTransformKeepsTetVolumesPositive) {
  const TetMesh tets = twoTets();
  WorldTransform mirror;
  mirror.linear[1][1] = -2.0;
  const std::string path = test::testOutputPath("export_mirrored.vtu");
  writeVtu(path, {nullptr, &tets, {}, {}}, mirror);
  const nlohmann::json s = vtkSummary(path);
  ASSERT_TRUE(s.contains("tet_volume")) << s.dump();
  EXPECT_EQ(s["nonpositive_tets"], 0);
  EXPECT_NEAR(s["tet_volume"].get<double>(), 2.0 * 2.0 / 6.0, 1e-12);
}

TEST(MeshExport, ObjHasWorldCoordinatesUpwardNormalsAndPolylines) {
  const TriMesh terrain = smallTerrain();
  const std::vector<Polyline3> lines = {{{{0.5, 0.5, 105.0}, {1.5, 0.5, 105.0}, {1.0, 1.5, 105.0}}, true, 105.0}};
  const std::string path = test::testOutputPath("export_terrain.obj");
  const WorldTransform t = WorldTransform::forGrid(northUpGeoGrid());
  writeObj(path, &terrain, lines, t);

  TriMesh back;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(back, path));
  EXPECT_EQ(back.n_faces(), 8u);
  back.request_face_normals();
  back.update_face_normals();
  for (auto f : back.faces()) EXPECT_GT(back.normal(f)[2], 0.0) << "face " << f.idx() << " points down";
  // OpenMesh's OBJ reader (like its writer) goes through float, so the coordinates are read
  // from the text: they must survive at UTM magnitude to well below a millimetre.
  std::ifstream in(path);
  std::string line, lastL;
  int vertexLines = 0;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0 && vertexLines++ == 0) {
      std::istringstream v(line.substr(2));
      double x = 0, y = 0, z = 0;
      v >> x >> y >> z;
      EXPECT_NEAR(x, 500015.123, 1e-6);
      EXPECT_NEAR(y, 3999985.456, 1e-6);
      EXPECT_NEAR(z, 100.0, 1e-9);
    }
    if (line.rfind("l ", 0) == 0) lastL = line;
  }
  EXPECT_EQ(vertexLines, 9 + 3);
  EXPECT_EQ(lastL, "l 10 11 12 10"); // closed: back to its first point
}

TEST(MeshExport, PlainTriangleSetsGoOutWithTheirValue) {
  const std::vector<std::array<double, 3>> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const std::vector<std::array<std::uint32_t, 3>> tris = {{0, 1, 2}, {1, 3, 2}};
  const std::vector<TriangleSet> sets = {{points, tris, 40.0}, {points, tris, 80.0}};
  const std::string vtu = test::testOutputPath("export_sets.vtu");
  writeVtu(vtu, {nullptr, nullptr, {}, sets}, WorldTransform{});
  const nlohmann::json s = vtkSummary(vtu);
  ASSERT_TRUE(s.contains("types")) << s.dump();
  EXPECT_EQ(s["types"]["5"], 4);
  EXPECT_EQ(s["points"], 8);
  EXPECT_NEAR(s["value_sum"].get<double>(), 4 * 40.0 + 4 * 80.0, 1e-9);
  EXPECT_NEAR(s["triangle_area"].get<double>(), 2.0, 1e-12);

  const std::string obj = test::testOutputPath("export_sets.obj");
  writeObj(obj, nullptr, {}, WorldTransform{}, sets);
  TriMesh back;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(back, obj));
  EXPECT_EQ(back.n_faces(), 4u);
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(MeshExport, StreamedObjHasTheBytesOfWriteObj) {
  const std::vector<std::array<double, 3>> a = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.5}};
  const std::vector<std::array<std::uint32_t, 3>> ta = {{0, 1, 2}, {1, 3, 2}};
  const std::vector<std::array<double, 3>> b = {{0, 0, 1}, {2, 0, 1}, {0, 2, 1.25}};
  const std::vector<std::array<std::uint32_t, 3>> tb = {{0, 1, 2}};
  const std::vector<TriangleSet> sets = {{a, ta, 40.0}, {b, tb, 80.0}};
  const WorldTransform t = WorldTransform::forGrid(northUpGeoGrid()); // mirrors: winding reversed
  const std::string whole = test::testOutputPath("export_whole.obj"), streamed = test::testOutputPath("export_streamed.obj");
  const MeshCounts expected = writeObj(whole, nullptr, {}, t, sets);
  std::remove(streamed.c_str());
  {
    ObjStreamWriter out(streamed, t);
    out.beginSet(); // the first set in two pieces, a triangle using a point of the first piece
    out.points(std::span(a).first(3));
    out.triangles(std::span(ta).first(1));
    out.points(std::span(a).subspan(3));
    out.triangles(std::span(ta).subspan(1));
    out.beginSet();
    out.points(b);
    out.triangles(tb);
    EXPECT_FALSE(std::ifstream(streamed).good()) << "nothing at the path before commit()";
    const MeshCounts c = out.commit();
    EXPECT_EQ(c.points, expected.points);
    EXPECT_EQ(c.triangles, expected.triangles);
  }
  EXPECT_EQ(fileBytes(streamed), fileBytes(whole));
  EXPECT_NE(fileBytes(whole).find("\nf 1 3 2\n"), std::string::npos) << "reversed winding";
  EXPECT_NE(fileBytes(whole).find("\nf 5 7 6\n"), std::string::npos) << "the second set's indices follow the first's points";

  // Without triangles there is nothing to export; without commit() nothing is left behind.
  const std::string empty = test::testOutputPath("export_streamed_empty.obj");
  std::remove(empty.c_str());
  {
    ObjStreamWriter out(empty, t);
    out.beginSet();
    out.points(a);
    EXPECT_THROW(out.commit(), InvalidArgument);
  }
  {
    ObjStreamWriter out(empty, t);
    out.beginSet();
    out.points(a);
    out.triangles(ta);
  }
  EXPECT_FALSE(std::ifstream(empty).good());
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(empty).parent_path()))
    EXPECT_NE(entry.path().filename().string().rfind("export_streamed_empty.obj.tmp-", 0), 0u)
        << "a temporary is left: " << entry.path();
  EXPECT_THROW(ObjStreamWriter("/nonexistent-dir/x.obj", t), FileError);
}

TEST(MeshExport, NothingToWriteAndUnwritablePathAreErrors) {
  EXPECT_THROW(writeVtu(test::testOutputPath("empty.vtu"), {}, WorldTransform{}), InvalidArgument);
  EXPECT_THROW(writeObj(test::testOutputPath("empty.obj"), nullptr, {}, WorldTransform{}), InvalidArgument);
  const TriMesh terrain = smallTerrain();
  try {
    writeObj("/nonexistent-dir/x.obj", &terrain, {}, WorldTransform{});
    FAIL() << "no error for an unwritable path";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.obj"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace splinewave::mesh
