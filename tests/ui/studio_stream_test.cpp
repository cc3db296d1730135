// SPDX-License-Identifier: AGPL-3.0-or-later
// The sample DEM end to end in the window: compression runs in the background (the event loop
// keeps beating; the largest stall is measured and printed), the stream plays into the core's
// decoder channel by channel and every channel adds a chart point with a higher PSNR, stepping
// and resetting work, and the stream and the decompressed grid export.
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/event_loop_monitor.hpp"
#include "splinewave/ui/lattice_terrain.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/stream_player.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "splinewave/io/grid_io.hpp"
#include "test_support.hpp"

#include <QtTest>

using namespace splinewave;

class StudioStreamTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("SplinewaveTests");
    QCoreApplication::setApplicationName("studio_stream_test");
  }

  void playingTheDemRaisesPsnrWithEachChannel() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);

    ui::Project settings = window.project();
    settings.reconstruction.epsilon0 = 0.002; // fine enough that every step refines
    // Keep 5 % (the studio's former default): every non-empty channel must raise the PSNR. (At
    // the default target PSNR 45 dB the last channel of this DEM lowers it: 45.06 → 45.00 dB.)
    settings.compression.target = "keep";
    settings.compression.targetValue = 0.05;
    window.setProject(settings);
    ui::EventLoopMonitor monitor;
    QElapsedTimer clock;
    clock.start();
    window.loadFile(dem); // reading is on the GUI thread; compression is not
    const double loadMs = double(clock.nsecsElapsed()) / 1e6;
    monitor.start(5);
    QSignalSpy compressed(&window, &ui::MainWindow::compressionFinished);
    QVERIFY(compressed.wait(60000));
    QTest::qWait(50); // let the first frame of the result paint
    ui::test::recordMeasurement(QString("DEM compression in the background: largest event-loop stall %1 ms over %2 heartbeats "
                   "(reading the file on the GUI thread: %3 ms)")
               .arg(monitor.maxGapMs(), 0, 'f', 1).arg(monitor.beats()).arg(loadMs, 0, 'f', 1));
    clock.restart();
    const QImage frame = window.viewport()->grabFramebuffer();
    ui::test::recordMeasurement(QString("one frame of the DEM (%1 triangles) at %2×%3: %4 ms")
               .arg(window.viewport()->triangleCount()).arg(frame.width()).arg(frame.height())
               .arg(double(clock.nsecsElapsed()) / 1e6, 0, 'f', 1));
    QCOMPARE(errors.count(), 0);
    QVERIFY(window.compressedStream() && !window.compressedStream()->empty());
    QVERIFY(monitor.beats() > 5); // the loop kept running while the core compressed

    ui::StreamPlayer* player = window.streamPlayer();
    QCOMPARE(player->totalBytes(), quint64(window.compressedStream()->size()));
    QCOMPARE(player->bytesReceived(), quint64(0));
    // Play at a bandwidth that takes about 60 ticks of 5 ms.
    player->setTickInterval(5);
    player->setBandwidth(double(player->totalBytes()) / 1000.0 / 0.3);
    QSignalSpy shown(&window, &ui::MainWindow::reconstructionShown);
    monitor.start(5);
    QMetaObject::invokeMethod(window.streamPanel(), "playRequested");
    QTRY_VERIFY_WITH_TIMEOUT(player->atEnd(), 60000);
    window.waitForIdle();
    ui::test::recordMeasurement(QString("DEM stream playback (%1 channels, reconstruction per channel in the background): "
                   "largest event-loop stall %2 ms")
               .arg(player->channelCount()).arg(monitor.maxGapMs(), 0, 'f', 1));
    monitor.stop();

    const int channels = int(player->channelCount());
    QVERIFY(channels >= 4);
    QCOMPARE(int(player->channelsDecoded()), channels);
    QCOMPARE(window.shownChannels(), channels);
    QCOMPARE(window.viewport()->grid(), window.reconstruction()); // the view shows the last channel
    const QList<QPointF> psnr = window.statisticsPanel()->psnrPoints();
    QCOMPARE(psnr.size(), channels); // one chart point per channel
    const auto& report = window.compressReport();
    QCOMPARE(int(report.channels.size()), channels);
    for (int i = 1; i < psnr.size(); ++i) {
      QVERIFY2(psnr[i].x() > psnr[i - 1].x(), "bytes received must grow");
      // A channel whose coefficients were all rejected adds nothing; every other one raises it.
      if (report.channels[std::size_t(i)].nonzero == 0) {
        QVERIFY(std::abs(psnr[i].y() - psnr[i - 1].y()) < 1e-9);
        continue;
      }
      QVERIFY2(psnr[i].y() > psnr[i - 1].y(),
               qPrintable(QString("PSNR %1 → %2 dB at channel %3").arg(psnr[i - 1].y()).arg(psnr[i].y()).arg(i + 1)));
    }
    // The last point is the full decode: its PSNR is the compressor's own report.
    QVERIFY2(std::abs(psnr.back().y() - window.compressReport().psnrDb) < 1e-6,
             qPrintable(QString("%1 vs %2").arg(psnr.back().y()).arg(window.compressReport().psnrDb)));
    QVERIFY(psnr.back().y() > psnr.front().y() + 10);
    // The adaptive mesh (the core's progressive refiner) gains triangles with every channel.
    const QList<QPointF> triangles = window.statisticsPanel()->trianglePoints();
    QCOMPARE(triangles.size(), channels);
    QStringList counts;
    for (const QPointF& p : triangles) counts << QString::number(p.y());
    ui::test::recordMeasurement("DEM triangles per channel: " + counts.join(", "));
    for (int i = 1; i < triangles.size(); ++i)
      QVERIFY2(triangles[i].y() > triangles[i - 1].y(), qPrintable(counts.join(", ")));
    // Shown from the last step's lattice triangles: its OpenMesh mesh not built until asked for.
    const auto terrain = window.document()->results().terrain;
    QVERIFY(terrain && !terrain->meshBuilt());
    QCOMPARE(window.viewport()->terrain(), terrain);
    QCOMPARE(window.viewport()->displayMode(), ui::Viewport::DisplayMode::Mesh);
    QCOMPARE(double(window.viewport()->triangleCount()), triangles.back().y());
    QCOMPARE(window.viewport()->triangleCount(), terrain->faceCount());
    QVERIFY(!terrain->meshBuilt());
    QVERIFY(window.reconstructionMesh()); // built now, once
    QVERIFY(terrain->meshBuilt());
    QCOMPARE(window.reconstructionMesh()->n_faces(), terrain->faceCount());
    QCOMPARE(window.reconstructionMesh(), window.viewport()->mesh());
    QCOMPARE(errors.count(), 0);
    ui::test::writeTestImage(window.grab().toImage(), "studio_stream_dem");
  }

  void stepAndResetFollowTheChannels() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.loadFile(dem);
    window.waitForIdle();
    ui::StreamPlayer* player = window.streamPlayer();
    for (int c = 1; c <= 3; ++c) {
      QMetaObject::invokeMethod(window.streamPanel(), "stepRequested");
      QCOMPARE(int(player->channelsDecoded()), c);
      QVERIFY(!player->playing());
      window.waitForIdle();
      QCOMPARE(window.shownChannels(), c);
      QCOMPARE(window.statisticsPanel()->pointCount(), c);
    }
    const quint64 threeChannels = player->bytesReceived();
    const auto& section = player->decoder()->header().channels[2];
    QCOMPARE(threeChannels, section.offset + section.length); // exactly to the channel's end
    QMetaObject::invokeMethod(window.streamPanel(), "resetRequested");
    QCOMPARE(player->bytesReceived(), quint64(0));
    QCOMPARE(window.statisticsPanel()->pointCount(), 0);
  }

  void exportsTheStreamAndTheDecompressedGrid() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.loadFile(dem);
    window.waitForIdle();
    const QString swv = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("exported.swv");
    const QString tif = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("exported.tif");
    window.exportStream(swv);
    window.exportReconstruction(tif);
    QFile in(swv);
    QVERIFY(in.open(QIODevice::ReadOnly));
    const QByteArray bytes = in.readAll();
    QCOMPARE(qsizetype(window.compressedStream()->size()), bytes.size());
    const grid::Grid back = io::readGrid(tif.toStdString());
    QCOMPARE(back.dims, window.dataset()->dims);
    // The adaptive mesh and the isolines, through the core's OBJ / VTU writers.
    ui::Project p = window.project();
    p.implicit.isovalues = {500, 700};
    window.setProject(p);
    window.waitForIdle();
    QVERIFY(!window.isolines().empty());
    const QString obj = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("exported_mesh.obj");
    const QString vtu = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("exported_mesh.vtu");
    const QString iso = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("exported_isolines.obj");
    window.exportMesh(obj);
    window.exportMesh(vtu);
    window.exportIsolines(iso);
    auto countLines = [](const QString& path, const QByteArray& prefix) {
      QFile f(path);
      int n = 0;
      if (f.open(QIODevice::ReadOnly))
        while (!f.atEnd()) n += f.readLine().startsWith(prefix) ? 1 : 0;
      return n;
    };
    QCOMPARE(countLines(obj, "f "), int(window.reconstructionMesh()->n_faces()));
    QCOMPARE(countLines(iso, "f "), 0);
    QVERIFY(countLines(iso, "l ") >= int(window.isolines().size()));
    QVERIFY(QFileInfo(vtu).size() > 1000);
    // Interior colouring (f > τ = 500, Fig. 16a): the terrain above 500 m turns warm red.
    auto warmPixels = [&window] { return ui::test::warmPixels(ui::renderScreenshot(window, QSize(480, 360))); };
    const int warmBefore = warmPixels();
    p.implicit.showInterior = true;
    window.setProject(p);
    window.waitForIdle();
    ui::test::writeTestImage(window.viewport()->grabFramebuffer(), "studio_interior");
    const int warmAfter = warmPixels();
    qInfo("warm pixels without / with interior colouring: %d / %d", warmBefore, warmAfter);
    QVERIFY2(warmAfter > warmBefore + 1000, qPrintable(QString("%1 → %2").arg(warmBefore).arg(warmAfter)));
    // The exported .swv opens as a dataset of its own and plays.
    ui::MainWindow other;
    other.setErrorDialogsEnabled(false);
    QVERIFY(other.openFile(swv));
    QVERIFY(other.compressedStream());
    QCOMPARE(other.streamPlayer()->totalBytes(), quint64(bytes.size()));
  }
};

QTEST_MAIN(StudioStreamTest)
#include "studio_stream_test.moc"
