// SPDX-License-Identifier: AGPL-3.0-or-later
// The project's saved "channels" setting (issue 5): a project that shows the first K channels
// opens showing them, once its compression is done.
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/project.hpp"
#include "splinewave/ui/surface_format.hpp"

#include <QtTest>

#include <cmath>

using namespace splinewave;

namespace {

constexpr std::size_t kN = 48;

double wave(std::size_t x, std::size_t y) { return 100.0 * std::sin(0.3 * double(x)) * std::cos(0.2 * double(y)) + double(x); }

/// A raw float64 grid with its JSON sidecar in the test output folder; returns the .raw path.
QString writeRawGrid() {
  const QDir dir(SPLINEWAVE_TEST_OUTPUT_DIR);
  const QString raw = dir.filePath("channels_grid.raw");
  QFile data(raw);
  if (!data.open(QIODevice::WriteOnly | QIODevice::Truncate)) return {};
  for (std::size_t y = 0; y < kN; ++y)
    for (std::size_t x = 0; x < kN; ++x) {
      const double v = wave(x, y);
      data.write(reinterpret_cast<const char*>(&v), sizeof v);
    }
  QFile sidecar(dir.filePath("channels_grid.json"));
  if (!sidecar.open(QIODevice::WriteOnly | QIODevice::Truncate)) return {};
  sidecar.write(QString(R"({"dims": [%1, %1], "type": "float64", "byte_order": "little"})").arg(kN).toUtf8());
  return raw;
}

} // namespace

class ProjectChannelsTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void openedProjectShowsItsChannels() {
    const QString raw = writeRawGrid();
    QVERIFY(!raw.isEmpty());
    ui::Project p;
    p.datasetPath = QFileInfo(raw).absoluteFilePath();
    p.compression.target = "all";
    p.stream.channels = 2;
    const QString path = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("channels.swproj");
    ui::saveProject(p, path);

    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    window.loadProject(path);
    window.waitForIdle();
    QCOMPARE(errors.count(), 0);
    const int all = int(window.compressReport().channels.size());
    QVERIFY2(all > 2, qPrintable(QString::number(all)));
    QCOMPARE(window.shownChannels(), 2);
    QVERIFY(window.reconstruction());
    QVERIFY(!window.isModified());
    QCOMPARE(window.project().stream.channels, 2);

    // −1 (the default) shows every channel.
    p.stream.channels = -1;
    ui::saveProject(p, path);
    ui::MainWindow full;
    full.setErrorDialogsEnabled(false);
    full.loadProject(path);
    full.waitForIdle();
    QCOMPARE(full.shownChannels(), all);
  }
};

QTEST_MAIN(ProjectChannelsTest)
#include "project_channels_test.moc"
