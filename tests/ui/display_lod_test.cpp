// SPDX-License-Identifier: AGPL-3.0-or-later
// Screen-space level of detail for terrain meshes (display_lod.hpp): the sample DEM's 260k-
// triangle mesh is drawn as a display mesh within the viewport's budget while the statistics
// keep the true count; a mesh within the budget is drawn as it is; the wireframe is drawn from
// the distinct edges; a change of vertical exaggeration keeps the interior / exterior tint.
// Paint times (upload and draw, glFinish after each) are printed and appended to
// test_output/ui/event_loop.txt — measured, never asserted.
#include "splinewave/io/grid_io.hpp"
#include "splinewave/mesh/mesh_error.hpp"
#include "splinewave/mesh/quadtree_insertion.hpp"
#include "splinewave/ui/display_lod.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QtTest>

using namespace splinewave;

namespace {

/// Pixels that differ between two images of one size.
int differingPixels(const QImage& a, const QImage& b) {
  const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int j = 0; j < x.height(); ++j)
    for (int i = 0; i < x.width(); ++i) n += x.pixel(i, j) != y.pixel(i, j) ? 1 : 0;
  return n;
}

} // namespace

class DisplayLodTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void uniqueEdgesListEachEdgeOnce() {
    // Two triangles sharing the edge 1–2: five distinct edges.
    const std::vector<std::uint32_t> edges = ui::uniqueEdges({0, 1, 2, 2, 1, 3});
    QCOMPARE(edges.size(), std::size_t(10));
    QSet<QPair<std::uint32_t, std::uint32_t>> seen;
    for (std::size_t i = 0; i < edges.size(); i += 2) {
      QVERIFY(edges[i] < edges[i + 1]);
      seen.insert({edges[i], edges[i + 1]});
    }
    QCOMPARE(seen.size(), 5);
    QVERIFY(seen.contains({1, 2}));
    QVERIFY(!seen.contains({0, 3}));
  }

  void rescaledHeightsKeepColoursAndTransformNormals() {
    // The plane z = x: normal (−1, 0, 1)/√2; twice as high it is z = 2x, normal (−2, 0, 1)/√5.
    ui::SurfaceMesh s;
    const QVector3D n = QVector3D(-1, 0, 1).normalized();
    for (float x : {0.0f, 1.0f})
      for (float y : {0.0f, 1.0f}) s.vertices.push_back({{x, y, x}, {n.x(), n.y(), n.z()}, {0.9f, 0.2f, 0.1f}});
    s.boundsMax = QVector3D(1, 1, 1);
    ui::rescaleHeights(s, 1.5, 3.0);
    const QVector3D expected = QVector3D(-2, 0, 1).normalized();
    for (const ui::SurfaceVertex& v : s.vertices) {
      QCOMPARE(v.position[2], 2 * v.position[0]);
      QVERIFY(std::abs(v.normal[0] - expected.x()) < 1e-6f && std::abs(v.normal[2] - expected.z()) < 1e-6f);
      QCOMPARE(v.color[0], 0.9f);
    }
    QCOMPARE(s.boundsMax.z(), 2.0f);
  }

  void displayMeshStaysWithinTheBudgetAndReportsItsError() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    const grid::Grid g = io::readGrid(dem.toStdString());
    mesh::InsertionSettings s;
    s.epsilon = 1.0;
    auto full = std::make_shared<const mesh::TriMesh>(mesh::meshTerrain(g, s).mesh);
    ui::DisplayDetail detail;
    detail.triangleBudget = 30'000;
    const ui::DisplayMesh d = ui::terrainDisplayMesh(full, g, {}, 1.0, detail);
    QVERIFY(d.simplified);
    QVERIFY(d.mesh != full);
    QVERIFY(d.mesh->n_faces() <= detail.triangleBudget);
    QVERIFY(d.mesh->n_faces() > detail.triangleBudget / 2);
    const mesh::VerticalError e = mesh::verticalError(*d.mesh, g.values, g.dims[0], g.dims[1]);
    QCOMPARE(d.maxError, e.maxError);
    QVERIFY(d.maxError > 1.0); // coarser than the 1 m mesh
    QCOMPARE(d.errorPixels, 0.0); // no view given
    // A view where half a pixel is 4 × the budget mesh's error: fewer triangles suffice.
    detail.pixelsPerUnit = 0.5 / (4 * d.maxError);
    const ui::DisplayMesh coarse = ui::terrainDisplayMesh(full, g, {}, 1.0, detail);
    QVERIFY(coarse.mesh->n_faces() < d.mesh->n_faces());
    QVERIFY2(coarse.errorPixels <= 0.5 + 1e-9, qPrintable(QString::number(coarse.errorPixels)));
    // Within the budget: the mesh itself.
    detail.triangleBudget = full->n_faces();
    const ui::DisplayMesh same = ui::terrainDisplayMesh(full, g, {}, 1.0, detail);
    QVERIFY(!same.simplified);
    QCOMPARE(same.mesh, full);
    QCOMPARE(ui::displayTriangleBudget(1e9), ui::kMaxDisplayTriangles);
    QCOMPARE(ui::displayTriangleBudget(100), ui::kMinDisplayTriangles);
  }

  void demMeshIsDrawnWithinTheBudgetWithTrueStatistics() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    ui::Project p = window.project();
    p.reconstruction.epsilon0 = 0.002; // ≈ 1.7 m: the 260k-triangle mesh of the issue
    window.setProject(p);
    window.loadFile(dem);
    window.waitForIdle();
    ui::Viewport* v = window.viewport();
    QVERIFY(window.reconstructionMesh());
    const std::size_t trueTriangles = window.reconstructionMesh()->n_faces();
    QVERIFY(trueTriangles > ui::kMaxDisplayTriangles);
    QCOMPARE(v->displayMode(), ui::Viewport::DisplayMode::Mesh);
    QCOMPARE(v->triangleCount(), trueTriangles); // what Statistics report
    QVERIFY(window.statisticsPanel()->text().contains(QString::number(trueTriangles)));
    QVERIFY(v->drawingDisplayMesh());
    QVERIFY(v->drawnTriangleCount() <= v->displayDetail().triangleBudget);
    QVERIFY(v->drawnTriangleCount() * 10 < trueTriangles * 4);
    QVERIFY(window.statusSummary().contains("display mesh"));

    v->setPaintProfiling(true);
    const QImage solid = v->grabFramebuffer();
    v->update();
    v->grabFramebuffer();
    const auto solidTime = v->lastPaintTiming();
    v->setWireframe(true);
    const QImage edges = v->grabFramebuffer();
    const double firstEdgeMs = v->lastPaintTiming().drawMs;
    v->update();
    v->grabFramebuffer();
    const auto edgeTime = v->lastPaintTiming();
    v->setWireframe(false);
    v->setPaintProfiling(false);
    ui::test::recordMeasurement(QString("DEM mesh of %1 triangles drawn as %2 (display mesh, vertical error %3 m = %4 px) at %5×%6: "
                   "upload %7 ms, draw %8 ms, with edges %9 ms (first frame with edges %10 ms)")
               .arg(trueTriangles).arg(v->drawnTriangleCount()).arg(window.reconstructionSurface()->maxError, 0, 'f', 1)
               .arg(v->displayErrorPixels(), 0, 'f', 2).arg(solid.width()).arg(solid.height())
               .arg(solidTime.uploadMs, 0, 'f', 1).arg(solidTime.drawMs, 0, 'f', 1).arg(edgeTime.drawMs, 0, 'f', 1).arg(firstEdgeMs, 0, 'f', 1));
    ui::test::writeTestImage(solid, "display_lod_dem");
    ui::test::writeTestImage(edges, "display_lod_dem_edges");
    QVERIFY(ui::test::distinctColors(solid) > 2000);
    QVERIFY(solid.pixelColor(solid.width() / 2, solid.height() / 2) != v->palette().window().color());
    // The edges are drawn: many pixels change, and they darken toward the edge grey.
    QVERIFY2(differingPixels(solid, edges) > solid.width() * solid.height() / 10,
             qPrintable(QString::number(differingPixels(solid, edges))));
  }

  void smallMeshIsDrawnAsItIs() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    ui::Project p = window.project();
    p.reconstruction.epsilon0 = 0.1;
    window.setProject(p);
    window.loadFile(dem);
    window.waitForIdle();
    ui::Viewport* v = window.viewport();
    QVERIFY(window.reconstructionMesh());
    QVERIFY2(window.reconstructionMesh()->n_faces() < window.viewport()->displayDetail().triangleBudget,
             qPrintable(QString("%1 triangles, budget %2").arg(window.reconstructionMesh()->n_faces())
                            .arg(window.viewport()->displayDetail().triangleBudget)));
    QVERIFY(!v->drawingDisplayMesh());
    QCOMPARE(v->drawnTriangleCount(), v->triangleCount());
    QCOMPARE(v->displayErrorPixels(), 0.0);
  }

  void interiorTintSurvivesAChangeOfExaggeration() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.loadFile(dem);
    window.waitForIdle();
    ui::Project p = window.project();
    p.implicit.isovalues = {500};
    p.implicit.showInterior = true;
    window.setProject(p);
    window.waitForIdle();
    const QSize size(480, 360);
    const int before = ui::test::warmPixels(ui::renderScreenshot(window, size));
    ui::Viewport* v = window.viewport();
    const double e = v->verticalExaggeration();
    v->setVerticalExaggeration(e * 2);
    QCOMPARE(v->verticalExaggeration(), e * 2);
    const QImage higher = ui::renderScreenshot(window, size);
    ui::test::writeTestImage(higher, "display_lod_interior_exaggerated");
    const int after = ui::test::warmPixels(higher);
    qInfo("warm pixels at ×%g / ×%g: %d / %d", e, 2 * e, before, after);
    QVERIFY2(before > 1000, qPrintable(QString::number(before)));
    QVERIFY2(after > before / 2, qPrintable(QString("%1 → %2").arg(before).arg(after)));
    v->setVerticalExaggeration(e);
    QVERIFY2(ui::test::warmPixels(ui::renderScreenshot(window, size)) > before / 2, "tint lost going back");
  }

  void zoomingInOnACoarseDisplayMeshAsksForDetailOnce() {
    // A height field and a display mesh of it coarser than the budget, made for the current view
    // with an error of 0.8 px: zooming in makes that error grow past 1 px and 1.5× its own.
    auto g = std::make_shared<grid::Grid>(grid::Grid::filled({65, 65}));
    for (std::size_t j = 0; j < 65; ++j)
      for (std::size_t i = 0; i < 65; ++i) g->values[i + 65 * j] = 20 * std::sin(double(i) / 6) * std::cos(double(j) / 9);
    ui::Viewport v;
    v.resize(400, 300);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    v.setGrid(g);
    mesh::InsertionSettings s;
    s.epsilon = 4.0;
    auto coarse = std::make_shared<const mesh::TriMesh>(mesh::meshTerrain(*g, s).mesh);
    v.setMesh(coarse); // the camera fits the mesh before the detail is read
    auto prepared = std::make_shared<ui::PreparedSurface>();
    prepared->source = coarse.get();
    prepared->frame = v.frameFor(*g);
    std::tie(prepared->low, prepared->high) = v.valueRange();
    prepared->surface = ui::buildDisplaySurface(*coarse, prepared->frame, prepared->low, prepared->high);
    prepared->simplified = true;
    prepared->pixelsPerDataUnit = v.displayDetail().pixelsPerUnit * prepared->frame.exaggeration;
    QVERIFY(prepared->pixelsPerDataUnit > 0);
    prepared->maxError = 0.8 / prepared->pixelsPerDataUnit;
    QSignalSpy wanted(&v, &ui::Viewport::displayDetailWanted);
    v.setMesh(coarse, prepared);
    QVERIFY(v.drawingDisplayMesh());
    QVERIFY2(std::abs(v.displayErrorPixels() - 0.8) < 1e-6, qPrintable(QString::number(v.displayErrorPixels())));
    auto wheel = [&v] {
      const QPointF centre(200, 150);
      QWheelEvent e(centre, v.mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
      QCoreApplication::sendEvent(&v, &e);
    };
    wheel(); // each step × 1 / 0.85: 0.94 px
    QCOMPARE(wanted.count(), 0);
    wheel(); // 1.11 px: above 1 px, but not 1.5 × 0.8
    QCOMPARE(wanted.count(), 0);
    wheel(); // 1.30 px
    QCOMPARE(wanted.count(), 1);
    qInfo("display error after zooming in: %.2f px", v.displayErrorPixels());
    wheel();
    QCOMPARE(wanted.count(), 1); // once per prepared surface
  }
};

QTEST_MAIN(DisplayLodTest)
#include "display_lod_test.moc"
