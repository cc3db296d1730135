// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio over a slow link: a real nginx on 127.0.0.1 (the CTest fixture of tests/net) serves a
// 384 KB stream at limit_rate 256k; the studio opened on its URL shows the channels in order as
// they really arrive, the Statistics chart gets one point per channel, and the event loop keeps
// beating meanwhile (its largest stall is recorded with the measurements, not asserted).
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/event_loop_monitor.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "test_support.hpp"

#include <QFile>
#include <QSignalSpy>
#include <QTest>

#include <span>

using namespace splinewave;

class NetworkSlowLinkTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void channelsArriveInOrderOverASlowLinkAndTheStudioKeepsBeating() {
    QFile portFile(QString(SPLINEWAVE_NET_WORK) + "/server/port");
    QVERIFY2(portFile.open(QIODevice::ReadOnly), "the nginx fixture (tests/net) did not start");
    const int port = QString(portFile.readAll()).trimmed().toInt();
    QVERIFY(port > 0);
    const QString url = QString("http://127.0.0.1:%1/slow/synth.swv").arg(port);
    QFile file(QString(SPLINEWAVE_NET_WORK) + "/data/synth.swv");
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    stream::StreamDecoder local;
    local.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.constData()), std::size_t(bytes.size())));
    const int channels = int(local.header().channels.size());
    QVERIFY(channels >= 7);

    ui::MainWindow window;
    window.setErrorDialogsEnabled(false);
    window.resize(1000, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QSignalSpy shown(&window, &ui::MainWindow::reconstructionShown);
    ui::EventLoopMonitor monitor;
    monitor.start(5);
    window.openFile(url);
    // 384 KB at 256 kB/s: about 1.5 s on the wire; the channels' reconstructions follow.
    QTRY_VERIFY_WITH_TIMEOUT(!shown.isEmpty() && shown.last().at(0).toInt() == channels &&
                                 window.statisticsPanel()->pointCount() == channels,
                             60000);
    window.waitForIdle();
    monitor.stop();
    QCOMPARE(errors.count(), 0);
    QVERIFY(shown.count() >= 2); // more than one picture: the stream refined as it arrived
    for (int i = 1; i < shown.count(); ++i) QVERIFY(shown.at(i).at(0).toInt() >= shown.at(i - 1).at(0).toInt());
    QCOMPARE(window.statisticsPanel()->pointCount(), channels); // one point per channel
    QVERIFY(window.compressedStream() && window.compressedStream()->size() == std::size_t(bytes.size()));
    ui::test::recordMeasurement(QString("studio over nginx limit_rate 256k (384 KB stream, %1 channels): largest "
                                        "event-loop stall %2 ms over %3 heartbeats, %4 pictures")
                                    .arg(channels)
                                    .arg(monitor.maxGapMs(), 0, 'f', 0)
                                    .arg(monitor.beats())
                                    .arg(shown.count()));
  }
};

QTEST_MAIN(NetworkSlowLinkTest)
#include "network_slow_link_test.moc"
