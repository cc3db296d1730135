// SPDX-License-Identifier: AGPL-3.0-or-later
// Viewport rendering under X (Xvfb in CI): the sample DEM renders as a shaded, colour-mapped
// height field, a 3-D grid shows its middle z slice in grey, the view keys move the camera.
// Every rendered image is written to test_output/ui for inspection.
#include "splinewave/ui/viewport.hpp"

#include "splinewave/error.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "test_support.hpp"

#include <QtTest>

using namespace splinewave;
using ui::Viewport;

class ViewportTest : public QObject {
  Q_OBJECT

public:
  /// Called by QTEST_MAIN before the QApplication exists.
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void sampleDemRendersAShadedHeightField() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    ui::MainWindow window;
    window.loadFile(dem);
    QCOMPARE(window.viewport()->displayMode(), Viewport::DisplayMode::HeightField);
    const QImage image = ui::renderScreenshot(window, QSize(480, 300));
    const QString written = ui::test::writeTestImage(image, "viewport_dem");
    QCOMPARE(image.size(), QSize(480, 300));
    QVERIFY2(window.viewport()->renderError().isEmpty(),
             qPrintable(window.viewport()->renderError()));
    const int colors = ui::test::distinctColors(image);
    QVERIFY2(colors > 2000, qPrintable(QString("%1 colours only, see %2").arg(colors).arg(written)));
    QVERIFY2(image.pixelColor(240, 150) != QColor(82, 87, 110),
             qPrintable("the centre shows background, see " + written));
  }

  void volumeShowsItsMiddleSliceInGrey() {
    auto volume = std::make_shared<grid::Grid>(grid::Grid::filled({64, 48, 9}));
    for (std::size_t z = 0; z < 9; ++z)
      for (std::size_t y = 0; y < 48; ++y)
        for (std::size_t x = 0; x < 64; ++x)
          volume->values[x + 64 * (y + 48 * z)] = z == 4 ? double(x) : (z < 4 ? 0.0 : 63.0);
    ui::MainWindow window;
    window.setGrid(volume, "synthetic volume");
    QCOMPARE(window.viewport()->displayMode(), Viewport::DisplayMode::Slice);
    QCOMPARE(window.viewport()->sliceIndex(), std::size_t(4));
    QVERIFY(window.statusSummary().contains("slice z = 4"));
    const QImage image = ui::renderScreenshot(window, QSize(400, 300));
    const QString written = ui::test::writeTestImage(image, "viewport_slice");
    // Seen from the top, the slice fills the middle: grey, dark on the left, light on the right.
    const QColor centre = image.pixelColor(200, 150);
    QVERIFY2(centre.red() == centre.green() && centre.green() == centre.blue(),
             qPrintable("centre is not grey, see " + written));
    const QColor left = image.pixelColor(90, 150), right = image.pixelColor(310, 150);
    QVERIFY2(left.red() < 80 && right.red() > 175,
             qPrintable(QString("left %1, right %2, see %3").arg(left.red()).arg(right.red())
                            .arg(written)));
    QVERIFY(ui::test::distinctColors(image) > 40);
  }

  void viewKeysMoveTheCamera() {
    ui::MainWindow window;
    window.setGrid(std::make_shared<grid::Grid>(grid::Grid::filled({8, 8}, 1.0)), "flat");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    Viewport* viewport = window.viewport();
    viewport->setFocus();
    const double home = viewport->camera().distance();
    QTest::keyClick(viewport, Qt::Key_7);
    QVERIFY((viewport->camera().viewDirection() - QVector3D(0, 0, -1)).length() < 1e-4f);
    QTest::keyClick(viewport, Qt::Key_1);
    QVERIFY((viewport->camera().viewDirection() - QVector3D(0, 1, 0)).length() < 1e-4f);
    QTest::keyClick(viewport, Qt::Key_3);
    QVERIFY((viewport->camera().viewDirection() - QVector3D(-1, 0, 0)).length() < 1e-4f);
    const double before = viewport->camera().distance();
    QWheelEvent wheel(QPointF(50, 50), viewport->mapToGlobal(QPointF(50, 50)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(viewport, &wheel);
    QVERIFY(viewport->camera().distance() < before);
    QTest::keyClick(viewport, Qt::Key_Return);
    QVERIFY(viewport->camera().viewDirection().z() < -0.3f); // home view: oblique
    QVERIFY(std::abs(viewport->camera().distance() - home) < 1e-9 * home);
  }

  void unsupportedRankKeepsThePreviousScene() {
    Viewport viewport;
    viewport.setGrid(std::make_shared<grid::Grid>(grid::Grid::filled({4, 4})));
    QVERIFY_THROWS_EXCEPTION(InvalidArgument, viewport.setGrid(std::make_shared<grid::Grid>(
                                                  grid::Grid::filled({4, 4, 4, 4}))));
    QVERIFY_THROWS_EXCEPTION(InvalidArgument, viewport.setGrid(std::make_shared<grid::Grid>(
                                                  grid::Grid::filled({1, 1}))));
    QVERIFY_THROWS_EXCEPTION(InvalidArgument, viewport.setGrid(nullptr));
    QCOMPARE(viewport.displayMode(), Viewport::DisplayMode::HeightField);
    // One axis: a curve (curve_view.hpp), no longer refused.
    viewport.setGrid(std::make_shared<grid::Grid>(grid::Grid::filled({16})));
    QCOMPARE(viewport.displayMode(), Viewport::DisplayMode::Curve);
    QCOMPARE(viewport.triangleCount(), std::size_t(0));
  }
};

QTEST_MAIN(ViewportTest)
#include "viewport_test.moc"
