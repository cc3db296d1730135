// SPDX-License-Identifier: AGPL-3.0-or-later
#include "splinewave/ui/computation.hpp"

#include "splinewave/ui/channel_reconstruction.hpp"
#include "splinewave/ui/document.hpp"
#include "splinewave/ui/draw_target.hpp"
#include "splinewave/ui/full_resolution_export.hpp"
#include "splinewave/ui/interior_volume_view.hpp"
#include "splinewave/ui/large_grid.hpp"
#include "splinewave/ui/lattice_terrain.hpp"
#include "splinewave/ui/latest_job.hpp"
#include "splinewave/ui/stream_view.hpp"
#include "splinewave/ui/terrain_reconstruction.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSignalBlocker>
#include <QTimer>

#include <algorithm>
#include <mutex>
#include <utility>

namespace splinewave::ui {

struct Computation::PhaseRelay {
  std::mutex mutex;
  Computation* target = nullptr;
};

Computation::Computation(Document* document, TargetProvider target, QObject* parent)
    : QObject(parent), m_document(document), m_target(std::move(target)), m_seen(document->project()) {
  m_phases = std::make_shared<PhaseRelay>();
  m_phases->target = this;
  m_compressJob = new LatestJob(this);
  m_reconstructJob = new LatestJob(this);
  m_exportJob = new LatestJob(this);
  m_detailJob = new LatestJob(this);
  m_compressDelay = new QTimer(this);
  m_compressDelay->setSingleShot(true);
  m_compressDelay->setInterval(150);
  connect(m_compressDelay, &QTimer::timeout, this, &Computation::requestCompression);
  connect(m_compressJob, &LatestJob::busyChanged, this, &Computation::busyChanged);

  auto pending = [this] {
    if (m_reactionPending) return;
    m_reactionPending = true;
    QTimer::singleShot(0, this, [this] {
      if (m_reactionPending) react();
    });
  };
  connect(document, &Document::settingsChanged, this, [this, pending] {
    // A moved clip plane is applied at once (it only filters the cached tetrahedra); the rest
    // waits for the other signals of the same change.
    if (!m_reactionPending && clipOnly(m_seen, m_document->project())) react();
    else pending();
  });
  connect(document, &Document::geometryChanged, this, [this, pending](bool constraints, bool regions) {
    // Ellipses matter to the compressor only as local oracles.
    if (constraints || (regions && m_document->project().compression.localOracle)) m_compressWanted = true;
    pending();
  });
  connect(document, &Document::datasetChanged, this, [this] {
    cancelAll();
    restartProgression();
    m_seen = m_document->project();
    m_reactionPending = m_compressWanted = false;
    const auto& large = m_document->largeGrid();
    if (m_document->dataset() && !m_document->datasetIsStream() && !(large && m_document->streamView()))
      large ? (m_autoCompress ? requestCompression() : void()) : scheduleCompression(); // a large grid's preview: at once
    if (const auto& view = m_document->streamView()) { // its first channel is shown: refine
      m_plottedChannels = 1;
      if (m_openChannels > 0) { // straight to that channel count (a screenshot)
        showChannels(std::min(m_openChannels, view->channels));
      } else {
        m_viewGoal = view->channels;
        advanceView();
      }
    }
  });
}

Computation::~Computation() {
  {
    const std::lock_guard lock(m_phases->mutex); // a running job's progress goes nowhere now
    m_phases->target = nullptr;
  }
  cancelAll();
  cancelExport(); // an export outlives a new dataset, not the window
}

DrawTarget Computation::target() const { return m_target(); }

bool Computation::clipOnly(const Project& before, const Project& now) const {
  ImplicitOptions unclipped = now.implicit;
  unclipped.clipAxis = before.implicit.clipAxis;
  unclipped.clipPosition = before.implicit.clipPosition;
  return now.compression == before.compression && now.reconstruction == before.reconstruction &&
         unclipped == before.implicit && !(now.implicit == before.implicit) && m_document->results().interiorVolume &&
         m_document->results().reconstruction;
}

void Computation::react() {
  m_reactionPending = false;
  const Project& now = m_document->project();
  const Project before = std::exchange(m_seen, now);
  const bool recompress = std::exchange(m_compressWanted, false) || now.compression != before.compression;
  if (recompress) {
    scheduleCompression();
    return;
  }
  if (now.reconstruction == before.reconstruction && now.implicit == before.implicit) return;
  // Only the interior volume's clip plane moved: filter the cached tetrahedra here (they change
  // only with τ, the method or the data), no background job.
  const DerivedResults& results = m_document->results();
  if (clipOnly(before, now)) {
    QElapsedTimer clock;
    clock.start();
    const std::vector<std::size_t> dims(results.reconstruction->dims.begin(), results.reconstruction->dims.begin() + 3);
    DerivedResults r = results;
    r.terrain.reset();
    r.mesh = std::make_shared<const mesh::TriMesh>(
        shrunkenTetrahedra(*r.interiorVolume, dims, VolumeClip{now.implicit.clipAxis, now.implicit.clipPosition}));
    r.surface.reset(); // the viewport builds the (small, unlit-colour) surface
    m_lastClipMs = double(clock.nsecsElapsed()) / 1e6;
    m_document->setResults(std::move(r));
    emit resultShown(false, 0);
    return;
  }
  reconstructAgain();
}

void Computation::scheduleCompression() {
  if (!m_document->dataset() || !m_autoCompress) return;
  m_compressDelay->start();
}

void Computation::requestCompression() {
  m_compressDelay->stop();
  const std::shared_ptr<const grid::Grid> dataset = m_document->dataset();
  if (!dataset) return;
  if (m_handler && m_handler()) return;
  if (m_document->largeGrid()) return compressLargeGrid();
  if (m_document->streamView()) { // its samples are never decoded whole
    emit compressionFailed(tr("%1 is viewed at screen resolution: compression settings apply to grids "
                              "(open the stream with --full-resolution to recompress its full decode)")
                               .arg(m_document->datasetName()));
    return;
  }
  const Project project = m_document->project();
  const bool parametric = m_document->isParametric();
  emit compressionStarted(parametric ? tr("Compressing the coordinate grids…") : tr("Compressing…"));
  m_compressJob->submit(
      [this, dataset, project, parametric, target = target()]() -> LatestJob::Apply {
        auto result = std::make_shared<const CompressionResult>(compressDataset(*dataset, project, target));
        return [this, result, project, dataset, parametric] {
          // The player plays the new stream from its start: a fresh progressive mesh follows it.
          m_terrain = parametric ? nullptr : std::make_shared<TerrainReconstructor>(terrainMeshing(project, *dataset));
          m_decoder = std::make_shared<ProgressionDecoder>();
          m_reconstructJob->cancel();
          DerivedResults r = m_document->results();
          r.stream = result->stream;
          r.report = result->report;
          r.parametricStreams = result->parametric;
          ++r.compressions;
          {
            const QSignalBlocker block(m_document); // apply() signals once
            m_document->setResults(std::move(r));
          }
          m_plottedChannels = 0;
          m_channelCosts.clear();
          emit streamReplaced(result->report, result->ms);
          apply(result->shown);
          emit resultShown(false, result->shown.bytes);
          emit compressionFinished(parametric ? tr("Compressed the x, y, z grids") : tr("Compressed"), result->report,
                                   result->ms);
          emit reconstructionShown(m_document->results().channels);
          // The project's "channels" setting (e.g. a project saved showing the first K).
          const int wanted = m_document->project().stream.channels;
          if (wanted > 0 && wanted < m_document->results().channels) showChannels(wanted);
        };
      },
      [this](const QString& message) { emit compressionFailed(message); });
}

void Computation::compressLargeGrid() {
  const LargeGridSource source = *m_document->largeGrid();
  // Polylines and ellipses are drawn on the lattice; the compressor takes the file's samples.
  const compress::CompressSettings settings = compressSettings(m_document->projectInGridSamples());
  emit compressionStarted(tr("Compressing %1…").arg(m_document->datasetName()));
  m_compressJob->submit(
      [this, source, settings, relay = m_phases]() -> LatestJob::Apply {
        const PhaseReport phase = [relay](const QString& what) {
          const std::lock_guard lock(relay->mutex);
          if (Computation* c = relay->target)
            QMetaObject::invokeMethod(c, [c, what] { emit c->compressionStarted(what); }, Qt::QueuedConnection);
        };
        auto result = std::make_shared<const LargeGridCompression>(ui::compressLargeGrid(source, settings, phase));
        return [this, result, path = source.path] {
          const auto& now = m_document->largeGrid();
          if (!now || now->path != path) return; // another dataset meanwhile
          emit largeGridCompressed(result); // the MainWindow makes the view the dataset
          emit compressionFinished(tr("Compressed"), result->report, result->ms);
        };
      },
      [this](const QString& message) { emit compressionFailed(message); });
}

void Computation::exportFullResolution(FullExport what, const QString& path) {
  const auto stream = m_document->results().stream;
  if (!stream) {
    emit exportFailed(tr("%1: nothing to export").arg(path));
    return;
  }
  cancelExport();
  auto cancelled = m_exportCancelled = std::make_shared<std::atomic<bool>>(false);
  m_exportJob->submit(
      [this, what, path, stream, cancelled, name = m_document->datasetName().toStdString(),
       project = m_document->projectInGridSamples()]() -> LatestJob::Apply {
        QString message;
        if (what == FullExport::Grid) {
          if (writeFullResolutionGrid(*stream, name, path.toStdString(), *cancelled))
            message = tr("Exported every sample to %1").arg(path);
        } else {
          const app::GeometryCounts c = writeFullResolutionMesh(*stream, name, project, path.toStdString(), *cancelled);
          if (!c.format.empty())
            message = tr("Exported the full-resolution mesh to %1: %2 vertices, %3 triangles, %4 polylines")
                          .arg(path).arg(c.vertices).arg(c.triangles).arg(c.polylines);
        }
        return [this, message] {
          if (!message.isEmpty()) emit exportFinished(message);
        };
      },
      [this](const QString& message) { emit exportFailed(message); });
}

void Computation::cancelExport() {
  if (m_exportCancelled) m_exportCancelled->store(true);
  m_exportJob->cancel();
}

bool Computation::exporting() const { return m_exportJob->busy(); }

void Computation::cancelCompression() {
  m_compressDelay->stop();
  m_compressJob->cancel();
}

void Computation::cancelAll() {
  m_compressDelay->stop();
  m_compressJob->cancel();
  m_reconstructJob->cancel();
  m_detailJob->cancel();
  m_viewStepRunning = false;
}

void Computation::requestDetail(const app::ViewLattice& lattice) {
  const auto& view = m_document->streamView();
  if (!view) return;
  const int channels = std::max(1, m_document->results().channels);
  const auto stream = m_document->results().stream;
  m_detailJob->submit(
      [this, view = *view, channels, lattice, stream]() -> LatestJob::Apply {
        auto patch = evaluateDetail(view, channels, lattice);
        return [this, patch, lattice, stream] {
          if (stream != m_document->results().stream) return; // another dataset meanwhile
          emit detailEvaluated(patch, lattice);
        };
      },
      [this](const QString& message) { emit reconstructionFailed(message); });
}

bool Computation::compressing() const { return m_compressDelay->isActive() || m_compressJob->busy(); }

bool Computation::isBusy() const {
  return m_reactionPending || compressing() || m_reconstructJob->busy() || m_exportJob->busy() || m_detailJob->busy();
}

void Computation::waitForIdle() {
  while (isBusy()) {
    if (m_reactionPending) react();
    if (m_compressDelay->isActive()) requestCompression();
    m_compressJob->waitForIdle();
    m_reconstructJob->waitForIdle();
    m_exportJob->waitForIdle();
    m_detailJob->waitForIdle();
    QCoreApplication::processEvents();
  }
}

void Computation::restartProgression() {
  m_reconstructJob->cancel(); // a step of the previous progression is not shown in the new one
  m_viewStepRunning = false;
  m_terrain.reset();
  m_decoder.reset();
  m_plottedChannels = 0;
  m_channelCosts.clear();
}

void Computation::apply(const ChannelResult& c) {
  DerivedResults r = m_document->results();
  r.reconstruction = c.grid;
  r.mesh = c.mesh;
  r.terrain = c.terrain;
  r.surface = c.prepared;
  r.curve = c.curve;
  if (c.implicitShown) {
    r.isolines = c.isolines;
    r.interiorVolume = c.interiorVolume;
    r.methodTriangles = c.methodTriangles;
  }
  r.channels = c.channels;
  r.psnr = c.psnr;
  m_document->setResults(std::move(r)); // the viewport follows
}

void Computation::channelArrived(int channels, quint64 bytes) {
  if (m_document->streamView()) {
    m_viewGoal = channels;
    advanceView();
    return;
  }
  submitProgression(channels, bytes, false);
}

void Computation::advanceView() {
  if (m_viewStepRunning || m_plottedChannels >= m_viewGoal) return;
  submitView(m_plottedChannels + 1, true);
}

void Computation::submitView(int channels, bool step) {
  const auto& view = m_document->streamView();
  if (!view) return;
  m_viewStepRunning = step;
  const auto stream = m_document->results().stream;
  m_reconstructJob->submit(
      [this, view = *view, channels, step, stream, implicit = m_document->project().implicit,
       target = target()]() -> LatestJob::Apply {
        auto result = std::make_shared<const ChannelResult>(viewChannel(view, channels, implicit, target));
        return [this, result, step, stream] {
          if (step) m_viewStepRunning = false;
          if (stream != m_document->results().stream) return; // another dataset meanwhile
          apply(*result);
          emit resultShown(step, result->bytes);
          m_plottedChannels = result->channels;
          emit reconstructionShown(m_document->results().channels);
          if (step) advanceView();
        };
      },
      [this, step](const QString& message) {
        if (step) m_viewStepRunning = false;
        emit reconstructionFailed(message);
      },
      step); // a step superseded by a later request is still shown
}

void Computation::replayArrived(int channels, quint64 bytes) {
  m_terrain.reset();
  m_decoder.reset();
  submitProgression(channels, bytes, true);
}

void Computation::submitProgression(int channels, quint64 bytes, bool restart) {
  const auto stream = m_document->results().stream;
  const auto original = m_document->dataset();
  if (!stream || !original) return;
  const int from = restart ? 0 : m_plottedChannels;
  const Project& project = m_document->project();
  if (!m_terrain) {
    m_terrain = std::make_shared<TerrainReconstructor>(terrainMeshing(project, *original));
    m_decoder = std::make_shared<ProgressionDecoder>(); // a new progression decodes from byte 0
  }
  const auto terrain = m_terrain;
  const auto decoder = m_decoder;
  m_reconstructJob->submit(
      [this, stream, original, bytes, from, channels, terrain, decoder, restart, implicit = project.implicit, target = target(),
       epsilon0 = project.reconstruction.epsilon0,
       parametric = m_document->results().parametricStreams]() -> LatestJob::Apply {
        auto results = std::make_shared<const std::vector<ChannelResult>>(reconstructChannels(
            *stream, bytes, from, channels, *original, terrain.get(), implicit, target, epsilon0, parametric.get(),
            decoder.get()));
        return [this, results, stream, restart] {
          if (stream != m_document->results().stream || results->empty()) return; // recompressed meanwhile
          if (restart) {
            m_plottedChannels = 0;
            m_channelCosts.clear();
            emit progressionRestarted();
          }
          for (const ChannelResult& r : *results) {
            if (r.channels <= m_plottedChannels) continue;
            WorkClock clock;
            apply(r);
            emit resultShown(true, r.bytes);
            const std::size_t triangles = r.mesh ? r.mesh->n_faces() : r.terrain ? r.terrain->faceCount() : 0;
            m_channelCosts.push_back({r.channels, triangles, r.refine, r.meshing, r.geometry, clock.lap(), r.workerMs});
            m_plottedChannels = r.channels;
          }
          emit reconstructionShown(m_document->results().channels);
        };
      },
      [this](const QString& message) { emit reconstructionFailed(message); },
      true); // channels arriving faster than they are meshed: every finished step is still shown
}

void Computation::reconstructAgain() {
  m_terrain.reset();
  m_decoder.reset();
  if (m_document->streamView()) { // the channels shown, with the new settings
    submitView(std::max(1, m_document->results().channels), false);
    return;
  }
  const int shown = m_document->results().channels;
  if (m_document->results().stream && !(m_playing && m_playing())) showChannels(shown > 0 ? shown : -1);
}

void Computation::showChannels(int channels) {
  if (const auto& view = m_document->streamView()) {
    const int c = channels < 0 ? view->channels : std::clamp(channels, 1, view->channels);
    m_viewGoal = c; // a progression still running stops here
    if (c == m_document->results().channels && !m_reconstructJob->busy()) return; // shown
    submitView(c, false);
    return;
  }
  const auto stream = m_document->results().stream;
  const auto original = m_document->dataset();
  if (!stream || !original) return;
  const Project& project = m_document->project();
  m_reconstructJob->submit(
      [this, stream, original, channels, meshing = terrainMeshing(project, *original), implicit = project.implicit,
       target = target(), epsilon0 = project.reconstruction.epsilon0,
       parametric = m_document->results().parametricStreams]() -> LatestJob::Apply {
        const int all = streamChannelCount(*stream);
        const int c = channels < 0 ? all : std::clamp(channels, 1, std::max(all, 1));
        TerrainReconstructor terrain(meshing);
        auto results = std::make_shared<const std::vector<ChannelResult>>(reconstructChannels(
            *stream, stream->size(), c - 1, c, *original, &terrain, implicit, target, epsilon0, parametric.get()));
        return [this, results, stream] {
          if (stream != m_document->results().stream || results->empty()) return;
          apply(results->back());
          emit resultShown(false, results->back().bytes);
          emit reconstructionShown(m_document->results().channels);
        };
      },
      [this](const QString& message) { emit reconstructionFailed(message); });
}

} // namespace splinewave::ui
