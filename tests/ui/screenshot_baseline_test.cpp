// SPDX-License-Identifier: AGPL-3.0-or-later
// The viewport's picture of a fixed scene (an analytic height field with a constraint polyline,
// an ellipse, edges and the colour bar) against a baseline image in tests/ui/baselines: the mean
// colour difference and the share of clearly different pixels must stay under thresholds. A
// failing run writes the rendered image and a difference image to test_output/ui. To (re)create
// the baseline after an intended change: SPLINEWAVE_UPDATE_BASELINES=1 ui_screenshot_baseline_test.
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QtTest>

#include <cmath>

using namespace splinewave;

namespace {

constexpr double kMaxMeanDifference = 3.0;   ///< per channel, 0 … 255
constexpr double kMaxDifferentShare = 0.02;  ///< pixels with a channel differing by > 40

std::shared_ptr<grid::Grid> hills() {
  auto g = std::make_shared<grid::Grid>(grid::Grid::filled({96, 64}));
  for (std::size_t j = 0; j < 64; ++j)
    for (std::size_t i = 0; i < 96; ++i)
      g->values[i + 96 * j] = 40 * std::sin(double(i) / 9) * std::cos(double(j) / 7) + 0.3 * double(i);
  return g;
}

} // namespace

class ScreenshotBaselineTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void viewportMatchesTheBaseline() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setAutoCompress(false);
    window.setGrid(hills(), "hills");
    ui::Project p = window.project();
    p.constraints = {{{{10, 10}, {50, 40}, {90, 20}}, 2.0, false}};
    p.regions = {{{{30, 40}}, {{15, 8}}, 0.4, 2.0, 1e6}};
    p.view.wireframe = true;
    window.setProject(p);
    window.viewport()->setWireframe(true);
    const QImage image = ui::renderScreenshot(window, QSize(360, 240)).convertToFormat(QImage::Format_RGB32);
    const QString baselinePath = QDir(SPLINEWAVE_UI_BASELINE_DIR).filePath("hills_overlays.png");
    if (qEnvironmentVariableIsSet("SPLINEWAVE_UPDATE_BASELINES")) {
      QVERIFY(image.save(baselinePath));
      QSKIP("baseline written");
    }
    const QImage baseline = QImage(baselinePath).convertToFormat(QImage::Format_RGB32);
    const QString actualPath = ui::test::writeTestImage(image, "hills_overlays_actual");
    QVERIFY2(!baseline.isNull(), qPrintable("no baseline " + baselinePath + "; the rendered image is " + actualPath));
    QCOMPARE(baseline.size(), image.size());
    QImage diff(image.size(), QImage::Format_RGB32);
    double sum = 0;
    long different = 0;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const QRgb a = image.pixel(x, y), b = baseline.pixel(x, y);
        const int dr = std::abs(qRed(a) - qRed(b)), dg = std::abs(qGreen(a) - qGreen(b)),
                  db = std::abs(qBlue(a) - qBlue(b));
        sum += (dr + dg + db) / 3.0;
        if (std::max({dr, dg, db}) > 40) ++different;
        diff.setPixel(x, y, qRgb(std::min(255, dr * 4), std::min(255, dg * 4), std::min(255, db * 4)));
      }
    }
    const double mean = sum / (image.width() * image.height());
    const double share = double(different) / (image.width() * image.height());
    qInfo("mean difference %.3f, clearly different pixels %.4f%%", mean, 100 * share);
    if (mean > kMaxMeanDifference || share > kMaxDifferentShare) {
      const QString diffPath = ui::test::writeTestImage(diff, "hills_overlays_difference");
      QFAIL(qPrintable(QString("the viewport differs from %1: mean %2 (max %3), %4 % of pixels (max %5 %); "
                               "see %6 and %7")
                           .arg(baselinePath).arg(mean).arg(kMaxMeanDifference).arg(100 * share)
                           .arg(100 * kMaxDifferentShare).arg(actualPath, diffPath)));
    }
    // The test can fail: the same scene from another view is far from the baseline.
    window.viewport()->setStandardView(ui::StandardView::Top);
    const QImage other = window.viewport()->grabFramebuffer().convertToFormat(QImage::Format_RGB32)
                             .scaled(image.size());
    double otherSum = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const QRgb a = other.pixel(x, y), b = baseline.pixel(x, y);
        otherSum += (std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b))) / 3.0;
      }
    QVERIFY2(otherSum / (image.width() * image.height()) > kMaxMeanDifference, "the metric does not see a change");
  }
};

QTEST_MAIN(ScreenshotBaselineTest)
#include "screenshot_baseline_test.moc"
