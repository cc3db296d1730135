// SPDX-License-Identifier: AGPL-3.0-or-later
// Parametric surfaces (the goblet, paper §4.3, Fig. 17) compressed as three coordinate streams
// and played channel by channel like terrain: each channel's surface is meshed by the core's
// parametric point insertion, PSNR rises and the adaptive mesh gains triangles.
#include "splinewave/app/source.hpp"
#include "splinewave/error.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/parametric_stream.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/stream_player.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/viewport.hpp"
#include "splinewave/io/grid_io.hpp"
#include "test_support.hpp"

#include "splinewave/app/source.hpp"

#include <QtTest>

using namespace splinewave;

namespace {

QString goblet() {
  const QString dem = ui::test::sampleDem();
  if (dem.isEmpty()) return {};
  const QString path = QFileInfo(dem).dir().filePath("../parametric/goblet.json");
  return QFileInfo::exists(path) ? path : QString();
}

} // namespace

class ParametricStreamTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void coordinateStreamsDecodeChannelByChannel() {
    const QString path = goblet();
    if (path.isEmpty()) QSKIP("goblet not found");
    const grid::Grid g = io::readGrid(path.toStdString());
    QVERIFY(ui::isParametricSurface(g));
    const ui::ParametricStreams s = ui::compressSurface(g, {});
    QVERIFY2(s.channels >= 3, qPrintable(QString::number(s.channels))); // the 3-D grid as one volume: 1
    QCOMPARE(s.totalBytes(), s.coordinates[0]->size() + s.coordinates[1]->size() + s.coordinates[2]->size());
    std::uint64_t previous = 0;
    for (int c = 1; c <= s.channels; ++c) {
      const ui::DecodedSurface d = ui::decodeSurface(s, c);
      QCOMPARE(d.surface.dims, g.dims);
      QCOMPARE(d.surface.components, g.components);
      QVERIFY(d.bytes > previous);
      previous = d.bytes;
    }
    QCOMPARE(previous, s.totalBytes());
    QVERIFY(compress::compareGrids(g, ui::decodeSurface(s, s.channels).surface).psnrDb > 60);
    QVERIFY_THROWS_EXCEPTION(InvalidArgument, ui::compressSurface(grid::Grid::filled({8, 8}), {}));
  }

  void gobletPlaysChannelByChannel() {
    const QString path = goblet();
    if (path.isEmpty()) QSKIP("goblet not found");
    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    ui::Project p = window.project();
    p.compression.target = "all"; // every coefficient kept: each channel adds detail
    p.reconstruction.epsilon0 = 0.002;
    window.setProject(p);
    QVERIFY(window.openFile(path));
    window.waitForIdle();
    QVERIFY(window.parametricStreams());
    const int channels = window.parametricStreams()->channels;
    QCOMPARE(window.shownChannels(), channels);
    ui::StreamPlayer* player = window.streamPlayer();
    QMetaObject::invokeMethod(window.streamPanel(), "resetRequested");
    std::vector<std::size_t> triangles;
    QStringList counts;
    for (int c = 1; c <= channels; ++c) {
      QMetaObject::invokeMethod(window.streamPanel(), "stepRequested");
      window.waitForIdle();
      QCOMPARE(window.shownChannels(), c);
      QCOMPARE(window.viewport()->displayMode(), ui::Viewport::DisplayMode::Mesh);
      QVERIFY(window.reconstructionMesh());
      QCOMPARE(window.reconstruction()->dims, window.dataset()->dims);
      triangles.push_back(window.viewport()->triangleCount());
      counts << QString::number(triangles.back());
      if (c == 1) ui::test::writeTestImage(ui::renderScreenshot(window, QSize(400, 400)), "goblet_channel_1");
    }
    QVERIFY(player->atEnd());
    ui::test::writeTestImage(ui::renderScreenshot(window, QSize(400, 400)), "goblet_all_channels");
    const QList<QPointF> psnr = window.statisticsPanel()->psnrPoints();
    QCOMPARE(psnr.size(), channels);
    QStringList db;
    for (const QPointF& p : psnr) db << QString::number(p.y(), 'f', 1);
    qInfo("goblet: triangles per channel %s; PSNR %s dB; bytes %llu", qPrintable(counts.join(", ")),
          qPrintable(db.join(", ")), static_cast<unsigned long long>(window.parametricStreams()->totalBytes()));
    QVERIFY2(psnr.back().y() > psnr.front().y() + 10, qPrintable(db.join(", ")));
    QVERIFY2(psnr.back().x() > psnr.front().x(), "bytes received grow");
    QCOMPARE(quint64(psnr.back().x()), quint64(window.parametricStreams()->totalBytes()));
    QVERIFY2(triangles.back() > triangles.front(), qPrintable(counts.join(", ")));
    QCOMPARE(errors.count(), 0);
    // The three streams export as one component bundle (as `splinewave compress` writes it),
    // which reads back as the surface of all channels.
    const QString swv = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("goblet.swv");
    QFile::remove(swv);
    window.exportStream(swv);
    const app::Source back = app::openSource(swv.toStdString());
    QCOMPARE(back.kind, app::DatasetKind::ParametricSurface);
    QCOMPARE(int(back.stepsAvailable), window.parametricStreams()->channels);
    QCOMPARE(back.samples.values, window.reconstruction()->values);
  }
};

QTEST_MAIN(ParametricStreamTest)
#include "parametric_stream_test.moc"
