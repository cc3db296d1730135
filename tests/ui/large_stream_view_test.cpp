// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 12: a stream larger than the screen costs what the screen shows. The sample DEM mirrored
// 5 × 2 (2015 × 688, 1.4 M samples) is compressed, and opening its stream shows channel 1 from
// the stream's first bytes (the decoder is fed no further than that channel's end) on a lattice
// bounded by the viewport, not by the grid; every later channel refines the same lattice, no
// full-resolution grid or mesh is ever built, isolines come from the B-spline on the lattice,
// and --full-resolution (MainWindow::setFullResolution) still opens every sample.
#include "splinewave/app/report.hpp"
#include "splinewave/app/source.hpp"
#include "splinewave/app/terrain_meshing.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/stream/swv_format.hpp"
#include "splinewave/ui/computation.hpp"
#include "splinewave/ui/document.hpp"
#include "splinewave/ui/event_loop_monitor.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/stream_player.hpp"
#include "splinewave/ui/stream_view.hpp"
#include "splinewave/ui/surface_format.hpp"
#include "splinewave/ui/terrain_reconstruction.hpp"
#include "splinewave/ui/viewport.hpp"
#include "test_support.hpp"

#include <QProgressDialog>
#include <QtTest>

#include <fstream>

using namespace splinewave;

namespace {

/// The sample DEM mirrored \p nx × \p ny times (every other tile flipped: the terrain stays continuous).
grid::Grid mirrored(const grid::Grid& dem, std::size_t nx, std::size_t ny) {
  const std::size_t w = dem.dims[0], h = dem.dims[1];
  grid::Grid g = dem;
  g.dims = {w * nx, h * ny};
  g.values.assign(g.dims[0] * g.dims[1], 0.0);
  g.noData.clear();
  g.geo.reset();
  for (std::size_t j = 0; j < g.dims[1]; ++j)
    for (std::size_t i = 0; i < g.dims[0]; ++i) {
      const std::size_t ti = i / w, tj = j / h;
      const std::size_t si = ti % 2 ? w - 1 - i % w : i % w, sj = tj % 2 ? h - 1 - j % h : j % h;
      g.values[i + g.dims[0] * j] = dem.values[si + w * sj];
    }
  return g;
}

/// A shown main window with a 1,100 × 700 frame (the viewport smaller than the 10× DEM).
std::unique_ptr<ui::MainWindow> shownWindow(bool fullResolution = false) {
  auto window = std::make_unique<ui::MainWindow>();
  window->setErrorDialogsEnabled(false);
  window->setFullResolution(fullResolution);
  window->resize(1100, 700);
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get())) qFatal("the window was never exposed");
  return window;
}

} // namespace

class LargeStreamViewTest : public QObject {
  Q_OBJECT

public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("SplinewaveTests");
    QCoreApplication::setApplicationName("large_stream_view_test");
    const QString dem = ui::test::sampleDem();
    if (dem.isEmpty()) QSKIP("sample DEM not found");
    const grid::Grid big = mirrored(io::readGrid(dem.toStdString()), 5, 2);
    m_dims = big.dims;
    m_stream = compress::compressGrid(big, compress::CompressSettings{});
    m_tif = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("dem_10x.tif");
    io::writeGrid(big, m_tif.toStdString());
    m_path = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("dem_10x.swv");
    std::ofstream(m_path.toStdString(), std::ios::binary)
        .write(reinterpret_cast<const char*>(m_stream.data()), std::streamsize(m_stream.size()));
  }

  void channelOneIsDrawnFirstOnALatticeOfTheViewportsSize() {
    const auto owned = shownWindow();
    ui::MainWindow& window = *owned;
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    const ui::Viewport* viewport = window.viewport();
    const std::size_t screen =
        std::size_t(std::max(viewport->width(), viewport->height()) * viewport->devicePixelRatioF());
    const std::size_t bound = std::max(ui::kMinViewLatticeSide, screen);
    QVERIFY(bound < m_dims[0]); // the grid is larger than the screen

    QElapsedTimer clock;
    clock.start();
    QVERIFY(window.openFile(m_path));
    ui::test::recordMeasurement(QString("opening the 1.4 M-sample DEM stream: first picture (channel 1 on the lattice) in %1 ms")
                                    .arg(double(clock.nsecsElapsed()) / 1e6, 0, 'f', 1));
    // Before any event is processed: channel 1 is drawn, from the stream's first bytes only.
    const ui::Document& doc = *window.document();
    QVERIFY(doc.streamView().has_value());
    const ui::StreamView& view = *doc.streamView();
    stream::StreamDecoder probe;
    probe.feed(m_stream);
    QVERIFY(probe.complete());
    const stream::Section& first = probe.header().channels[0];
    QVERIFY(probe.header().channels.size() >= 3);
    QCOMPARE(view.firstBytes, std::size_t(first.offset + first.length));
    QCOMPARE(doc.results().channels, 1);
    QVERIFY(viewport->grid());
    const std::vector<std::size_t> lattice = viewport->grid()->dims;
    QCOMPARE(lattice, view.lattice.dims);
    QVERIFY(std::max(lattice[0], lattice[1]) <= bound);
    QVERIFY(lattice[0] < m_dims[0] && lattice[1] < m_dims[1]);
    // The lattice spans the grid's world box: same aspect ratio, last point on the last sample.
    QVERIFY(std::abs(double(lattice[0]) / double(lattice[1]) - double(m_dims[0]) / double(m_dims[1])) < 0.02);

    // Every later channel refines the same lattice, one shown after another.
    QSignalSpy shown(window.document(), &ui::Document::resultsChanged);
    clock.restart();
    window.waitForIdle();
    ui::test::recordMeasurement(QString("every later channel on the lattice: %1 ms").arg(double(clock.nsecsElapsed()) / 1e6, 0, 'f', 1));
    QCOMPARE(errors.count(), 0);
    QCOMPARE(doc.results().channels, int(probe.header().channels.size()));
    QVERIFY(shown.count() >= int(probe.header().channels.size()) - 1);
    QCOMPARE(view.decoder->bytesFed(), m_stream.size());
    // No original samples: no PSNR is claimed, none plotted.
    QVERIFY(std::isnan(doc.results().psnr));
    QVERIFY(window.statisticsPanel()->text().contains("no original samples"));
    QCOMPARE(window.statisticsPanel()->pointCount(), 0);
    QVERIFY(doc.results().reconstruction);
    QCOMPARE(doc.results().reconstruction->dims, lattice);
    QCOMPARE(doc.dataset()->dims, lattice); // no full-resolution grid
    QVERIFY(!doc.results().mesh);           // and no mesh built to draw
    QCOMPARE(viewport->grid()->dims, lattice);
    // The last channel on the lattice is the decoded B-spline at the lattice points.
    const wavelet::BSplineField field = probe.field(probe.channelsDecoded());
    const grid::Grid& shownGrid = *doc.results().reconstruction;
    double worst = 0;
    for (std::size_t j = 0; j < lattice[1]; j += 37)
      for (std::size_t i = 0; i < lattice[0]; i += 41) {
        const double x[2] = {double(i) * view.lattice.step[0], double(j) * view.lattice.step[1]};
        worst = std::max(worst, std::abs(shownGrid.values[i + lattice[0] * j] - field.value(x)));
      }
    QVERIFY2(worst < 1e-6, qPrintable(QString("lattice vs the B-spline: %1").arg(worst)));

    // Isolines are extracted from the B-spline on the lattice.
    ui::Project p = window.project();
    p.implicit.isovalues = {500.0};
    window.setProject(p);
    window.waitForIdle();
    QVERIFY(!doc.results().isolines.empty());
    QCOMPARE(doc.results().reconstruction->dims, lattice);
    QCOMPARE(errors.count(), 0);

    // Export ▸ Mesh meshes every sample on request, in the background; Cancel writes nothing.
    const QString cancelledPath = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("dem_10x_cancelled.obj");
    QFile::remove(cancelledPath);
    p.reconstruction.progressive = false; // one shot: greedy insertion, a second or so for 1.4 M samples
    window.setProject(p);
    window.waitForIdle();
    window.exportFullResolution(ui::Computation::FullExport::Mesh, cancelledPath);
    auto* dialog = window.findChild<QProgressDialog*>();
    QVERIFY(dialog);
    emit dialog->canceled(); // the Cancel button
    window.waitForIdle();
    QVERIFY(!QFile::exists(cancelledPath));
    const QString meshPath = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("dem_10x_full.obj");
    QFile::remove(meshPath);
    QSignalSpy exported(window.computation(), &ui::Computation::exportFinished);
    window.exportFullResolution(ui::Computation::FullExport::Mesh, meshPath);
    QVERIFY(exported.wait(120000));
    QCOMPARE(errors.count(), 0);
    QFile obj(meshPath);
    QVERIFY(obj.open(QIODevice::ReadOnly));
    std::size_t faces = 0, lines = 0;
    while (!obj.atEnd()) {
      const QByteArray line = obj.readLine();
      faces += line.startsWith("f ");
      lines += line.startsWith("l ");
    }
    // The mesh of every sample: what the application layer makes of the whole stream.
    const app::Source source = app::openSource(m_path.toStdString());
    app::Report report;
    const mesh::TriMesh reference = app::buildTerrainMesh(
        source, ui::meshSettingsOf(ui::terrainMeshing(window.project(), source.samples)), "", report);
    QCOMPARE(faces, std::size_t(reference.n_faces()));
    QVERIFY(faces > 1000);
    QVERIFY(lines > 0); // the isolines of τ = 500 on it

    // Stepping the player: channels arrive by the index; none is decoded on the GUI thread.
    QMetaObject::invokeMethod(window.streamPanel(), "resetRequested");
    QMetaObject::invokeMethod(window.streamPanel(), "stepRequested");
    QMetaObject::invokeMethod(window.streamPanel(), "stepRequested");
    window.waitForIdle();
    QCOMPARE(window.streamPlayer()->channelsDecoded(), std::size_t(2));
    QCOMPARE(window.streamPlayer()->decoder()->channelsDecoded(), std::size_t(0));
    QCOMPARE(doc.results().channels, 2);
    QCOMPARE(doc.results().reconstruction->dims, lattice);
    QCOMPARE(errors.count(), 0);

    // Showing fewer channels evaluates that count on the same lattice.
    window.showChannels(3);
    window.waitForIdle();
    QCOMPARE(doc.results().channels, 3);
    QCOMPARE(doc.results().reconstruction->dims, lattice);
  }

  void zoomingInEvaluatesAFinerPatchWhereTheCameraLooks() {
    const auto owned = shownWindow();
    ui::MainWindow& window = *owned;
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QVERIFY(window.openFile(m_path));
    window.waitForIdle();
    ui::Viewport* viewport = window.viewport();
    const ui::StreamView view = *window.document()->streamView();
    const int pixels = int(std::max(viewport->width(), viewport->height()) * viewport->devicePixelRatioF());
    const std::size_t bound = std::max(ui::kMinViewLatticeSide, std::size_t(pixels));
    // The whole terrain in view: its lattice is as fine as the screen, no patch.
    emit viewport->viewSettled();
    window.waitForIdle();
    QVERIFY(!viewport->detailPatch());

    // Looking straight down from a sixth of the distance: a finer patch of the B-spline there.
    QSignalSpy settled(viewport, &ui::Viewport::viewSettled);
    viewport->setStandardView(ui::StandardView::Top);
    viewport->camera().zoom(1.0 / 6);
    QVERIFY(settled.wait(5000));
    QElapsedTimer clock;
    clock.start();
    window.waitForIdle();
    const double patchMs = double(clock.nsecsElapsed()) / 1e6;
    const auto visible = viewport->visibleSampleWindow();
    QVERIFY(visible);
    QVERIFY((*visible)[2] - (*visible)[0] < double(view.lattice.dims[0]) / 3); // zoomed in
    const auto lattice = ui::detailLattice(view, *visible, pixels);
    QVERIFY(lattice);
    const std::shared_ptr<const grid::Grid> patch = viewport->detailPatch();
    QVERIFY(patch);
    QCOMPARE(patch->dims, lattice->dims);
    QVERIFY(std::max(patch->dims[0], patch->dims[1]) <= bound); // the screen's size, not the grid's
    ui::test::recordMeasurement(QString("zoomed in on %1 x %2 samples: a patch of %3 x %4 points in %5 ms after the camera settled")
                                    .arg(lattice->step[0] * double(patch->dims[0] - 1), 0, 'f', 0)
                                    .arg(lattice->step[1] * double(patch->dims[1] - 1), 0, 'f', 0)
                                    .arg(patch->dims[0]).arg(patch->dims[1]).arg(patchMs, 0, 'f', 1));
    for (std::size_t a = 0; a < 2; ++a) {
      QVERIFY(lattice->step[a] * ui::kDetailGain <= view.lattice.step[a]); // finer than the view
      QVERIFY(lattice->firstPosition(a) >= 0);
      QVERIFY(lattice->firstPosition(a) + lattice->step[a] * double(lattice->dims[a] - 1) <= double(m_dims[a] - 1) + 1e-9);
    }
    // It holds the B-spline of the channels shown at its points, in the grid's samples.
    stream::StreamDecoder probe;
    probe.feed(m_stream);
    const auto worstAgainst = [&](const grid::Grid& g, std::size_t channels) {
      const wavelet::BSplineField field = probe.field(channels);
      double worst = 0;
      for (std::size_t j = 0; j < g.dims[1]; j += 23)
        for (std::size_t i = 0; i < g.dims[0]; i += 29) {
          const double x[2] = {lattice->firstPosition(0) + double(i) * lattice->step[0],
                               lattice->firstPosition(1) + double(j) * lattice->step[1]};
          worst = std::max(worst, std::abs(g.values[i + g.dims[0] * j] - field.value(x)));
        }
      return worst;
    };
    const std::size_t all = probe.channelsDecoded();
    QCOMPARE(window.document()->results().channels, int(all));
    QVERIFY2(worstAgainst(*patch, all) < 1e-6, qPrintable(QString::number(worstAgainst(*patch, all))));
    const QImage zoomed = viewport->grabFramebuffer(); // drawn with the height field around it
    QVERIFY(!zoomed.isNull());
    zoomed.save(QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("zoomed_patch.png"));

    // Fewer channels shown: the patch follows them.
    window.showChannels(2);
    window.waitForIdle();
    QVERIFY(viewport->detailPatch() && viewport->detailPatch() != patch);
    QVERIFY(worstAgainst(*viewport->detailPatch(), 2) < 1e-6);

    // The whole terrain in view again: the patch goes.
    viewport->resetView();
    QVERIFY(settled.wait(5000));
    window.waitForIdle();
    QVERIFY(!viewport->detailPatch());
    QCOMPARE(errors.count(), 0);
  }

  void aStreamsConstraintPolylinesAreDrawnOverItsView() {
    grid::Grid big = mirrored(io::readGrid(ui::test::sampleDem().toStdString()), 5, 2);
    compress::CompressSettings settings;
    constraint::Polyline road;
    road.coords = {100, 50, 1500.5, 600, 1900, 100};
    road.values = {300, 310, 320};
    road.width = 4;
    settings.constraints = {road};
    std::vector<std::uint8_t> bytes = compress::compressGrid(big, settings);
    const QString path = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("dem_10x_road.swv");
    std::ofstream(path.toStdString(), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    const auto owned = shownWindow();
    ui::MainWindow& window = *owned;
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QVERIFY(window.openFile(path));
    const ui::Document& doc = *window.document();
    QVERIFY(doc.streamView());
    const std::vector<double> step = doc.streamView()->lattice.step;
    QCOMPARE(doc.streamConstraints().size(), std::size_t(1)); // read from the bytes, before any channel is decoded but the first
    const ui::ConstraintPath& drawn = doc.streamConstraints().front();
    QCOMPARE(drawn.points.size(), std::size_t(3));
    for (std::size_t v = 0; v < 3; ++v) // in the lattice's coordinates, where the terrain is drawn
      for (std::size_t a = 0; a < 2; ++a) QVERIFY(std::abs(drawn.points[v][a] - road.coords[2 * v + a] / step[a]) < 1e-9);
    QVERIFY(std::abs(drawn.width - 8 / (step[0] + step[1])) < 1e-9);
    QVERIFY(doc.constraints().empty()); // not the project's: nothing to recompress or save
    window.waitForIdle();
    QCOMPARE(errors.count(), 0);

    // A damaged constraints section is named; the terrain is still shown.
    stream::StreamHeader h;
    QVERIFY(stream::parseHeader(bytes, h).ok);
    bytes[std::size_t(h.constraints.offset + 1)] ^= 0x40;
    const QString damaged = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("dem_10x_road_damaged.swv");
    std::ofstream(damaged.toStdString(), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    QVERIFY(window.openFile(damaged));
    QVERIFY(window.document()->streamView());
    QVERIFY(window.document()->streamConstraints().empty());
    QVERIFY(errors.count() >= 1);
    const QString message = errors.first().first().toString();
    QVERIFY2(message.contains("Constraint polylines not shown") && message.contains(damaged) && message.contains("byte offset"),
             qPrintable(message));
    window.waitForIdle();
    window.computation()->cancelAll();
  }

  void aDamagedLaterChannelIsNamedAndTheGoodOnesStayShown() {
    stream::StreamDecoder probe;
    probe.feed(m_stream);
    const stream::Section& fourth = probe.header().channels[3];
    std::vector<std::uint8_t> bad = m_stream;
    bad[std::size_t(fourth.offset + fourth.length / 2)] ^= 0x5a;
    const QString path = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("dem_10x_damaged.swv");
    std::ofstream(path.toStdString(), std::ios::binary)
        .write(reinterpret_cast<const char*>(bad.data()), std::streamsize(bad.size()));
    const auto owned = shownWindow();
    ui::MainWindow& window = *owned;
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QVERIFY(window.openFile(path)); // channel 1 is intact
    window.waitForIdle();
    QCOMPARE(errors.count(), 1);
    const QString message = errors.front().front().toString();
    QVERIFY2(message.contains(path) && message.contains("byte offset"), qPrintable(message));
    QCOMPARE(window.document()->results().channels, 3); // the channels before the damage
  }

  void fullResolutionOpensEverySample() {
    const auto owned = shownWindow(true);
    ui::MainWindow& window = *owned;
    QVERIFY(window.openFile(m_path));
    QVERIFY(!window.document()->streamView());
    QCOMPARE(window.document()->dataset()->dims, m_dims);
    QVERIFY(window.openFile(m_tif)); // a grid file too: read whole, no preview
    QVERIFY(!window.document()->largeGrid());
    QCOMPARE(window.viewport()->grid()->dims, m_dims);
    window.computation()->cancelAll();
  }

  void aLargeGridFileIsPreviewedThenCompressedAndViewed() {
    const auto owned = shownWindow();
    ui::MainWindow& window = *owned;
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    QElapsedTimer clock;
    clock.start();
    QVERIFY(window.openFile(m_tif));
    ui::test::recordMeasurement(QString("opening the 1.4 M-sample DEM GeoTIFF: its preview drawn in %1 ms")
                                    .arg(double(clock.nsecsElapsed()) / 1e6, 0, 'f', 1));
    const ui::Document* document = window.document();
    QVERIFY(document->largeGrid());
    QCOMPARE(document->largeGrid()->fullDims, m_dims);
    const std::vector<std::size_t> lattice = document->largeGrid()->lattice.dims;
    const ui::Viewport* viewport = window.viewport();
    const std::size_t screen =
        std::size_t(std::max(viewport->width(), viewport->height()) * viewport->devicePixelRatioF());
    QVERIFY(std::max(lattice[0], lattice[1]) <= std::max(ui::kMinViewLatticeSide, screen));
    QCOMPARE(viewport->grid()->dims, lattice); // the preview, not the file's samples
    QVERIFY(!document->streamView());
    QVERIFY(window.computation()->compressing()); // the whole file is read and compressed in the background

    QSignalSpy compressed(&window, &ui::MainWindow::compressionFinished);
    QVERIFY(compressed.wait(240000));
    QCOMPARE(errors.count(), 0);
    QVERIFY(document->streamView()); // from now on it is its stream's view
    QVERIFY(document->largeGrid());
    QCOMPARE(document->streamView()->gridDims, m_dims);
    QCOMPARE(document->streamView()->lattice.dims, lattice);
    QCOMPARE(document->dataset()->dims, lattice);
    const auto stream = document->results().stream;
    QVERIFY(stream && !stream->empty());
    QCOMPARE(document->results().compressions, 1);
    window.waitForIdle(); // every channel refines the lattice
    QCOMPARE(document->results().channels, document->streamView()->channels);
    QCOMPARE(document->results().reconstruction->dims, lattice);
    // The stream is the file compressed with the project's settings: it decodes to the file's grid.
    const grid::Grid decoded = stream::decodeGrid(*stream, "large");
    QCOMPARE(decoded.dims, m_dims);
    const grid::Grid original = io::readGrid(m_tif.toStdString());
    double worst = 0;
    for (std::size_t i = 0; i < decoded.values.size(); ++i)
      worst = std::max(worst, std::fabs(decoded.values[i] - original.values[i]));
    const auto [lo, hi] = original.valueRange();
    QVERIFY2(worst < 0.05 * (hi - lo), qPrintable(QString("max error %1").arg(worst))); // a 45 dB target

    // A compression setting edited: the file is read and compressed again, the view kept.
    ui::Project p = document->project();
    p.compression.target = "keep";
    p.compression.targetValue = 0.02;
    window.setProject(p);
    QVERIFY(compressed.wait(240000));
    window.waitForIdle();
    QCOMPARE(document->results().compressions, 2);
    QVERIFY(document->results().stream != stream);
    QVERIFY(document->streamView());
    QCOMPARE(document->dataset()->dims, lattice);
    QCOMPARE(errors.count(), 0);
  }

  void geometryDrawnOnTheLatticeIsCompressedAndSavedInTheGridsSamples() {
    const auto owned = shownWindow();
    ui::MainWindow& window = *owned;
    ui::Project quick = window.document()->project();
    quick.compression.target = "keep"; // a fast compression: this test is about coordinates
    quick.compression.targetValue = 0.02;
    window.setProject(quick);
    QSignalSpy compressed(&window, &ui::MainWindow::compressionFinished);
    QVERIFY(window.openFile(m_tif));
    ui::Document* document = window.document();
    QVERIFY(document->largeGrid());
    const std::vector<double> step = document->largeGrid()->lattice.step;
    QVERIFY(step[0] > 1.5);
    // A polyline drawn on the preview, in its lattice's sample coordinates.
    ui::ConstraintPath path;
    path.points = {{100, 50}, {300, 200}, {600, 210}};
    path.width = 2;
    document->editGeometry("Draw Polyline", {path}, {});
    QVERIFY(compressed.wait(240000)); // the compression the edit asked for (or the first one, then the edit's)
    window.waitForIdle();
    QVERIFY(document->streamView());
    QCOMPARE(document->constraints().size(), std::size_t(1));
    QCOMPARE(document->constraints().front().points[1][0], 300.0); // still drawn on the lattice
    // The stream holds it in the file's samples.
    stream::StreamDecoder decoder;
    QVERIFY(decoder.feed(*document->results().stream));
    QCOMPARE(decoder.constraints().size(), std::size_t(1));
    const constraint::Polyline& line = decoder.constraints().front();
    QCOMPARE(line.coords.size(), std::size_t(6));
    for (std::size_t v = 0; v < 3; ++v)
      for (std::size_t a = 0; a < 2; ++a)
        QVERIFY(std::fabs(line.coords[2 * v + a] - path.points[v][a] * step[a]) < 1e-9);
    // Saved in the file's samples, drawn on the lattice again when the project is opened.
    const QString saved = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("large_grid_geometry.swproj");
    window.saveProjectAs(saved);
    const ui::Project onDisk = ui::loadProject(saved);
    QVERIFY(std::fabs(onDisk.constraints.front().points[2][0] - 600 * step[0]) < 1e-9);
    QVERIFY(std::fabs(onDisk.constraints.front().width - 2 * (step[0] + step[1]) / 2) < 1e-9);
    window.computation()->cancelAll();
    const auto other = shownWindow();
    other->setAutoCompress(false);
    other->loadProject(saved);
    QVERIFY(other->document()->largeGrid());
    const auto& back = other->document()->constraints().front().points;
    QVERIFY(std::fabs(back[2][0] - 600 * step[0] / other->document()->largeGrid()->lattice.step[0]) < 1e-9);
  }

  void aGridFileIsReadOffTheGuiThreadWhenOpenedInteractively() {
    const auto owned = shownWindow();
    ui::MainWindow& window = *owned;
    window.setBackgroundOpen(true);
    QSignalSpy opened(&window, &ui::MainWindow::fileOpened);
    ui::EventLoopMonitor monitor;
    monitor.start(5);
    QElapsedTimer clock;
    clock.start();
    QVERIFY(window.openFile(m_tif)); // returns at once: the read runs on a worker
    const double returnMs = double(clock.nsecsElapsed()) / 1e6;
    QVERIFY(window.opening());
    QVERIFY(!window.document()->dataset());
    QVERIFY(opened.wait(60000));
    const double shownMs = double(clock.nsecsElapsed()) / 1e6;
    QTest::qWait(100); // the first frame
    const double stall = monitor.maxGapMs();
    monitor.stop();
    QVERIFY(window.document()->largeGrid());
    QCOMPARE(window.viewport()->grid()->dims, window.document()->largeGrid()->lattice.dims);
    clock.restart();
    (void)window.viewport()->grabFramebuffer();
    const double frameMs = double(clock.nsecsElapsed()) / 1e6;
    ui::test::recordMeasurement(
        QString("opening the 1.4 M-sample DEM GeoTIFF interactively: openFile returned in %1 ms, preview shown after %2 ms, "
                "largest event-loop stall %3 ms (one frame of the preview: %4 ms, software renderer %5)")
            .arg(returnMs, 0, 'f', 1).arg(shownMs, 0, 'f', 1).arg(stall, 0, 'f', 1).arg(frameMs, 0, 'f', 1)
            .arg(window.viewport()->softwareRenderer() ? "yes" : "no"));
    // Again, with the renderer's first-frame costs (shaders, buffers) behind it.
    window.computation()->cancelAll();
    QVERIFY(window.openFile(m_tif));
    monitor.start(5);
    QVERIFY(opened.wait(60000));
    QTest::qWait(100);
    ui::test::recordMeasurement(QString("the same opened again: largest event-loop stall %1 ms").arg(monitor.maxGapMs(), 0, 'f', 1));
    monitor.stop();
    window.computation()->cancelAll();
  }

  void aMissingFileOpenedInteractivelyIsReportedWithItsName() {
    const auto owned = shownWindow();
    ui::MainWindow& window = *owned;
    window.setBackgroundOpen(true);
    QSignalSpy errors(&window, &ui::MainWindow::errorReported);
    const QString missing = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("not_there.tif");
    QVERIFY(!window.openFile(missing)); // not a file: reported at once
    QCOMPARE(errors.count(), 1);
    QVERIFY(errors.front().front().toString().contains("not_there.tif"));
    const QString corrupt = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("corrupt.tif");
    std::ofstream(corrupt.toStdString(), std::ios::binary) << "II*\0not a tiff";
    QVERIFY(window.openFile(corrupt));
    QTRY_COMPARE_WITH_TIMEOUT(errors.count(), 2, 30000);
    QVERIFY2(errors.back().front().toString().contains("corrupt.tif"), qPrintable(errors.back().front().toString()));
    QVERIFY(!window.document()->dataset());
  }

private:
  QString m_tif;
  std::vector<std::size_t> m_dims;
  std::vector<std::uint8_t> m_stream;
  QString m_path;
};

QTEST_MAIN(LargeStreamViewTest)
#include "large_stream_view_test.moc"
