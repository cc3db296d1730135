// SPDX-License-Identifier: AGPL-3.0-or-later
// Opt-in measurement (minutes; set SPLINEWAVE_MRI_RESPONSIVENESS=1, else skipped): the MRI
// project in the window — the largest event-loop stall while it loads, compresses and extracts
// the isosurface in the background, the time of one frame, and the largest stall while the
// camera is dragged. Printed and appended to test_output/ui/event_loop.txt, never asserted
// (numbers, not pass/fail); the test only checks that the window shows a surface.
#include "splinewave/ui/event_loop_monitor.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QtTest>

using namespace splinewave;

class MriResponsivenessTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void mriProjectStalls() {
    if (qEnvironmentVariableIntValue("SPLINEWAVE_MRI_RESPONSIVENESS") != 1)
      QSKIP("opt-in: SPLINEWAVE_MRI_RESPONSIVENESS=1 (takes minutes)");
    const QString project = QStringLiteral(SPLINEWAVE_SAMPLE_DATA_DIR "/projects/mri_isosurface.swproj");
    if (!QFileInfo::exists(project)) QSKIP("MRI project not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    ui::EventLoopMonitor monitor;
    QElapsedTimer clock;
    clock.start();
    window.loadProject(project); // reading is on the GUI thread
    const double loadMs = double(clock.nsecsElapsed()) / 1e6;
    monitor.start(5);
    QSignalSpy compressed(&window, &ui::MainWindow::compressionFinished);
    QVERIFY(compressed.wait(600000));
    QTest::qWait(200); // the first frame of the result
    // Read before waitForIdle(), which blocks the event loop by design (tests, headless).
    const double computeStall = monitor.maxGapMs();
    window.waitForIdle();
    ui::Viewport* v = window.viewport();
    QVERIFY(v->triangleCount() > 0);
    clock.restart();
    (void)v->grabFramebuffer();
    const double frameMs = double(clock.nsecsElapsed()) / 1e6;
    // Drag the camera: 20 mouse moves, each repainted.
    monitor.start(5);
    const QPoint c = v->rect().center();
    QTest::mousePress(v, Qt::LeftButton, Qt::NoModifier, c);
    for (int i = 1; i <= 20; ++i) {
      QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(4 * i, 2 * i)), v->mapToGlobal(QPointF(c + QPoint(4 * i, 2 * i))),
                       Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(v, &move);
      QTest::qWait(20);
    }
    QTest::mouseRelease(v, Qt::LeftButton, Qt::NoModifier, c + QPoint(80, 40));
    QTest::qWait(100);
    const double dragStall = monitor.maxGapMs();
    monitor.stop();
    ui::test::recordMeasurement(
        QString("MRI project (%1 isosurface triangles, drawn %2, software renderer %3): loading on the GUI thread %4 ms; "
                "largest stall while computing %5 ms; one frame %6 ms; largest stall while dragging the camera %7 ms")
            .arg(v->triangleCount()).arg(v->drawnTriangleCount()).arg(v->softwareRenderer() ? "yes" : "no")
            .arg(loadMs, 0, 'f', 1).arg(computeStall, 0, 'f', 1).arg(frameMs, 0, 'f', 1).arg(dragStall, 0, 'f', 1));
  }
};

QTEST_MAIN(MriResponsivenessTest)
#include "mri_responsiveness_test.moc"
