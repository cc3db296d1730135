// SPDX-License-Identifier: AGPL-3.0-or-later
// 1-D curves (paper §4.1, Figs. 12 and 14): sample_data/curve/ opens as the adaptive line
// segments of the core's point insertion over the original samples, and the segments refine as
// the stream's channels arrive; a parametric curve (x, y components) is drawn as points, not as
// a 500 × 2 height field.
#include "splinewave/ui/curve_view.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/stream_player.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QtTest>

using namespace splinewave;

namespace {

/// sample_data/curve/NAME beside the sample DEM's folder; empty if absent.
QString sampleCurve(const QString& name) {
  const QString dem = ui::test::sampleDem();
  if (dem.isEmpty()) return {};
  const QString path = QFileInfo(dem).dir().filePath("../curve/" + name);
  return QFileInfo::exists(path) ? path : QString();
}

/// Pixels in the segments' orange.
int orangePixels(const QImage& image) {
  return ui::test::countPixels(image, [](QRgb c) {
    return qRed(c) > 180 && qGreen(c) > 90 && qGreen(c) < 190 && qBlue(c) < 90;
  });
}

} // namespace

class CurveViewTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void curvesAreRecognised() {
    auto g = [](std::vector<std::size_t> dims, std::vector<std::string> components = {}) {
      grid::Grid out = grid::Grid::filled(dims);
      out.components = std::move(components);
      return out;
    };
    QVERIFY(ui::isCurve(g({100})));
    QVERIFY(ui::isCurve(g({100, 1, 1})));
    QVERIFY(!ui::isCurve(g({100, 2})));          // a 100 × 2 grid
    QVERIFY(ui::isCurve(g({100, 2}, {"x", "y"}))); // a parametric curve
    QVERIFY(ui::isParametricCurve(g({100, 3}, {"x", "y", "z"})));
    QVERIFY(!ui::isCurve(g({20, 20})));
    QVERIFY(!ui::isCurve(g({1})));
  }

  void curveOpensAsAdaptiveSegments() {
    const QString path = sampleCurve("spiral.json");
    if (path.isEmpty()) QSKIP("sample curve not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QVERIFY(window.openFile(path));
    window.waitForIdle();
    QCOMPARE(errors.count(), 0);
    ui::Viewport* v = window.viewport();
    QCOMPARE(v->displayMode(), ui::Viewport::DisplayMode::Curve);
    QVERIFY(window.reconstructionCurve());
    const auto& curve = *window.reconstructionCurve();
    const std::size_t n = window.dataset()->dims[0];
    QCOMPARE(v->curveSegmentCount(), curve.kept.size() - 1);
    QVERIFY2(v->curveSegmentCount() > 10 && curve.kept.size() < n / 2,
             qPrintable(QString("%1 segments of %2 samples").arg(v->curveSegmentCount()).arg(n)));
    const double range = window.dataset()->valueRange().second - window.dataset()->valueRange().first;
    QVERIFY(curve.maxError <= window.project().reconstruction.epsilon0 * range + 1e-12); // the guarantee
    QVERIFY(window.statusSummary().contains("adaptive segments"));
    const QImage image = ui::renderScreenshot(window, QSize(640, 400));
    ui::test::writeTestImage(image, "curve_spiral");
    QVERIFY2(orangePixels(image) > 500, qPrintable(QString::number(orangePixels(image))));
    QVERIFY(!v->pick(QPointF(320, 200))); // nothing to pick on a curve, and no crash
  }

  void segmentsRefineAsChannelsArrive() {
    const QString path = sampleCurve("spiral.json");
    if (path.isEmpty()) QSKIP("sample curve not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    ui::Project p = window.project();
    p.reconstruction.epsilon0 = 0.002;
    window.setProject(p);
    QVERIFY(window.openFile(path));
    window.waitForIdle();
    ui::StreamPlayer* player = window.streamPlayer();
    QVERIFY(player->totalBytes() > 0);
    QMetaObject::invokeMethod(window.streamPanel(), "resetRequested");
    QStringList counts;
    std::vector<std::size_t> segments;
    for (int c = 1; c == 1 || c <= int(player->channelCount()); ++c) { // the header arrives with channel 1
      QMetaObject::invokeMethod(window.streamPanel(), "stepRequested");
      window.waitForIdle();
      QCOMPARE(window.shownChannels(), c);
      QCOMPARE(window.viewport()->displayMode(), ui::Viewport::DisplayMode::Curve);
      QVERIFY(window.reconstructionCurve());
      segments.push_back(window.viewport()->curveSegmentCount());
      counts << QString::number(segments.back());
    }
    qInfo("adaptive segments per channel: %s", qPrintable(counts.join(", ")));
    QVERIFY(segments.size() >= 4);
    // The first channels are the coarse B-spline: few segments; the full stream needs many more.
    QVERIFY2(segments.back() > 2 * segments.front(), qPrintable(counts.join(", ")));
  }

  void parametricCurveIsDrawnAsPoints() {
    const QString path = sampleCurve("spiral_xy.json");
    if (path.isEmpty()) QSKIP("sample curve not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    QVERIFY(window.openFile(path));
    window.waitForIdle();
    QCOMPARE(window.viewport()->displayMode(), ui::Viewport::DisplayMode::Curve); // not a height field
    QVERIFY(window.reconstructionCurve());
    QVERIFY(window.viewport()->curveSegmentCount() > 10);
    const QImage image = ui::renderScreenshot(window, QSize(500, 500));
    ui::test::writeTestImage(image, "curve_spiral_xy");
    QVERIFY(orangePixels(image) > 500);
  }
};

QTEST_MAIN(CurveViewTest)
#include "curve_view_test.moc"
