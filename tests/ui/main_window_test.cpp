// SPDX-License-Identifier: AGPL-3.0-or-later
// MainWindow: read errors are reported (dialog naming the file, signal) without crashing and
// without losing the grid shown; the status bar shows dims and value range.
#include "splinewave/ui/main_window.hpp"

#include "splinewave/error.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QMessageBox>
#include <QtTest>

using namespace splinewave;

class MainWindowTest : public QObject {
  Q_OBJECT

public:
  /// Called by QTEST_MAIN before the QApplication exists.
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void missingFileIsReportedWithoutCrashing() {
    const QString missing = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("no-such-grid.tif");
    ui::MainWindow window;
    window.setGrid(std::make_shared<grid::Grid>(grid::Grid::filled({5, 4})), "kept");
    window.setErrorDialogsEnabled(false);
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QVERIFY(!window.openFile(missing));
    QCOMPARE(errors.count(), 1);
    QVERIFY2(errors.front().front().toString().contains(missing),
             qPrintable(errors.front().front().toString()));
    QVERIFY_THROWS_EXCEPTION(FileError, window.loadFile(missing));
    QCOMPARE(window.currentFile(), QString("kept")); // the previous grid stays
    QVERIFY(window.viewport()->grid());
  }

  void errorDialogNamesTheFile() {
    const QString missing = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("also-missing.tif");
    ui::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString dialogText;
    QTimer closer;
    connect(&closer, &QTimer::timeout, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        dialogText = box->text();
        box->accept();
      }
    });
    closer.start(50);
    QVERIFY(!window.openFile(missing)); // returns once the dialog is closed
    QVERIFY2(dialogText.contains(missing), qPrintable(dialogText));
  }

  void statusBarShowsDimsAndValueRange() {
    auto g = std::make_shared<grid::Grid>(grid::Grid::filled({5, 4}));
    for (std::size_t i = 0; i < g->values.size(); ++i) g->values[i] = double(i) - 3.5;
    ui::MainWindow window;
    window.setGrid(g, "synthetic");
    const QString status = window.statusSummary();
    QVERIFY2(status.contains("dims 5 × 4"), qPrintable(status));
    QVERIFY2(status.contains("values -3.5 … 15.5"), qPrintable(status));
    QVERIFY2(status.contains("exaggeration"), qPrintable(status));
  }

  void parametricSurfaceOpensAsAMeshWithEdges() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample data not found");
    const QString goblet = QFileInfo(dem).dir().filePath("../parametric/goblet.json");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    QVERIFY(window.openFile(goblet));
    QCOMPARE(window.viewport()->displayMode(), ui::Viewport::DisplayMode::Mesh);
    QVERIFY(window.viewport()->wireframe());
    const std::size_t triangles = window.viewport()->triangleCount();
    QVERIFY2(triangles > 100 && triangles < 2 * 99 * 99, qPrintable(QString::number(triangles))); // adaptive
    window.waitForIdle(); // then compressed as three coordinate streams (parametric_stream_test)
    QVERIFY(window.parametricStreams());
    QCOMPARE(window.viewport()->displayMode(), ui::Viewport::DisplayMode::Mesh);
    QVERIFY(window.viewport()->wireframe());
    QVERIFY(!window.viewport()->sliceShown()); // its (u, v, component) grid is no volume to slice
    const QImage image = ui::renderScreenshot(window, QSize(400, 300));
    ui::test::writeTestImage(image, "main_window_goblet");
    QVERIFY(ui::test::distinctColors(image) > 50);
  }

  void sampleDemOpens() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    QVERIFY(window.openFile(dem));
    QVERIFY2(window.statusSummary().contains("dims 403 × 344"),
             qPrintable(window.statusSummary()));
    QVERIFY(window.windowTitle().contains("jacksboro_fault_dem.tif"));
    window.resize(900, 600);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    ui::test::writeTestImage(window.grab().toImage(), "main_window_dem"); // for a person to look
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
