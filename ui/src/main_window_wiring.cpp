// SPDX-License-Identifier: AGPL-3.0-or-later
// The main window's wiring: the document, the viewport, the panels, the stream player and the
// Computation (computation.hpp, which runs every background job and writes the derived results)
// to the status bar, the Statistics panel and each other. Nothing here computes.
#include "splinewave/ui/computation.hpp"
#include "splinewave/ui/document.hpp"
#include "splinewave/ui/draw_target.hpp"
#include "splinewave/ui/latest_job.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/stream_player.hpp"
#include "splinewave/ui/stream_view.hpp"
#include "splinewave/ui/viewport.hpp"

#include <cmath>

#include <QLabel>
#include <QStatusBar>
#include <QTimer>

namespace splinewave::ui {

void MainWindow::connectDocument() {
  Document* d = m_document;
  connect(d, &Document::modifiedChanged, this, &MainWindow::updateTitle);
  // The viewport shows the document itself (Viewport::setDocument); the computation reacts to
  // its changes itself (recompress, reconstruct again).
  connect(d, &Document::geometryChanged, this, [this] { markModified(); });
  connect(d, &Document::settingsChanged, this,
          [this] { m_player->setBandwidth(m_document->project().stream.bandwidthKBps); });
}

void MainWindow::connectComputation() {
  Computation* c = m_computation;
  c->setCompressionHandler([this] { return requestServerRoi(); }); // a remote stream: the server compresses
  c->setPlayingProvider([this] { return m_player->playing(); });
  connect(c, &Computation::busyChanged, m_compressionPanel, &CompressionPanel::setBusy);
  connect(c, &Computation::compressionStarted, this, [this](const QString& what) { statusBar()->showMessage(what); });
  connect(c, &Computation::streamReplaced, this, [this](const compress::CompressReport& report, double ms) {
    m_player->pause();
    m_player->setStream(compressedStream());
    m_player->setBandwidth(m_document->project().stream.bandwidthKBps);
    m_statisticsPanel->setReport(report, ms);
    m_statisticsPanel->clearPlot();
  });
  connect(c, &Computation::largeGridCompressed, this, [this](std::shared_ptr<const LargeGridCompression> r) {
    // The stream's view replaces the preview (large_grid.hpp): drawn and refined as a large .swv.
    const std::optional<LargeGridSource> large = m_document->largeGrid();
    setDataset(r->first, m_document->datasetName(), r->stream, r->view, large);
    DerivedResults d = m_document->results();
    d.report = r->report;
    ++d.compressions;
    m_document->setResults(std::move(d));
    m_statisticsPanel->setReport(r->report, r->ms);
  });
  connect(c, &Computation::resultShown, this, [this](bool newPoint, quint64 bytes) {
    const DerivedResults& r = m_document->results();
    m_statisticsPanel->setMethodTriangles(r.methodTriangles);
    m_statisticsPanel->setReconstruction(r.channels, r.psnr, m_viewport->triangleCount());
    // A viewed stream has no original to measure a PSNR against: no point to plot.
    if (newPoint && !std::isnan(r.psnr)) m_statisticsPanel->addPoint(bytes, r.psnr, m_viewport->triangleCount());
    updateStatus();
  });
  connect(c, &Computation::compressionFinished, this,
          [this](const QString& what, const compress::CompressReport& report, double ms) {
            statusBar()->showMessage(tr("%1: %2 bytes, PSNR %3 dB (%4 ms)")
                                         .arg(what)
                                         .arg(report.compressedBytes)
                                         .arg(report.psnrDb, 0, 'f', 2)
                                         .arg(ms, 0, 'f', 0),
                                     8000);
            emit compressionFinished();
          });
  // A background failure is shown in the status bar and signalled, never as a modal dialog
  // popping up while the user edits.
  connect(c, &Computation::compressionFailed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Compression failed: %1").arg(message), 15000);
    emit errorReported(tr("Compression failed: %1").arg(message));
  });
  connect(c, &Computation::reconstructionFailed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Reconstruction failed: %1").arg(message), 15000);
    emit errorReported(tr("Reconstruction failed: %1").arg(message));
  });
  connect(c, &Computation::reconstructionShown, this, &MainWindow::reconstructionShown);
  connect(c, &Computation::progressionRestarted, m_statisticsPanel, &StatisticsPanel::clearPlot);
}

void MainWindow::refreshDetail() {
  const auto& view = m_document->streamView();
  const auto window = view ? m_viewport->visibleSampleWindow() : std::nullopt;
  const auto lattice = window ? detailLattice(*view, *window, viewportPixels()) : std::nullopt;
  if (!lattice) {
    m_detailAsked.reset();
    m_viewport->setDetailPatch(nullptr, {});
    return;
  }
  const int channels = m_document->results().channels;
  if (m_detailAsked && m_detailAsked->first == *lattice && m_detailAsked->second == channels) return; // asked already
  m_detailAsked = std::pair{*lattice, channels};
  m_computation->requestDetail(*lattice);
}

void MainWindow::connectViewport() {
  Viewport* v = m_viewport;
  // Zoomed in on a display mesh coarser than the budget: prepare a finer one in the background.
  connect(v, &Viewport::displayDetailWanted, this, [this] {
    if (compressedStream() && !m_player->playing() && shownChannels() > 0) showChannels(shownChannels());
  });
  // A viewed stream zoomed in: a finer patch of the B-spline where the camera looks, evaluated
  // when the camera settles and again for every channel that arrives.
  connect(v, &Viewport::viewSettled, this, &MainWindow::refreshDetail);
  connect(this, &MainWindow::reconstructionShown, this, [this] {
    if (m_detailAsked) refreshDetail();
  });
  connect(m_computation, &Computation::detailEvaluated, this,
          [this](std::shared_ptr<const grid::Grid> patch, const app::ViewLattice& lattice) {
            const auto& view = m_document->streamView();
            if (!view || !m_detailAsked || !(m_detailAsked->first == lattice)) return; // superseded
            std::array<double, 2> first{};
            for (std::size_t a = 0, k = 0; a < lattice.dims.size() && k < 2; ++a)
              if (view->gridDims[a] > 1) first[k++] = view->lattice.latticePosition(a, lattice.firstPosition(a));
            m_viewport->setDetailPatch(std::move(patch), first);
          });
  // The document holds the camera pose the project saves.
  connect(v, &Viewport::cameraMoved, m_document, [this] { m_document->setCamera(m_viewport->cameraState()); });
  connect(v, &Viewport::probed, this, [this](bool valid, double x, double y, double value) {
    if (!valid) {
      m_probe->setText({});
      return;
    }
    m_probe->setText(tr("x %1  y %2  value %3").arg(x, 0, 'f', 2).arg(y, 0, 'f', 2).arg(value, 0, 'g', 6));
  });
  // The tools push their undo commands on the document themselves; the panel's width and
  // falloff apply to new shapes and to the one selected.
  connect(m_compressionPanel, &CompressionPanel::constraintWidthChanged, this, [this](double width) {
    m_viewport->setNewConstraintWidth(width);
    const int i = m_viewport->selectedConstraint();
    auto c = m_document->constraints();
    if (i < 0 || i >= int(c.size()) || c[std::size_t(i)].width == width) return;
    c[std::size_t(i)].width = width;
    m_document->editGeometry(tr("Change Polyline Width"), std::move(c), m_document->regions());
  });
  connect(m_compressionPanel, &CompressionPanel::regionFalloffChanged, this, [this](double falloff) {
    m_viewport->setNewRegionFalloff(falloff);
    const int i = m_viewport->selectedRegion();
    auto r = m_document->regions();
    if (i < 0 || i >= int(r.size()) || r[std::size_t(i)].falloff == falloff) return;
    r[std::size_t(i)].falloff = falloff;
    m_document->editGeometry(tr("Change Ellipse Falloff"), m_document->constraints(), std::move(r));
  });
}

void MainWindow::panelEdited() {
  Project p = m_document->project();
  for (SettingsPanel* panel : std::initializer_list<SettingsPanel*>{
           m_compressionPanel, m_reconstructionPanel, m_implicitPanel, m_slicePanel, m_streamPanel})
    panel->store(p);
  m_document->setSettings(p.compression, p.reconstruction, p.implicit, p.stream); // the computation follows
  m_document->setView(p.view);
  markModified();
}

DrawTarget MainWindow::drawTarget() const {
  return DrawTarget{m_viewport->frameFor(*dataset()), m_viewport->valueRange(), m_viewport->displayDetail()};
}

void MainWindow::requestCompression() { m_computation->requestCompression(); }

void MainWindow::cancelCompression() {
  m_computation->cancelCompression();
  statusBar()->showMessage(tr("Compression cancelled (its result will be discarded)"), 5000);
}

bool MainWindow::isBusy() const { return m_computation->isBusy(); }

void MainWindow::waitForIdle() {
  m_openJob->waitForIdle(); // a file being read is shown first; its compression follows
  m_computation->waitForIdle();
}

void MainWindow::showChannels(int channels) { m_computation->showChannels(channels); }

double MainWindow::lastClipMs() const { return m_computation->lastClipMs(); }

void MainWindow::setAutoCompress(bool on) { m_computation->setAutoCompress(on); }
void MainWindow::setOpenChannels(int channels) { m_computation->setOpenChannels(channels); }

void MainWindow::connectPlayer() {
  // Play, step and reset from the start: a new progression (fresh progressive mesh, plot).
  auto restart = [this] {
    m_computation->restartProgression();
    m_statisticsPanel->clearPlot();
  };
  connect(m_streamPanel, &StreamPanel::playRequested, this, [this, restart] {
    if (m_player->atEnd() || m_player->bytesReceived() == 0) {
      m_player->reset();
      restart();
    }
    m_player->play();
  });
  connect(m_streamPanel, &StreamPanel::pauseRequested, m_player, &StreamPlayer::pause);
  connect(m_streamPanel, &StreamPanel::stepRequested, this, [this, restart] {
    if (m_player->bytesReceived() == 0) restart();
    m_player->stepChannel();
  });
  connect(m_streamPanel, &StreamPanel::resetRequested, this, [this, restart] {
    m_player->reset();
    restart();
  });
  auto progress = [this] {
    m_streamPanel->setProgress(m_player->bytesReceived(), m_player->totalBytes(), int(m_player->channelsDecoded()),
                               int(m_player->channelCount()), m_player->playing());
  };
  // Bytes arrive every tick (40 ms; 5 ms in the tests): the panel shows them at most every
  // 50 ms, since each repaint of the window costs a composition of the whole window (the GL
  // viewport's texture and the widgets) that is not free on a software renderer.
  auto* progressDelay = new QTimer(this);
  progressDelay->setSingleShot(true);
  progressDelay->setInterval(50);
  connect(progressDelay, &QTimer::timeout, this, progress);
  connect(m_player, &StreamPlayer::progressed, this, [progressDelay] {
    if (!progressDelay->isActive()) progressDelay->start();
  });
  connect(m_player, &StreamPlayer::playingChanged, this, [progressDelay, progress] {
    progressDelay->stop();
    progress();
  });
  connect(m_player, &StreamPlayer::channelDecoded, m_computation, &Computation::channelArrived);
  connect(m_player, &StreamPlayer::failed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Stream: %1").arg(message), 15000);
    emit errorReported(tr("Stream: %1").arg(message));
  });
}

} // namespace splinewave::ui
