// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio opens a DICOM series folder: dropped on the window, or through File ▸ Open Folder;
// a folder of several series asks which one. Series are written by the test with pydicom
// (tests/data/make_dicom_series.py) from the sample MRI.
#include "splinewave/ui/main_window.hpp"

#include "splinewave/ui/surface_format.hpp"

#include <QInputDialog>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QMimeData>
#include <QProcess>
#include <QtTest>

using namespace splinewave;

class DicomFolderTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private:
  QString m_dir;
  QString m_secondUid; ///< the 5-slice series of the folder "two"

  QString caseFolder(const QString& name) const { return QDir(m_dir).filePath(name); }

  static void drop(QWidget& target, const QString& folder) {
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(folder)});
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&target, &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent dropEvent(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&target, &dropEvent);
  }

private slots:
  void initTestCase() {
    m_dir = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("dicom_studio");
    QDir(m_dir).removeRecursively();
    const QString python = QFileInfo::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const QString script = QDir(SPLINEWAVE_SAMPLE_DATA_DIR).filePath("../tests/data/make_dicom_series.py");
    QProcess p;
    p.start(python, {script, QDir(SPLINEWAVE_SAMPLE_DATA_DIR).filePath("volume/colin27_t1_1mm.nii.gz"), m_dir});
    QVERIFY(p.waitForFinished(120000));
    QVERIFY2(p.exitCode() == 0, qPrintable(p.readAllStandardError() + " (python3-pydicom installed?)"));
    m_secondUid = QJsonDocument::fromJson(p.readAllStandardOutput()).object()["two_uids"].toArray()[1].toString();
    QVERIFY(!m_secondUid.isEmpty());
  }

  void droppedFolderOpensTheSeries() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    drop(window, caseFolder("multiframe"));
    QTRY_COMPARE(window.currentFile(), caseFolder("multiframe"));
    QVERIFY2(window.statusSummary().contains("dims 181 × 217 × 12"), qPrintable(window.statusSummary()));
  }

  void fileMenuHasOpenFolder() {
    ui::MainWindow window;
    QStringList texts;
    for (QAction* menu : window.menuBar()->actions())
      if (menu->menu())
        for (QAction* a : menu->menu()->actions()) texts << a->text();
    QVERIFY2(texts.contains("Open &Folder (DICOM Series)…"), qPrintable(texts.join(" | ")));
  }

  void severalSeriesAskWhichOne() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QStringList offered;
    QTimer picker;
    connect(&picker, &QTimer::timeout, [&] {
      if (auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget())) {
        offered = dialog->comboBoxItems();
        dialog->setTextValue(m_secondUid);
        dialog->accept();
      }
    });
    picker.start(50);
    QVERIFY(window.openFile(caseFolder("two")));
    QCOMPARE(offered.size(), 2);
    QVERIFY(offered.contains(m_secondUid));
    QVERIFY2(window.statusSummary().contains("dims 181 × 217 × 5"), qPrintable(window.statusSummary()));
  }

  void aGapIsReportedNamingTheFolder() {
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QVERIFY(!window.openFile(caseFolder("gap")));
    QCOMPARE(errors.count(), 1);
    const QString message = errors.front().front().toString();
    QVERIFY2(message.contains(caseFolder("gap")) && message.contains("missing slice"), qPrintable(message));
  }
};

QTEST_MAIN(DicomFolderTest)
#include "dicom_folder_test.moc"
