// SPDX-License-Identifier: AGPL-3.0-or-later
// Projects: save → reopen restores every field; a truncated, newer or otherwise corrupt file
// and a missing dataset give a clear error (captured through errorReported, no modal dialog)
// and leave both the file and the window untouched; closing with unsaved changes asks.
#include "splinewave/ui/project.hpp"

#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QAbstractButton>
#include <QMessageBox>
#include <QtTest>

using namespace splinewave;

namespace {

/// A project with every field away from its default.
ui::Project everyFieldSet(const QString& dataset) {
  ui::Project p;
  p.datasetPath = dataset;
  p.compression = {2, 4, "magnitude", "psnr", 41.5, 14, false};
  p.reconstruction = {0.0125, false, "full"};
  p.implicit = {{310.0, 355.5, 402.25}, "linear", true, true, true, 0, 0.375, true};
  p.stream = {3.75, 4};
  p.constraints = {{{{10.5, 20.25}, {50, 60}, {120.125, 80}}, 3.5, false},
                   {{{200, 100}, {250, 150}, {220, 190}}, 1.0, true}};
  p.regions = {{{{150, 170}}, {{40, 25}}, 0.7, 6.0, 1e5}, {{{300, 60}}, {{12, 30}}, -1.2, 0.0, 50}};
  p.camera = {true, {12.5, -3.25, 40}, {0.8, 0.2, 0.4, 0.4}, 1234.5};
  p.view = {true, false, false, false, false, false, 3.0, 0, 7};
  return p;
}

QString outputPath(const QString& name) { return QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath(name); }

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(bytes);
}

} // namespace

class ProjectTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("SplinewaveTests");
    QCoreApplication::setApplicationName("project_test");
  }

  void fileRoundTripKeepsEveryField() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    const ui::Project p = everyFieldSet(QFileInfo(dem).absoluteFilePath());
    const QString path = outputPath("round_trip.swproj");
    ui::saveProject(p, path);
    const ui::Project q = ui::loadProject(path);
    QVERIFY(q == p);
    QCOMPARE(q.datasetPath, p.datasetPath);
    QCOMPARE(q.constraints.size(), std::size_t(2));
    QCOMPARE(q.regions[1].rotation, -1.2);
    // On disk the dataset path is relative to the project's folder.
    const QJsonObject json = QJsonDocument::fromJson(readAll(path)).object();
    QCOMPARE(json["dataset"].toString(), QDir(QFileInfo(path).absolutePath()).relativeFilePath(p.datasetPath));
    QVERIFY(!json["dataset"].toString().startsWith('/'));
    QCOMPARE(json["version"].toInt(), ui::kProjectVersion);
  }

  void windowSaveThenReopenRestoresEverything() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    const QString path = outputPath("window_round_trip.swproj");
    ui::Project saved;
    {
      ui::MainWindow window;
      window.setErrorDialogsEnabled(false);
      window.setAutoCompress(false);
      window.loadFile(dem);
      window.setProject(everyFieldSet({}));
      QVERIFY(window.isModified());
      window.saveProjectAs(path);
      QVERIFY(!window.isModified());
      saved = window.project();
    }
    ui::MainWindow reopened;
    reopened.setErrorDialogsEnabled(false);
    reopened.setAutoCompress(false);
    reopened.loadProject(path);
    const ui::Project restored = reopened.project();
    QCOMPARE(restored.datasetPath, QFileInfo(dem).absoluteFilePath());
    QVERIFY(restored.compression == saved.compression);
    QVERIFY(restored.reconstruction == saved.reconstruction);
    QVERIFY(restored.implicit == saved.implicit);
    QVERIFY(restored.stream == saved.stream);
    QVERIFY(restored.constraints == saved.constraints);
    QVERIFY(restored.regions == saved.regions);
    QVERIFY(restored.camera == saved.camera);
    QVERIFY(restored.view == saved.view);
    QVERIFY(restored == saved);
    QCOMPARE(reopened.viewport()->constraints().size(), std::size_t(2)); // drawn
    QCOMPARE(reopened.viewport()->regions().size(), std::size_t(2));
    QVERIFY(!reopened.isModified());
    QCOMPARE(reopened.projectPath(), QFileInfo(path).absoluteFilePath());
  }

  void truncatedFileGivesTheErrorAndStaysUntouched() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    const QString path = outputPath("truncated.swproj");
    ui::saveProject(everyFieldSet(QFileInfo(dem).absoluteFilePath()), path);
    const QByteArray whole = readAll(path);
    writeAll(path, whole.left(whole.size() / 2));
    const QByteArray before = readAll(path);
    const QDateTime modified = QFileInfo(path).lastModified();

    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.setAutoCompress(false);
    window.setGrid(std::make_shared<grid::Grid>(grid::Grid::filled({6, 5}, 2.0)), "kept");
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QVERIFY(!window.openProject(path));
    QCOMPARE(errors.count(), 1);
    const QString message = errors.front().front().toString();
    QVERIFY2(message.contains(path) && message.contains("not a valid project file"), qPrintable(message));
    QCOMPARE(readAll(path), before); // the file is untouched
    QCOMPARE(QFileInfo(path).lastModified(), modified);
    QCOMPARE(window.currentFile(), QString("kept")); // and so is the window
    QVERIFY(window.projectPath().isEmpty());
    QVERIFY_THROWS_EXCEPTION(ui::ProjectError, window.loadProject(path));
  }

  void corruptFilesNameTheProblem() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    const QString dir = QFileInfo(outputPath("x")).absolutePath();
    const QByteArray good = ui::projectToJson(everyFieldSet(QFileInfo(dem).absoluteFilePath()), dir);
    struct Case {
      QByteArray text;
      ui::ProjectError::Kind kind;
      const char* expected;
    };
    QByteArray newer = good;
    newer.replace("\"version\": 2", "\"version\": 99");
    QByteArray wrongType = good;
    wrongType.replace("\"order\": 2", "\"order\": \"two\"");
    QByteArray badEnum = good;
    badEnum.replace("\"oracle\": \"magnitude\"", "\"oracle\": \"psychic\"");
    QByteArray badWidth = good;
    badWidth.replace("\"width\": 3.5", "\"width\": -1");
    const Case cases[] = {
        {newer, ui::ProjectError::Kind::NewerVersion, "newer Splinewave Studio (project version 99"},
        {wrongType, ui::ProjectError::Kind::Corrupt, "compression.order"},
        {badEnum, ui::ProjectError::Kind::Corrupt, "compression.oracle"},
        {badWidth, ui::ProjectError::Kind::Corrupt, "constraints[0].width"},
        {"[1, 2]", ui::ProjectError::Kind::Corrupt, "not a Splinewave Studio project"},
        {"", ui::ProjectError::Kind::Corrupt, "not a valid project file"},
    };
    for (const Case& c : cases) {
      QVERIFY(c.text != good);
      try {
        ui::projectFromJson(c.text, dir, "p.swproj");
        QFAIL(c.expected);
      } catch (const ui::ProjectError& e) {
        QCOMPARE(e.kind(), c.kind);
        QVERIFY2(QString(e.what()).contains(c.expected), e.what());
      }
    }
  }

  void missingDatasetIsReportedAndNothingIsLost() {
    const QString path = outputPath("missing_dataset.swproj");
    ui::Project p = everyFieldSet(outputPath("no-such-dem.tif"));
    ui::saveProject(p, path);
    const QByteArray before = readAll(path);
    try {
      ui::loadProject(path);
      QFAIL("no error");
    } catch (const ui::ProjectError& e) {
      QCOMPARE(e.kind(), ui::ProjectError::Kind::MissingDataset);
      QVERIFY2(QString(e.what()).contains("no-such-dem.tif"), e.what());
    }
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QVERIFY(!window.openProject(path));
    QCOMPARE(errors.count(), 1);
    QCOMPARE(readAll(path), before);
  }

  void closingWithUnsavedChangesAsks() {
    ui::MainWindow window;
    window.setAutoCompress(false);
    window.setGrid(std::make_shared<grid::Grid>(grid::Grid::filled({6, 5}, 2.0)), "scratch");
    window.setProject(everyFieldSet({}));
    QVERIFY(window.isModified());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString question;
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
    QTimer answerer;
    connect(&answerer, &QTimer::timeout, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
        question = box->text();
        box->button(answer)->click();
      }
    });
    answerer.start(30);
    QVERIFY(!window.close()); // Cancel keeps the window
    QVERIFY2(question.contains("unsaved changes"), qPrintable(question));
    QVERIFY(window.isVisible());
    answer = QMessageBox::Discard;
    question.clear();
    QVERIFY(window.close());
    QVERIFY(!question.isEmpty());
  }
};

QTEST_MAIN(ProjectTest)
#include "project_test.moc"
