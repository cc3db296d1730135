// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio side of remote browsing (issue 11): File ▸ Open URL… and `splinewave-studio URL`
// read a .swv stream over HTTP with NetworkStreamPlayer; the first picture appears with the
// first channel, each later channel refines it as it really arrives, and the Stream panel shows
// the real bytes and bytes per second. When the last byte is in, the statistics are computed
// again against the full decode (the reference a local stream has from the start).
#include "splinewave/error.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/computation.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/network_stream_player.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/stream_player.hpp"

#include <QInputDialog>
#include <QUrl>
#include <QUrlQuery>
#include <QStatusBar>

#include <span>

namespace splinewave::ui {

namespace {

/// The grid of the first \p channels channels of \p bytes[0, n).
std::shared_ptr<const grid::Grid> decodePrefix(const std::vector<std::uint8_t>& bytes, std::uint64_t n, int channels) {
  stream::StreamDecoder d;
  d.feed(std::span<const std::uint8_t>(bytes).first(std::size_t(n)));
  if (d.channelsDecoded() < std::size_t(channels)) throw Error(d.status().message);
  return std::make_shared<const grid::Grid>(d.grid(std::size_t(channels)));
}

} // namespace

bool MainWindow::requestServerRoi() {
  if (!m_network || currentFile() != m_network->url()) return false;
  QUrl url(m_network->url());
  const Project& project = m_document->project();
  if (!project.compression.localOracle || project.regions.empty()) return true; // nothing to ask for
  // The stream's name on the server: /NAME.swv, or /roi/NAME of an earlier region.
  QString name = url.path();
  if (name.startsWith("/roi/")) name = name.mid(4);
  const EllipseRegion& e = project.regions.back(); // the server takes one region per request
  QUrlQuery q;
  auto add = [&q](const char* key, double v) { q.addQueryItem(key, QString::number(v, 'g', 10)); };
  add("cx", e.center[0]);
  add("cy", e.center[1]);
  add("rx", e.semiAxes[0]);
  add("ry", e.semiAxes[1]);
  add("angle", e.rotation * 180.0 / 3.14159265358979323846);
  add("falloff", e.falloff);
  if (project.compression.target == "psnr") add("psnr", project.compression.targetValue);
  url.setPath("/roi" + name);
  url.setQuery(q);
  openUrl(url.toString());
  return true;
}

void MainWindow::showOpenUrlDialog() {
  bool ok = false;
  const QString url = QInputDialog::getText(this, tr("Open URL"), tr("URL of a .swv stream (http:// or https://):"),
                                            QLineEdit::Normal, QStringLiteral("http://127.0.0.1:8080/"), &ok);
  if (ok && !url.trimmed().isEmpty()) openUrl(url.trimmed());
}

void MainWindow::openUrl(const QString& url) {
  if (!m_network) {
    m_network = new NetworkStreamPlayer(this);
    auto panel = [this] {
      m_streamPanel->setNetworkProgress(m_network->bytesReceived(), m_network->totalBytes(), m_network->channelsDecoded(),
                                        m_network->channelCount(), m_network->bytesPerSecond(), m_network->url(),
                                        m_network->running());
    };
    connect(m_network, &NetworkStreamPlayer::opened, this, panel);
    connect(m_network, &NetworkStreamPlayer::progressed, this, panel);
    connect(m_network, &NetworkStreamPlayer::channelDecoded, this, [this, panel](int channels, quint64 bytes) {
      panel();
      const auto buffer = m_network->buffer();
      if (!buffer) return;
      if (compressedStream() != buffer) { // the first picture: the dataset is what arrived so far
        m_player->blockSignals(true); // the simulated player stays silent (openFile of a file unblocks it)
        try {
          setDataset(decodePrefix(*buffer, bytes, channels), m_network->url(), buffer);
        } catch (const std::exception& e) {
          reportError(tr("Cannot Open URL"), QString::fromStdString(e.what()));
          m_network->cancel();
          return;
        }
        m_player->setStream(nullptr); // the network plays it, not the simulated player
        m_computation->restartProgression();
        panel();
      }
      m_computation->channelArrived(channels, bytes);
    });
    connect(m_network, &NetworkStreamPlayer::finished, this, [this, panel] {
      panel();
      const auto buffer = m_network->buffer();
      if (!buffer || compressedStream() != buffer) return;
      try {
        // the full decode: the reference the statistics compare with
        m_document->setReferenceDataset(decodePrefix(*buffer, buffer->size(), m_network->channelCount()));
      } catch (const std::exception& e) {
        reportError(tr("Stream"), QString::fromStdString(e.what()));
        return;
      }
      if (const QString problem = m_document->readStreamConstraints(); !problem.isEmpty()) // they arrive last
        emit errorReported(tr("Constraint polylines not shown: %1").arg(problem));
      // Plotted again against the full decode (the running step, if any, is shown first).
      m_computation->replayArrived(m_network->channelCount(), buffer->size());
      statusBar()->showMessage(tr("%1: %2 bytes received, %3 kB/s")
                                   .arg(m_network->url())
                                   .arg(m_network->totalBytes())
                                   .arg(m_network->bytesPerSecond() / 1000.0, 0, 'f', 1),
                               15000);
    });
    connect(m_network, &NetworkStreamPlayer::failed, this, [this, panel](const QString& message) {
      panel();
      reportError(tr("Cannot Read URL"), message);
    });
  }
  statusBar()->showMessage(tr("Connecting to %1 …").arg(url), 5000);
  m_network->start(url);
}

} // namespace splinewave::ui
