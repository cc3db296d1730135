// SPDX-License-Identifier: AGPL-3.0-or-later
// GeoJSON constraints: world → sample-index coordinates (geotransform and spacing/origin),
// widths, values, rings, and one rejection per kind of malformed input.
#include "splinewave/constraint/geojson.hpp"
#include "splinewave/error.hpp"

#include "core/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace splinewave::constraint {
namespace {

grid::Grid geoGrid() {
  grid::Grid g = grid::Grid::filled({100, 80}, 0.0);
  grid::GeoReference geo;
  geo.geoTransform = {500.0, 10.0, 0.0, 2000.0, 0.0, -10.0}; // north-up, 10 m pixels
  g.geo = geo;
  g.spacing = {10.0, 10.0};
  g.origin = {505.0, 1995.0};
  return g;
}

std::string collection(const std::string& features) {
  return R"({"type": "FeatureCollection", "features": [)" + features + "]}";
}

std::string lineFeature(const std::string& coords, const std::string& props = "{}") {
  return R"({"type": "Feature", "properties": )" + props + R"(, "geometry": {"type": "LineString", "coordinates": )" +
         coords + "}}";
}

void expectFileError(const std::string& text, const grid::Grid& g, const std::string& needle) {
  try {
    parseGeoJsonConstraints(text, g, "roads.geojson");
    FAIL() << "no error for " << text;
  } catch (const FileError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("roads.geojson"), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  }
}

TEST(GeoJson, GeotransformIsInvertedAtPixelCentres) {
  // Pixel (i, j) centre: x = 500 + 10 (i + 0.5), y = 2000 − 10 (j + 0.5).
  const auto lines = parseGeoJsonConstraints(collection(lineFeature("[[505, 1995], [600, 1800], [525.5, 1990]]")), geoGrid(), "t");
  ASSERT_EQ(lines.size(), 1u);
  const Polyline& p = lines[0];
  EXPECT_EQ(p.rank, 2u);
  EXPECT_FALSE(p.closed);
  ASSERT_EQ(p.vertexCount(), 3u);
  EXPECT_NEAR(p.coords[0], 0.0, 1e-12);
  EXPECT_NEAR(p.coords[1], 0.0, 1e-12);
  EXPECT_NEAR(p.coords[2], 9.5, 1e-12);
  EXPECT_NEAR(p.coords[3], 19.5, 1e-12);
  EXPECT_NEAR(p.coords[4], 2.05, 1e-12);
  EXPECT_NEAR(p.coords[5], 0.5, 1e-12);
  for (double v : p.values) EXPECT_TRUE(std::isnan(v)); // filled from the data by the compressor
  EXPECT_DOUBLE_EQ(p.width, 1.0);
}

TEST(GeoJson, RotatedGeotransformRoundTrips) {
  grid::Grid g = geoGrid();
  g.geo->geoTransform = {100.0, 2.0, 1.0, 50.0, -1.0, -3.0};
  const auto& gt = g.geo->geoTransform;
  const double i = 7.25, j = 3.5;
  const double x = gt[0] + (i + 0.5) * gt[1] + (j + 0.5) * gt[2];
  const double y = gt[3] + (i + 0.5) * gt[4] + (j + 0.5) * gt[5];
  const std::string coords = "[[" + std::to_string(x) + ", " + std::to_string(y) + "], [100, 50]]";
  const auto lines = parseGeoJsonConstraints(collection(lineFeature(coords)), g, "t");
  EXPECT_NEAR(lines[0].coords[0], i, 1e-5);
  EXPECT_NEAR(lines[0].coords[1], j, 1e-5);
}

TEST(GeoJson, WidthIsConvertedToSamplesAndThirdCoordinateIsTheValue) {
  const auto lines = parseGeoJsonConstraints(collection(lineFeature("[[505, 1995, 312.5], [515, 1995, -4]]", R"({"width": 25})")),
                                             geoGrid(), "t");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_DOUBLE_EQ(lines[0].width, 2.5);
  EXPECT_EQ(lines[0].values, (std::vector<double>{312.5, -4.0}));
}

TEST(GeoJson, PolygonRingsBecomeClosedPolylinesWithoutTheRepeatedVertex) {
  const std::string poly = R"({"type": "Feature", "properties": null, "geometry": {"type": "Polygon", "coordinates":
      [[[505, 1995], [605, 1995], [605, 1895], [505, 1995]], [[545, 1955], [555, 1955], [555, 1945]]]}})";
  const auto lines = parseGeoJsonConstraints(collection(poly), geoGrid(), "t");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(lines[0].closed);
  EXPECT_EQ(lines[0].vertexCount(), 3u);
  EXPECT_TRUE(lines[1].closed);
  EXPECT_EQ(lines[1].vertexCount(), 3u);
}

TEST(GeoJson, MultiLineStringGivesOnePolylinePerLineAndNullGeometryIsSkipped) {
  const std::string multi = R"({"type": "Feature", "properties": {"width": 0}, "geometry": {"type": "MultiLineString",
      "coordinates": [[[505, 1995], [515, 1985]], [[525, 1975], [535, 1965], [545, 1955]]]}})";
  const std::string empty = R"({"type": "Feature", "properties": {}, "geometry": null})";
  const auto lines = parseGeoJsonConstraints(collection(multi + "," + empty), geoGrid(), "t");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].vertexCount(), 2u);
  EXPECT_EQ(lines[1].vertexCount(), 3u);
  EXPECT_DOUBLE_EQ(lines[1].width, 0.0);
}

TEST(GeoJson, GridsWithoutGeoreferenceUseOriginAndSpacing) {
  grid::Grid g = grid::Grid::filled({20, 30, 40}, 0.0);
  g.spacing = {2.0, 0.5, 1.0};
  g.origin = {-10.0, 5.0, 100.0};
  const auto lines = parseGeoJsonConstraints(collection(lineFeature("[[-10, 5, 100, 1], [0, 6, 110, 42]]", R"({"width": 4})")),
                                             g, "t");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rank, 3u);
  EXPECT_EQ(lines[0].coords, (std::vector<double>{0, 0, 0, 5, 2, 10}));
  EXPECT_EQ(lines[0].values, (std::vector<double>{1, 42}));
  EXPECT_DOUBLE_EQ(lines[0].width, 2.0);
}

TEST(GeoJson, ReadsAFile) {
  const std::string path = test::testOutputPath("geojson_roads.geojson");
  std::ofstream(path) << collection(lineFeature("[[505, 1995], [515, 1985]]"));
  EXPECT_EQ(readGeoJsonConstraints(path, geoGrid()).size(), 1u);
}

TEST(GeoJson, RejectsMissingFile) {
  try {
    readGeoJsonConstraints(test::testOutputPath("no_such_file.geojson"), geoGrid());
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_file.geojson"), std::string::npos);
  }
}

TEST(GeoJson, RejectsInvalidJson) { expectFileError("{\"type\": ", geoGrid(), "not valid JSON"); }

TEST(GeoJson, RejectsNonNumericCoordinateNamingTheFeature) {
  expectFileError(collection(lineFeature("[[505, 1995], [515, 1985]]") + "," + lineFeature("[[505, 1995], [\"x\", 1985]]")),
                  geoGrid(), "feature 1: LineString vertex 1: coordinate 0 is not a number");
}

TEST(GeoJson, RejectsNullCoordinate) {
  expectFileError(collection(lineFeature("[[505, null]]")), geoGrid(), "feature 0: LineString vertex 0: coordinate 1 is not a number");
}

TEST(GeoJson, RejectsInfiniteCoordinate) {
  // JSON has no NaN or infinity; a number that overflows a double is the closest thing.
  expectFileError(collection(lineFeature("[[505, 1e999]]")), geoGrid(), "number overflow");
}

TEST(GeoJson, RejectsWrongPositionSize) {
  expectFileError(collection(lineFeature("[[505]]")), geoGrid(), "position has 1 numbers");
}

TEST(GeoJson, RejectsValuesOnSomeVerticesOnly) {
  expectFileError(collection(lineFeature("[[505, 1995, 3], [515, 1985]]")), geoGrid(), "only 1 of 2 vertices have a value");
}

TEST(GeoJson, RejectsPointGeometry) {
  expectFileError(collection(R"({"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [1, 2]}})"),
                  geoGrid(), "feature 0: geometry type \"Point\"");
}

TEST(GeoJson, RejectsBadWidth) {
  expectFileError(collection(lineFeature("[[505, 1995]]", R"({"width": "wide"})")), geoGrid(), "feature 0: property \"width\"");
  expectFileError(collection(lineFeature("[[505, 1995]]", R"({"width": -1})")), geoGrid(), "feature 0: property \"width\"");
}

TEST(GeoJson, RejectsFeatureCollectionWithoutFeatures) {
  expectFileError(R"({"type": "FeatureCollection"})", geoGrid(), "features");
}

TEST(GeoJson, RejectsEmptyLine) { expectFileError(collection(lineFeature("[]")), geoGrid(), "has no vertex"); }

} // namespace
} // namespace splinewave::constraint
