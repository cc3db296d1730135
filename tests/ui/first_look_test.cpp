// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio's first look (issue 10, "First-look polish"): the window opens large (or at the
// last geometry), the left dock shows the tab that fits the dataset, the Statistics chart has
// readable axes before data and one point per channel, no-data is never drawn, the colour map
// is saved in the project, and the default compression is a quality target.
#include "splinewave/ui/color_map.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/project.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/stream_player.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QAction>
#include <QChart>
#include <QChartView>
#include <QDockWidget>
#include <QGraphicsTextItem>
#include <QScreen>
#include <QSettings>
#include <QValueAxis>
#include <QtTest>

#include <cmath>

using namespace splinewave;

namespace {

/// A DEM-like grid (smooth hills, values 100 … 900) whose no-data cells surround an elliptical
/// "country": 46 % of the samples are no-data, as on a country's national DEM.
std::shared_ptr<grid::Grid> maskedDem(std::size_t nx = 240, std::size_t ny = 200) {
  auto g = std::make_shared<grid::Grid>(grid::Grid::filled({nx, ny}));
  g->noData.assign(nx * ny, 0);
  const double cx = double(nx - 1) / 2, cy = double(ny - 1) / 2;
  for (std::size_t y = 0; y < ny; ++y)
    for (std::size_t x = 0; x < nx; ++x) {
      const std::size_t i = x + nx * y;
      g->values[i] = 500 + 250 * std::sin(double(x) / 17.0) * std::cos(double(y) / 23.0) + 150 * std::sin(double(x + y) / 41.0);
      const double u = (double(x) - cx) / 100.0, v = (double(y) - cy) / 82.5;
      if (u * u + v * v > 1.0) {
        g->noData[i] = 1;
        g->values[i] = -9999; // the file's no-data value, never shown
      }
    }
  return g;
}

/// Distance-like measure of sample (x, y) outside the "country" of maskedDem (> 1 outside).
double ellipseRadius(double x, double y, std::size_t nx = 240, std::size_t ny = 200) {
  const double u = (x - double(nx - 1) / 2) / 100.0, v = (y - double(ny - 1) / 2) / 82.5;
  return std::sqrt(u * u + v * v);
}

bool sameColor(QRgb a, QRgb b, int tolerance = 6) {
  return std::abs(qRed(a) - qRed(b)) <= tolerance && std::abs(qGreen(a) - qGreen(b)) <= tolerance &&
         std::abs(qBlue(a) - qBlue(b)) <= tolerance;
}

/// True if the dock \p name is on screen: not hidden behind another tab (tabbed docks stay
/// "visible" in Qt's sense).
bool shown(ui::MainWindow& window, const char* name) {
  auto* dock = window.findChild<QDockWidget*>(name);
  return dock && !dock->visibleRegion().isEmpty();
}

} // namespace

class FirstLookTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("SplinewaveTests");
    QCoreApplication::setApplicationName("first_look_test");
    QSettings().remove("window/geometry");
  }

  void windowOpensLargeOrAtTheLastGeometry() {
    const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
    {
      ui::MainWindow window;
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      ui::test::writeTestImage(window.grab().toImage(), "first_look_window");
      const QSize size = window.frameGeometry().size();
      QVERIFY2(size.width() >= 0.8 * available.width() && size.height() >= 0.8 * available.height(),
               qPrintable(QString("%1×%2 of %3×%4").arg(size.width()).arg(size.height())
                              .arg(available.width()).arg(available.height())));
      // The viewport takes most of the window.
      const QSize view = window.viewport()->size();
      QVERIFY2(view.width() >= 0.5 * window.width() && view.height() >= 0.6 * window.height(),
               qPrintable(QString("viewport %1×%2 of %3×%4").arg(view.width()).arg(view.height())
                              .arg(window.width()).arg(window.height())));
      window.setErrorDialogsEnabled(false);
      window.resize(900, 640);
      QTRY_COMPARE(window.size(), QSize(900, 640));
      window.close(); // saves the geometry
    }
    ui::MainWindow again;
    QCOMPARE(again.size(), QSize(900, 640)); // the last geometry
    QSettings().remove("window/geometry");
  }

  void leftDockShowsTheTabThatFitsTheKind() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setAutoCompress(false);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(shown(window, "compressionDock")); // before data
    window.setGrid(maskedDem(), "terrain");
    QTRY_VERIFY(shown(window, "compressionDock"));
    QVERIFY(!shown(window, "sliceDock")); // slices are for volumes
    window.setGrid(ui::test::ballVolume(24, 8), "volume");
    QTRY_VERIFY(shown(window, "sliceDock"));
    QVERIFY(!shown(window, "compressionDock"));
    window.setGrid(maskedDem(), "terrain again");
    QTRY_VERIFY(shown(window, "compressionDock"));
  }

  void chartAxesAreReadableBeforeData() {
    ui::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* view = window.statisticsPanel()->findChild<QChartView*>();
    QVERIFY(view);
    const auto axes = view->chart()->axes();
    QCOMPARE(axes.size(), 3);
    for (QAbstractAxis* a : axes) {
      auto* axis = qobject_cast<QValueAxis*>(a);
      QVERIFY(axis);
      // Three or more ticks whose integer labels all differ (0 … 1 with "%d" read "0 0 0 0").
      const double step = (axis->max() - axis->min()) / (axis->tickCount() - 1);
      QVERIFY2(axis->tickCount() >= 3 && step >= 1 && step == std::floor(step),
               qPrintable(QString("%1: %2 … %3, %4 ticks").arg(axis->titleText()).arg(axis->min())
                              .arg(axis->max()).arg(axis->tickCount())));
      // Titles fit their axis (Qt Charts elides them: "PSNR (…").
      const double room = axis->orientation() == Qt::Vertical ? view->chart()->plotArea().height()
                                                               : view->chart()->plotArea().width();
      const int needed = QFontMetrics(axis->titleFont()).horizontalAdvance(axis->titleText());
      QVERIFY2(needed < room, qPrintable(QString("%1: %2 px title on a %3 px axis").arg(axis->titleText())
                                             .arg(needed).arg(room)));
    }
    // No label or title drawn elided.
    int texts = 0;
    for (QGraphicsItem* item : view->scene()->items()) {
      const auto* text = dynamic_cast<const QGraphicsTextItem*>(item);
      if (!text || !text->isVisible()) continue;
      ++texts;
      const QString t = text->toPlainText();
      QVERIFY2(!t.contains(QChar(0x2026)) && !t.contains("..."), qPrintable(t));
    }
    QVERIFY(texts >= 3 + 5 + 7 + 3); // titles and tick labels
  }

  void chartHasOnePointPerChannel() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setGrid(maskedDem(), "masked");
    window.waitForIdle();
    QVERIFY(window.compressedStream());
    ui::StreamPlayer* player = window.streamPlayer();
    for (int step = 0; step < 64 && !player->atEnd(); ++step) {
      QMetaObject::invokeMethod(window.streamPanel(), "stepRequested");
      window.waitForIdle();
    }
    QVERIFY(player->atEnd());
    const int channels = int(player->channelCount());
    const QList<QPointF> psnr = window.statisticsPanel()->psnrPoints();
    QCOMPARE(psnr.size(), channels);
    for (int i = 1; i < psnr.size(); ++i)
      QVERIFY2(psnr[i].x() > psnr[i - 1].x(), qPrintable(QString("channels %1 and %2 at %3 bytes")
                                                        .arg(i).arg(i + 1).arg(psnr[i].x())));
  }

  void noDataIsNeverDrawn() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    auto g = maskedDem();
    window.setGrid(g, "masked");
    window.waitForIdle();
    QVERIFY(window.reconstructionMesh()); // the adaptive mesh of the reconstruction is shown
    QCOMPARE(window.viewport()->mesh(), window.reconstructionMesh());
    window.viewport()->setColorBarVisible(false);
    window.viewport()->setStandardView(ui::StandardView::Top);
    const QImage image = ui::renderScreenshot(window, QSize(480, 400)).convertToFormat(QImage::Format_RGB32);
    ui::test::writeTestImage(image, "first_look_masked_dem");
    const QRgb background = image.pixel(1, 1);
    int masked = 0, maskedDrawn = 0, valid = 0, validDrawn = 0;
    for (std::size_t y = 0; y < g->dims[1]; y += 3)
      for (std::size_t x = 0; x < g->dims[0]; x += 3) {
        const double r = ellipseRadius(double(x), double(y));
        if (r > 0.93 && r < 1.07) continue; // the coast: triangles there may reach a sample over
        const QPointF p = window.viewport()->widgetPosition(double(x), double(y), 500.0);
        const QPoint px(int(std::lround(p.x())), int(std::lround(p.y())));
        if (!image.rect().contains(px)) continue;
        const bool drawn = !sameColor(image.pixel(px), background);
        if (r >= 1.07) {
          ++masked;
          maskedDrawn += drawn ? 1 : 0;
        } else {
          ++valid;
          validDrawn += drawn ? 1 : 0;
        }
      }
    QVERIFY2(masked > 500 && valid > 500, qPrintable(QString("%1 masked, %2 valid").arg(masked).arg(valid)));
    QVERIFY2(validDrawn > 0.98 * valid, qPrintable(QString("%1 of %2 valid drawn").arg(validDrawn).arg(valid)));
    QVERIFY2(maskedDrawn == 0, qPrintable(QString("%1 of %2 no-data pixels drawn").arg(maskedDrawn).arg(masked)));
  }

  void colorMapIsSavedInTheProject() {
    const QString path = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("first_look_color_map.swproj");
    QImage terrainImage;
    {
      ui::MainWindow window;
      window.setErrorDialogsEnabled(false);
      window.setAutoCompress(false);
      window.setGrid(maskedDem(), "masked");
      terrainImage = ui::renderScreenshot(window, QSize(320, 240));
      QCOMPARE(window.project().view.colorMap, QString("terrain"));
      auto* viridis = window.findChild<QAction*>("colorMap_viridis");
      QVERIFY(viridis);
      viridis->trigger();
      QCOMPARE(window.project().view.colorMap, QString("viridis"));
      QCOMPARE(window.viewport()->colorMap(), QString("viridis"));
      QVERIFY(window.isModified());
      const QImage viridisImage = ui::renderScreenshot(window, QSize(320, 240));
      QVERIFY(viridisImage != terrainImage); // the surface is coloured by the map chosen
      window.saveProjectAs(path);
    }
    const ui::Project loaded = ui::loadProject(path);
    QCOMPARE(loaded.view.colorMap, QString("viridis"));
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setProject(loaded);
    QCOMPARE(window.viewport()->colorMap(), QString("viridis"));
    QVERIFY(window.findChild<QAction*>("colorMap_viridis")->isChecked());

    // A project without the field (written before it existed) opens with the terrain map.
    QByteArray json = ui::projectToJson(loaded, QDir(SPLINEWAVE_TEST_OUTPUT_DIR).path());
    QVERIFY(json.contains("\"color_map\": \"viridis\""));
    json.replace("\"color_map\": \"viridis\"", "\"color_map_removed\": 0");
    QCOMPARE(ui::projectFromJson(json, SPLINEWAVE_TEST_OUTPUT_DIR, "old.swproj").view.colorMap, QString("terrain"));
    json.replace("\"color_map_removed\": 0", "\"color_map\": \"rainbow\"");
    QVERIFY_THROWS_EXCEPTION(ui::ProjectError, ui::projectFromJson(json, SPLINEWAVE_TEST_OUTPUT_DIR, "bad.swproj"));
  }

  void colorMapsFollowTheirDefinitions() {
    auto near = [](const QVector3D& c, int r, int g, int b) {
      return std::abs(c.x() * 255 - r) < 1 && std::abs(c.y() * 255 - g) < 1 && std::abs(c.z() * 255 - b) < 1;
    };
    const ui::ColorMap viridis = ui::ColorMap::viridis();
    QVERIFY(near(viridis.map(0.0), 0x44, 0x01, 0x54));
    QVERIFY(near(viridis.map(0.5), 0x21, 0x91, 0x8c));
    QVERIFY(near(viridis.map(1.0), 0xfd, 0xe7, 0x25));
    // Perceptually ordered: lightness (Rec. 709 luma as a proxy) grows monotonically.
    double previous = -1;
    for (int k = 0; k <= 100; ++k) {
      const QVector3D c = viridis.map(k / 100.0);
      const double luma = 0.2126 * c.x() + 0.7152 * c.y() + 0.0722 * c.z();
      QVERIFY2(luma > previous, qPrintable(QString("t = %1").arg(k / 100.0)));
      previous = luma;
    }
    // Bathymetry over −300 … 900: blue below the coast at t = 0.25, land tints above.
    const ui::ColorMap bathymetry = ui::ColorMap::bathymetry(-300, 900);
    const QVector3D sea = bathymetry.map(0.2499), land = bathymetry.map(0.2501);
    QVERIFY(sea.z() > sea.x() + 0.1 && sea.z() >= sea.y());
    QVERIFY(land.y() > land.z()); // green lowlands
    QCOMPARE(ui::ColorMap::bathymetry(10, 900).map(0.3), ui::ColorMap::terrain().map(0.3)); // no sea
    const QVector3D deep = ui::ColorMap::bathymetry(-900, -10).map(0.9);
    QVERIFY(deep.z() > deep.x() + 0.3); // all sea
    QCOMPARE(ui::ColorMap::named("grey", 0, 1).map(0.5), QVector3D(0.5f, 0.5f, 0.5f));
    QCOMPARE(ui::colorMapNames(), QStringList({"terrain", "bathymetry", "grey", "viridis"}));
  }

  void defaultCompressionIsAQualityTarget() {
    const ui::Project project;
    QCOMPARE(project.compression.target, QString("psnr"));
    QCOMPARE(project.compression.targetValue, 45.0);
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setGrid(maskedDem(), "masked");
    window.waitForIdle();
    QVERIFY(window.compressedStream());
    const double psnr = window.compressReport().psnrDb;
    QVERIFY2(psnr >= 45.0 - 0.5, qPrintable(QString("%1 dB").arg(psnr))); // the target, not a kept fraction
    // The sample DEM at the default target: the time is recorded (for interactive use it must
    // stay well under a second), never asserted.
    const QString dem = ui::test::sampleDem();
    if (!dem.isEmpty()) {
      ui::MainWindow demWindow;
      demWindow.setErrorDialogsEnabled(false);
      QElapsedTimer clock;
      clock.start();
      demWindow.loadFile(dem);
      demWindow.waitForIdle();
      const double ms = double(clock.nsecsElapsed()) / 1e6;
      const auto& r = demWindow.compressReport();
      QVERIFY(r.psnrDb >= 45.0 - 0.5);
      double compressMs = 0;
      QStringList stages;
      for (const auto& [stage, t] : r.timingsMs) {
        if (stage == "total") compressMs = t;
        else stages << QString("%1 %2").arg(QString::fromStdString(stage)).arg(t, 0, 'f', 0);
      }
      ui::test::recordMeasurement(QString("sample DEM at the default target PSNR 45 dB: %1 dB, %2 bytes, %3 bits/value; "
                                          "compressor %4 ms (%6 ms), file to reconstruction shown %5 ms (background jobs run at nice +10)")
                                      .arg(r.psnrDb, 0, 'f', 2).arg(r.compressedBytes).arg(r.bitsPerValue, 0, 'f', 3)
                                      .arg(compressMs, 0, 'f', 0).arg(ms, 0, 'f', 0).arg(stages.join(", ")));
    }
    // A project that names "keep" without a value keeps its old default fraction.
    QJsonObject root = QJsonDocument::fromJson(ui::projectToJson(ui::Project{}, SPLINEWAVE_TEST_OUTPUT_DIR)).object();
    QJsonObject compression = root["compression"].toObject();
    compression["target"] = "keep";
    compression.remove("target_value");
    root["compression"] = compression;
    const QByteArray json = QJsonDocument(root).toJson();
    const ui::Project old = ui::projectFromJson(json, SPLINEWAVE_TEST_OUTPUT_DIR, "old.swproj");
    QCOMPARE(old.compression.target, QString("keep"));
    QCOMPARE(old.compression.targetValue, 0.05);
  }
};

QTEST_MAIN(FirstLookTest)
#include "first_look_test.moc"
