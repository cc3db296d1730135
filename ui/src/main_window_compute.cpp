// SPDX-License-Identifier: AGPL-3.0-or-later
// The main window's background work (compression, progressive reconstruction), stream playback
// and the undoable polyline / ellipse edits.
#include "splinewave/error.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/implicit/regions.hpp"
#include "splinewave/ui/color_map.hpp"
#include "splinewave/ui/curve_view.hpp"
#include "splinewave/ui/display_lod.hpp"
#include "splinewave/ui/isosurface_display.hpp"
#include "splinewave/ui/implicit_reconstruction.hpp"
#include "splinewave/ui/interior_volume_view.hpp"
#include "splinewave/ui/latest_job.hpp"
#include "splinewave/ui/mesh_geometry.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/parametric_stream.hpp"
#include "splinewave/parametric/surface_insertion.hpp"
#include "splinewave/ui/stream_player.hpp"
#include "splinewave/ui/terrain_reconstruction.hpp"
#include "splinewave/ui/viewport.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <optional>
#include <span>

namespace splinewave::ui {

/// Interior / exterior of \p mesh at the first isovalue if the Implicit panel asks for colouring.
std::optional<implicit::Regions> regionsFor(const ImplicitOptions& o, const mesh::TriMesh* mesh,
                                            const wavelet::BSplineField& field, bool heightField) {
  if (!mesh || !heightField || o.isovalues.empty() || !(o.showInterior || o.showExterior)) return std::nullopt;
  return implicit::splitRegions(*mesh, &field, o.isovalues.front(), implicitMethod(o.method));
}

/// Where the viewport will draw: frame, value range and detail at the time a job is submitted.
struct DrawTarget {
  SampleFrame frame;
  std::pair<double, double> range;
  DisplayDetail detail;

  /// The viewport geometry of \p m (null for null), made on the worker thread. A terrain mesh
  /// (made on the 2-D \p samples with \p constraints) larger than the viewport's triangle budget
  /// is drawn as its display mesh (display_lod.hpp). With the Implicit panel's interior /
  /// exterior colouring (first isovalue, paper Fig. 16a), the chosen sides of what is drawn are
  /// tinted: interior (f > τ) warm, exterior cool, the other side in the terrain's tints.
  std::shared_ptr<const PreparedSurface> prepare(const std::shared_ptr<const mesh::TriMesh>& m, const grid::Grid& samples,
                                                 const std::vector<constraint::Polyline>& constraints,
                                                 const ImplicitOptions& implicit,
                                                 const wavelet::BSplineField& field) const {
    if (!m) return nullptr;
    auto p = std::make_shared<PreparedSurface>();
    p->source = m.get();
    p->frame = frame;
    p->low = range.first;
    p->high = range.second;
    DisplayMesh shown;
    shown.mesh = m;
    if (frame.heightField) shown = terrainDisplayMesh(m, samples, constraints, frame.exaggeration, detail);
    else if (displayRank(samples) == 3 && samples.components.empty() && !implicit.isovalues.empty() &&
             !implicit.interiorVolume && !implicit.compareMethods)
      shown = isosurfaceDisplayMesh(m, field, {samples.dims[0], samples.dims[1], samples.dims[2]}, implicit.isovalues.front(),
                                    detail);
    p->simplified = shown.simplified;
    p->maxError = shown.maxError;
    p->pixelsPerDataUnit = detail.pixelsPerUnit * frame.exaggeration;
    const auto regions = regionsFor(implicit, shown.mesh.get(), field, frame.heightField);
    if (!regions) {
      p->surface = buildDisplaySurface(*shown.mesh, frame, range.first, range.second, &samples);
      return p;
    }
    const ColorMap warm({{0.0, QVector3D(0.75f, 0.25f, 0.15f)}, {1.0, QVector3D(1.0f, 0.8f, 0.55f)}});
    const ColorMap cool({{0.0, QVector3D(0.1f, 0.25f, 0.6f)}, {1.0, QVector3D(0.6f, 0.8f, 1.0f)}});
    const ColorMap tints = ColorMap::named(frame.colorMap, range.first, range.second);
    const SurfaceMesh in = buildTriMeshSurface(regions->interior, frame, range.first, range.second,
                                               implicit.showInterior ? warm : tints, &samples);
    const SurfaceMesh out = buildTriMeshSurface(regions->exterior, frame, range.first, range.second,
                                                implicit.showExterior ? cool : tints, &samples);
    p->surface = in;
    const auto offset = std::uint32_t(in.vertices.size());
    p->surface.vertices.insert(p->surface.vertices.end(), out.vertices.begin(), out.vertices.end());
    for (std::uint32_t i : out.indices) p->surface.indices.push_back(i + offset);
    for (std::uint32_t i : out.edges) p->surface.edges.push_back(i + offset);
    if (!in.empty() && !out.empty()) {
      p->surface.boundsMin = QVector3D(std::min(in.boundsMin.x(), out.boundsMin.x()), std::min(in.boundsMin.y(), out.boundsMin.y()),
                                       std::min(in.boundsMin.z(), out.boundsMin.z()));
      p->surface.boundsMax = QVector3D(std::max(in.boundsMax.x(), out.boundsMax.x()), std::max(in.boundsMax.y(), out.boundsMax.y()),
                                       std::max(in.boundsMax.z(), out.boundsMax.z()));
    } else if (in.empty()) {
      p->surface.boundsMin = out.boundsMin;
      p->surface.boundsMax = out.boundsMax;
    }
    return p;
  }
};

/// One reconstructed channel count: its grid and error against the dataset.
struct ChannelResult {
  int channels = 0;
  quint64 bytes = 0; ///< bytes of the stream up to the end of this channel
  std::shared_ptr<const grid::Grid> grid;
  std::shared_ptr<const mesh::TriMesh> mesh; ///< adaptive terrain mesh or isosurface, null if none
  std::shared_ptr<const PreparedSurface> prepared; ///< mesh's viewport geometry, built here
  std::shared_ptr<const mesh::CurveInsertion> curve; ///< curves: the adaptive segments of grid
  std::vector<mesh::Polyline3> isolines;
  std::shared_ptr<const mesh::TetMesh> interiorVolume; ///< 3-D with ImplicitOptions::interiorVolume
  std::optional<std::array<std::size_t, 3>> methodTriangles; ///< 3-D with ImplicitOptions::compareMethods
  double psnr = 0;
  bool implicitShown = false; ///< isolines, interior volume and method counts are this channel's
};

namespace {

/// The core's adaptive mesh of parametric surface \p g (paper §4.3) with ε0 \p epsilon0.
std::shared_ptr<const mesh::TriMesh> parametricMesh(const grid::Grid& g, double epsilon0) {
  return surfaceMesh(g, epsilon0);
}

/// Reconstructs channel counts from + 1 … to from the first \p received bytes of \p stream with a
/// fresh decoder (the one the player feeds lives on the GUI thread).
std::vector<ChannelResult> reconstructChannels(const std::vector<std::uint8_t>& stream, quint64 received,
                                               int from, int to, const grid::Grid& original,
                                               TerrainReconstructor* terrain, const ImplicitOptions& implicit,
                                               const DrawTarget& target, double curveEpsilon0,
                                               const ParametricStreams* parametric = nullptr) {
  stream::StreamDecoder decoder;
  if (!decoder.feed(std::span(stream).first(std::size_t(received))))
    throw Error("stream: " + decoder.status().message + " at byte " + std::to_string(decoder.status().byteOffset));
  std::vector<ChannelResult> out;
  to = std::min<int>(to, int(decoder.channelsDecoded()));
  for (int c = std::max(1, from + 1); c <= to; ++c) {
    ChannelResult r;
    r.channels = c;
    if (parametric) { // the player paces the x stream; channel c of all three coordinates
      DecodedSurface d = decodeSurface(*parametric, c);
      r.bytes = d.bytes;
      auto g = std::make_shared<const grid::Grid>(std::move(d.surface));
      r.psnr = compress::compareGrids(original, *g).psnrDb;
      r.mesh = parametricMesh(*g, curveEpsilon0);
      r.grid = std::move(g);
      r.implicitShown = true;
      out.push_back(std::move(r));
      continue;
    }
    const stream::Section& s = decoder.header().channels[std::size_t(c - 1)];
    r.bytes = s.offset + s.length;
    auto g = std::make_shared<grid::Grid>(decoder.grid(std::size_t(c)));
    r.psnr = compress::compareGrids(original, *g).psnrDb;
    r.grid = std::move(g);
    if (isCurve(*r.grid)) r.curve = std::make_shared<const mesh::CurveInsertion>(adaptiveCurve(*r.grid, curveEpsilon0));
    if (terrain) r.mesh = terrain->meshAt(decoder, c);
    if (c == to) { // isolines / isosurface of the channel count shown
      ImplicitResult im = reconstructImplicit(implicit, *r.grid, decoder.field(std::size_t(c)), r.mesh.get(),
                                              decoder.plan().layout.levels);
      r.isolines = std::move(im.isolines);
      r.interiorVolume = std::move(im.interiorVolume);
      r.methodTriangles = im.methodTriangles;
      r.implicitShown = true;
      if (im.isosurface) r.mesh = im.isosurface;
      r.prepared = target.prepare(r.mesh, *r.grid, terrain ? terrain->meshing().constraints : std::vector<constraint::Polyline>{},
                                  implicit, decoder.field(std::size_t(c)));
    }
    out.push_back(std::move(r));
  }
  return out;
}

} // namespace

void MainWindow::connectDocument() {
  Document* d = m_document;
  connect(d, &Document::modifiedChanged, this, &MainWindow::updateTitle);
  // The viewport shows the document itself (Viewport::setDocument).
  connect(d, &Document::geometryChanged, this, [this](bool constraints, bool regions) {
    markModified(); // the viewport draws them itself
    // Ellipses matter to the compressor only as local oracles.
    if (constraints || (regions && m_document->project().compression.localOracle)) scheduleCompression();
  });
}

void MainWindow::connectViewport() {
  Viewport* v = m_viewport;
  // Zoomed in on a display mesh coarser than the budget: prepare a finer one in the background.
  connect(v, &Viewport::displayDetailWanted, this, [this] {
    if (compressedStream() && !m_player->playing() && shownChannels() > 0) showChannels(shownChannels());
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

void MainWindow::panelEdited(bool recompress) {
  const Project& current = m_document->project();
  Project p = current;
  for (SettingsPanel* panel : std::initializer_list<SettingsPanel*>{
           m_compressionPanel, m_reconstructionPanel, m_implicitPanel, m_slicePanel, m_streamPanel})
    panel->store(p);
  recompress = recompress && p.compression != current.compression;
  bool remesh = p.reconstruction != current.reconstruction || p.implicit != current.implicit;
  // Only the interior volume's clip plane moved: filter the cached tetrahedra here (they change
  // only with τ, the method or the data), no background job.
  ImplicitOptions unclipped = p.implicit;
  unclipped.clipAxis = current.implicit.clipAxis;
  unclipped.clipPosition = current.implicit.clipPosition;
  const bool clipOnly = remesh && p.reconstruction == current.reconstruction && unclipped == current.implicit;
  m_document->setSettings(p.compression, p.reconstruction, p.implicit, p.stream);
  m_document->setView(p.view);
  const DerivedResults& results = m_document->results();
  if (clipOnly && !recompress && results.interiorVolume && results.reconstruction) {
    remesh = false;
    QElapsedTimer clock;
    clock.start();
    const std::vector<std::size_t> dims(results.reconstruction->dims.begin(), results.reconstruction->dims.begin() + 3);
    DerivedResults r = results;
    r.mesh = std::make_shared<const mesh::TriMesh>(
        shrunkenTetrahedra(*r.interiorVolume, dims, VolumeClip{p.implicit.clipAxis, p.implicit.clipPosition}));
    r.surface.reset(); // the viewport builds the (small, unlit-colour) surface
    m_lastClipMs = double(clock.nsecsElapsed()) / 1e6;
    m_document->setResults(std::move(r));
    m_statisticsPanel->setReconstruction(shownChannels(), m_document->results().psnr, m_viewport->triangleCount());
    updateStatus();
  }
  if (remesh && !recompress) reconstructAgain();
  m_player->setBandwidth(p.stream.bandwidthKBps);
  markModified();
  if (recompress) scheduleCompression();
}

DrawTarget MainWindow::drawTarget() const {
  return DrawTarget{m_viewport->frameFor(*dataset()), m_viewport->valueRange(), m_viewport->displayDetail()};
}

void MainWindow::scheduleCompression() {
  if (!dataset() || !m_autoCompress) return;
  m_compressDelay->start();
}

void MainWindow::requestCompression() {
  m_compressDelay->stop();
  if (!dataset()) return;
  if (requestServerRoi()) return; // a remote stream: the server compresses for the region
  if (m_document->isParametric()) {
    requestParametricCompression();
    return;
  }
  const std::shared_ptr<const grid::Grid> grid = dataset();
  const Project project = m_document->project();
  const compress::CompressSettings settings = compressSettings(project);
  statusBar()->showMessage(tr("Compressing…"));
  m_compressJob->submit(
      [this, grid, settings, project, target = drawTarget()]() -> LatestJob::Apply {
        QElapsedTimer clock;
        clock.start();
        compress::CompressReport report;
        auto bytes = std::make_shared<const std::vector<std::uint8_t>>(compress::compressGrid(*grid, settings, &report));
        const double ms = double(clock.nsecsElapsed()) / 1e6;
        stream::StreamDecoder decoder;
        if (!decoder.feed(*bytes) || !decoder.complete())
          throw Error("the compressed stream does not decode: " + decoder.finish().message);
        const int all = int(decoder.channelsDecoded());
        auto decoded = std::make_shared<const grid::Grid>(decoder.grid(std::size_t(all)));
        auto terrain = std::make_shared<TerrainReconstructor>(terrainMeshing(project, *grid, decoder.constraints()));
        std::shared_ptr<const mesh::TriMesh> mesh = terrain->meshAt(decoder, all);
        ImplicitResult implicit = reconstructImplicit(project.implicit, *decoded, decoder.field(std::size_t(all)),
                                                      mesh.get(), decoder.plan().layout.levels);
        if (implicit.isosurface) mesh = implicit.isosurface;
        auto result = std::make_shared<ChannelResult>();
        result->channels = all;
        result->bytes = bytes->size();
        result->grid = decoded;
        if (isCurve(*decoded))
          result->curve = std::make_shared<const mesh::CurveInsertion>(adaptiveCurve(*decoded, project.reconstruction.epsilon0));
        result->mesh = mesh;
        result->isolines = std::move(implicit.isolines);
        result->interiorVolume = implicit.interiorVolume;
        result->methodTriangles = implicit.methodTriangles;
        result->psnr = report.psnrDb;
        result->implicitShown = true;
        result->prepared = target.prepare(mesh, *decoded, terrain->meshing().constraints, project.implicit,
                                          decoder.field(std::size_t(all)));
        return [this, bytes, report, ms, project, grid, result] {
          m_terrain = std::make_shared<TerrainReconstructor>(terrainMeshing(project, *grid));
          applyCompression(bytes, report, ms, *result, tr("Compressed"));
        };
      },
      [this](const QString& message) { compressionFailed(message); });
}

void MainWindow::compressionFailed(const QString& message) {
  // A background failure is shown in the status bar and signalled, never as a modal dialog
  // popping up while the user edits.
  statusBar()->showMessage(tr("Compression failed: %1").arg(message), 15000);
  emit errorReported(tr("Compression failed: %1").arg(message));
}

void MainWindow::applyCompression(std::shared_ptr<const std::vector<std::uint8_t>> stream,
                                  const compress::CompressReport& report, double ms, const ChannelResult& result,
                                  const QString& what, std::shared_ptr<const ParametricStreams> parametric) {
  m_player->pause();
  m_reconstructJob->cancel();
  DerivedResults r = m_document->results();
  r.stream = std::move(stream);
  r.report = report;
  r.parametricStreams = std::move(parametric);
  ++r.compressions;
  {
    const QSignalBlocker block(m_document); // applyChannelResult signals once
    m_document->setResults(std::move(r));
  }
  m_player->setStream(compressedStream());
  m_player->setBandwidth(m_document->project().stream.bandwidthKBps);
  m_statisticsPanel->setReport(report, ms);
  m_statisticsPanel->clearPlot();
  m_plottedChannels = 0;
  applyChannelResult(result);
  updateStatus();
  statusBar()->showMessage(tr("%1: %2 bytes, PSNR %3 dB (%4 ms)")
                               .arg(what)
                               .arg(report.compressedBytes)
                               .arg(report.psnrDb, 0, 'f', 2)
                               .arg(ms, 0, 'f', 0),
                           8000);
  emit compressionFinished();
  emit reconstructionShown(shownChannels());
  // The project's "channels" setting (e.g. a project saved showing the first K).
  const int wanted = m_document->project().stream.channels;
  if (wanted > 0 && wanted < shownChannels()) showChannels(wanted);
}

void MainWindow::requestParametricCompression() {
  const std::shared_ptr<const grid::Grid> grid = dataset();
  const compress::CompressSettings settings = compressSettings(m_document->project());
  const double epsilon0 = m_document->project().reconstruction.epsilon0;
  statusBar()->showMessage(tr("Compressing the coordinate grids…"));
  m_compressJob->submit(
      [this, grid, settings, epsilon0]() -> LatestJob::Apply {
        QElapsedTimer clock;
        clock.start();
        auto streams = std::make_shared<const ParametricStreams>(compressSurface(*grid, settings));
        const double ms = double(clock.nsecsElapsed()) / 1e6;
        DecodedSurface d = decodeSurface(*streams, streams->channels);
        auto result = std::make_shared<ChannelResult>();
        result->channels = d.channels;
        result->bytes = d.bytes;
        result->grid = std::make_shared<const grid::Grid>(std::move(d.surface));
        result->mesh = parametricMesh(*result->grid, epsilon0);
        result->implicitShown = true;
        const compress::CompressReport report = combinedReport(*streams, *grid, *result->grid);
        result->psnr = report.psnrDb;
        return [this, streams, report, ms, result] {
          m_terrain.reset();
          applyCompression(streams->coordinates[0], report, ms, *result, tr("Compressed the x, y, z grids"), streams);
        };
      },
      [this](const QString& message) { compressionFailed(message); });
}

void MainWindow::cancelCompression() {
  m_compressDelay->stop();
  m_compressJob->cancel();
  statusBar()->showMessage(tr("Compression cancelled (its result will be discarded)"), 5000);
}

bool MainWindow::isBusy() const {
  return m_compressDelay->isActive() || m_compressJob->busy() || m_reconstructJob->busy();
}

void MainWindow::waitForIdle() {
  while (isBusy()) {
    if (m_compressDelay->isActive()) requestCompression();
    m_compressJob->waitForIdle();
    m_reconstructJob->waitForIdle();
    QCoreApplication::processEvents();
  }
}

void MainWindow::connectPlayer() {
  connect(m_streamPanel, &StreamPanel::playRequested, this, [this] {
    if (m_player->atEnd() || m_player->bytesReceived() == 0) {
      m_player->reset();
      m_terrain.reset();
      m_statisticsPanel->clearPlot();
      m_plottedChannels = 0;
    }
    m_player->play();
  });
  connect(m_streamPanel, &StreamPanel::pauseRequested, m_player, &StreamPlayer::pause);
  connect(m_streamPanel, &StreamPanel::stepRequested, this, [this] {
    if (m_player->bytesReceived() == 0) {
      m_terrain.reset();
      m_statisticsPanel->clearPlot();
      m_plottedChannels = 0;
    }
    m_player->stepChannel();
  });
  connect(m_streamPanel, &StreamPanel::resetRequested, this, [this] {
    m_player->reset();
    m_terrain.reset();
    m_statisticsPanel->clearPlot();
    m_plottedChannels = 0;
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
  connect(m_player, &StreamPlayer::channelDecoded, this, &MainWindow::channelArrived);
  connect(m_player, &StreamPlayer::failed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Stream: %1").arg(message), 15000);
    emit errorReported(tr("Stream: %1").arg(message));
  });
}

void MainWindow::channelArrived(int channels, quint64 bytes) {
  if (!compressedStream() || !dataset()) return;
  const auto stream = compressedStream();
  const auto original = dataset();
  const int from = m_plottedChannels;
  const Project& project = m_document->project();
  if (!m_terrain) m_terrain = std::make_shared<TerrainReconstructor>(terrainMeshing(project, *original));
  const auto terrain = m_terrain;
  const ImplicitOptions implicit = project.implicit;
  m_reconstructJob->submit(
      [this, stream, original, bytes, from, channels, terrain, implicit, target = drawTarget(),
       epsilon0 = project.reconstruction.epsilon0, parametric = parametricStreams()]() -> LatestJob::Apply {
        auto results = std::make_shared<std::vector<ChannelResult>>(
            reconstructChannels(*stream, bytes, from, channels, *original, terrain.get(), implicit, target, epsilon0,
                                parametric.get()));
        return [this, results, stream] {
          if (stream != compressedStream() || results->empty()) return; // recompressed meanwhile
          for (const ChannelResult& r : *results) {
            if (r.channels <= m_plottedChannels) continue;
            applyChannelResult(r);
            m_statisticsPanel->addPoint(r.bytes, r.psnr, m_viewport->triangleCount());
            m_plottedChannels = r.channels;
          }
          updateStatus();
          emit reconstructionShown(shownChannels());
        };
      },
      [this](const QString& message) {
        statusBar()->showMessage(tr("Reconstruction failed: %1").arg(message), 15000);
        emit errorReported(tr("Reconstruction failed: %1").arg(message));
      });
}

void MainWindow::applyChannelResult(const ChannelResult& c) {
  DerivedResults r = m_document->results();
  r.reconstruction = c.grid;
  r.mesh = c.mesh;
  r.surface = c.prepared;
  r.curve = c.curve;
  if (c.implicitShown) {
    r.isolines = c.isolines;
    r.interiorVolume = c.interiorVolume;
    r.methodTriangles = c.methodTriangles;
    m_statisticsPanel->setMethodTriangles(c.methodTriangles);
  }
  r.channels = c.channels;
  r.psnr = c.psnr;
  m_document->setResults(std::move(r)); // the viewport follows
  m_statisticsPanel->setReconstruction(c.channels, c.psnr, m_viewport->triangleCount());
}

void MainWindow::reconstructAgain() {
  m_terrain.reset();
  if (compressedStream() && !m_player->playing()) showChannels(shownChannels() > 0 ? shownChannels() : -1);
}

void MainWindow::showChannels(int channels) {
  if (!compressedStream() || !dataset()) return;
  const auto stream = compressedStream();
  const auto original = dataset();
  const Project& project = m_document->project();
  const TerrainMeshing meshing = terrainMeshing(project, *original);
  const ImplicitOptions implicit = project.implicit;
  m_reconstructJob->submit(
      [this, stream, original, channels, meshing, implicit, target = drawTarget(),
       epsilon0 = project.reconstruction.epsilon0, parametric = parametricStreams()]() -> LatestJob::Apply {
        // The channel count is in the header: feed only until it is parsed instead of decoding
        // the whole stream once more before reconstructChannels decodes it.
        stream::StreamDecoder probe;
        constexpr std::size_t kChunk = 4096;
        for (std::size_t at = 0; at < stream->size() && !probe.headerReady() && probe.status().ok; at += kChunk)
          probe.feed(std::span<const std::uint8_t>(*stream).subspan(at, std::min(kChunk, stream->size() - at)));
        const int all = probe.headerReady() ? int(probe.header().channels.size()) : 0;
        const int c = channels < 0 ? all : std::clamp(channels, 1, all);
        TerrainReconstructor terrain(meshing);
        auto results = std::make_shared<std::vector<ChannelResult>>(
            reconstructChannels(*stream, stream->size(), c - 1, c, *original, &terrain, implicit, target, epsilon0,
                                parametric.get()));
        return [this, results, stream] {
          if (stream != compressedStream() || results->empty()) return;
          applyChannelResult(results->back());
          updateStatus();
          emit reconstructionShown(shownChannels());
        };
      },
      [this](const QString& message) { emit errorReported(message); });
}

} // namespace splinewave::ui
