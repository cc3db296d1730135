// SPDX-License-Identifier: AGPL-3.0-or-later
// Height-field triangulation, normals, exaggeration and slice images.
#include "splinewave/ui/grid_geometry.hpp"

#include <QtTest>

#include <cmath>

using namespace splinewave;

class GridGeometryTest : public QObject {
  Q_OBJECT

private slots:
  void planeGetsTwoTrianglesPerCellAndItsNormal() {
    grid::Grid g = grid::Grid::filled({4, 3});
    g.spacing = {2.0, 1.0};
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t i = 0; i < 4; ++i) g.values[i + 4 * j] = double(i) * 2.0; // z = x
    const ui::SurfaceMesh mesh = ui::buildHeightField(g, 1.0);
    QCOMPARE(mesh.vertices.size(), std::size_t(12));
    QCOMPARE(mesh.indices.size(), std::size_t(3 * 2 * 3 * 2));
    const QVector3D expected = QVector3D(-1, 0, 1).normalized(); // dz/dx = 1 in world units
    for (const auto& v : mesh.vertices)
      QVERIFY((QVector3D(v.normal[0], v.normal[1], v.normal[2]) - expected).length() < 1e-5f);
    QCOMPARE(mesh.boundsMax, QVector3D(6, 2, 6));
  }

  void noDataCellsAreNotDrawn() {
    grid::Grid g = grid::Grid::filled({3, 3}, 1.0);
    g.noData.assign(9, 0);
    g.noData[4] = 1; // the centre: every one of the 4 cells loses a corner
    ui::SurfaceMesh mesh = ui::buildHeightField(g, 1.0);
    QCOMPARE(mesh.indices.size(), std::size_t(4 * 3)); // one triangle per cell
    for (std::uint32_t index : mesh.indices) QVERIFY(index != 4);
    g.values[0] = std::nan(""); // NaN is no-data too
    mesh = ui::buildHeightField(g, 1.0);
    QCOMPARE(mesh.indices.size(), std::size_t(3 * 3));
  }

  void largeGridsAreSubsampled() {
    const grid::Grid g = grid::Grid::filled({101, 101});
    const ui::SurfaceMesh mesh = ui::buildHeightField(g, 1.0, 2601);
    QCOMPARE(mesh.stride, std::size_t(2));
    QCOMPARE(mesh.vertices.size(), std::size_t(51 * 51));
    QCOMPARE(mesh.boundsMax.x(), 100.0f); // the last sample is kept
  }

  void exaggerationMakesReliefReadable() {
    grid::Grid g = grid::Grid::filled({101, 101});
    g.values[0] = 1.0; // range 1 over an extent of 100
    QCOMPARE(ui::defaultExaggeration(g), 10.0);
    g.values[0] = 20.0; // 20 %: natural proportions kept
    QCOMPARE(ui::defaultExaggeration(g), 1.0);
    g.values[0] = 0.0; // flat
    QCOMPARE(ui::defaultExaggeration(g), 1.0);
  }

  void geographicSpacingIsShownInMetres() {
    grid::Grid g = grid::Grid::filled({10, 10});
    g.spacing = {0.001, 0.001};
    g.geo = grid::GeoReference{{10.0, 0.001, 0, 0.005, 0, -0.001}, "GEOGCS[\"WGS 84\"]"};
    QVERIFY(ui::isGeographic(g));
    QVERIFY(std::abs(ui::displaySpacing(g, 0) - 111.32) < 0.1); // at the equator
    QVERIFY(std::abs(ui::displaySpacing(g, 1) + 110.57) < 0.1); // north up: negative
  }

  void sliceIsGreyScaleOfTheWholeRange() {
    grid::Grid g = grid::Grid::filled({4, 2, 3});
    for (std::size_t i = 0; i < g.values.size(); ++i) g.values[i] = double(i);
    g.noData.assign(g.values.size(), 0);
    g.noData[8 + 1] = 1;
    QCOMPARE(ui::displayRank(g), std::size_t(3));
    QCOMPARE(ui::middleSlice(g), std::size_t(1));
    const ui::SliceImage slice = ui::buildSlice(g, 1);
    QCOMPARE(slice.image.size(), QSize(4, 2));
    const QColor first = slice.image.pixelColor(0, 0); // value 8 of 0..23
    QCOMPARE(first.red(), qRound(8 * 255.0 / 23));
    QCOMPARE(first.red(), first.green());
    QCOMPARE(slice.image.pixelColor(1, 0).alpha(), 0); // no-data is transparent
    QCOMPARE(slice.corner, QVector3D(0, 0, 1));
    QCOMPARE(slice.edgeX, QVector3D(3, 0, 0));
  }

  void trailingSingletonAxesDoNotCount() {
    QCOMPARE(ui::displayRank(grid::Grid::filled({5, 4, 1})), std::size_t(2));
    QCOMPARE(ui::displayRank(grid::Grid::filled({5, 1, 1})), std::size_t(1));
  }
};

QTEST_APPLESS_MAIN(GridGeometryTest)
#include "grid_geometry_test.moc"
