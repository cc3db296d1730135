// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio reads a stream by URL (issue 11): `splinewave serve` runs in-process on
// 127.0.0.1 with the sample DEM's stream; openUrl shows it, refines it channel by channel as the
// bytes arrive, ends with every channel shown and the Stream panel naming the URL with the real
// bytes and rate; an ellipse placed on it gets the server's region-of-interest stream; a missing
// URL is an error naming it.
#include "splinewave/compress/compressor.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/net/swv_server.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "test_support.hpp"

#include <QLabel>
#include <QtTest>

#include <filesystem>
#include <fstream>

using namespace splinewave;

class NetworkStreamTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("SplinewaveTests");
    QCoreApplication::setApplicationName("network_stream_test");
  }

  void aUrlStreamRefinesToEveryChannelAndThePanelShowsTheRealBytes() {
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    const std::filesystem::path dir = std::filesystem::path(SPLINEWAVE_TEST_OUTPUT_DIR) / "network_stream";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    compress::CompressSettings s;
    s.target = compress::TargetKind::Bpp;
    s.targetValue = 2;
    s.quantBits = 0;
    const std::vector<std::uint8_t> bytes = compress::compressGrid(io::readGrid(dem.toStdString()), s);
    std::ofstream(dir / "dem.swv", std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    stream::StreamDecoder local;
    local.feed(bytes);
    const int channels = int(local.header().channels.size());

    net::ServeOptions o;
    o.dir = dir.string();
    o.port = 0;
    net::SwvServer server(o);
    server.start();
    const QString url = QString("http://127.0.0.1:%1/dem.swv").arg(server.port());

    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.resize(1000, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QSignalSpy opened(&window, &ui::MainWindow::fileOpened);
    QSignalSpy shown(&window, &ui::MainWindow::reconstructionShown);
    window.openFile(url); // what `splinewave-studio URL` does
    QTRY_VERIFY_WITH_TIMEOUT(!shown.isEmpty() && shown.last().at(0).toInt() == channels, 30000);
    window.waitForIdle();
    QCOMPARE(errors.count(), 0);
    QCOMPARE(opened.count(), 1);
    QCOMPARE(opened.first().at(0).toString(), url);
    // Shown channel counts never go back.
    for (int i = 1; i < shown.count(); ++i) QVERIFY(shown.at(i).at(0).toInt() >= shown.at(i - 1).at(0).toInt());
    QVERIFY(window.compressedStream());
    QCOMPARE(window.compressedStream()->size(), bytes.size());
    QVERIFY(*window.compressedStream() == bytes); // the bytes that arrived are the file's
    QString panelText;
    for (QLabel* l : window.streamPanel()->findChildren<QLabel*>()) panelText += l->text();
    QVERIFY2(panelText.contains(url) && panelText.contains("kB/s") && panelText.contains(QString::number(bytes.size())),
             qPrintable(panelText));

    // Placing an ellipse asks the server for the region's stream (GET /roi/dem.swv?…, 303) and
    // plays that one.
    ui::Project p = window.project();
    p.compression.localOracle = true;
    ui::EllipseRegion e;
    e.center = {200, 170};
    e.semiAxes = {40, 25};
    p.regions = {e};
    window.setProject(p);
    QTRY_VERIFY_WITH_TIMEOUT(opened.count() == 2, 30000);
    const QString roiUrl = opened.last().at(0).toString();
    QVERIFY2(roiUrl.startsWith(QString("http://127.0.0.1:%1/roi/dem.swv?cx=200&cy=170&rx=40&ry=25").arg(server.port())),
             qPrintable(roiUrl));
    QTRY_VERIFY_WITH_TIMEOUT(window.compressedStream() && window.compressedStream()->size() > 1000 &&
                                 *window.compressedStream() != bytes && !shown.isEmpty(),
                             30000);
    window.waitForIdle();
    QCOMPARE(server.roiService().compressions(), std::size_t(1));
    QCOMPARE(errors.count(), 0);

    window.openFile(QString("http://127.0.0.1:%1/missing.swv").arg(server.port()));
    QTRY_VERIFY_WITH_TIMEOUT(errors.count() >= 1, 20000);
    QCOMPARE(errors.count(), 1);
    QVERIFY2(errors.first().at(0).toString().contains("missing.swv: HTTP 404"), qPrintable(errors.first().at(0).toString()));
  }
};

QTEST_MAIN(NetworkStreamTest)
#include "network_stream_test.moc"
