// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The studio's computation (issue 10): every background job that derives results from the
/// document — compression with the project's settings, the reconstruction of the channels
/// shown, and its progressive refinement as channels arrive — and the only writer of the
/// document's derived results for them. It reacts to the document's signals itself: a new
/// dataset cancels what runs and compresses it; an edit of a compression setting, a polyline or
/// (with the local oracle) an ellipse recompresses; an edit of a reconstruction or implicit
/// setting reconstructs again (a moved clip plane only filters the cached tetrahedra). The
/// reactions are coalesced: all signals of one change (a loaded project emits several) make one
/// job. The MainWindow only wires its signals to the status bar, the panels and the player.
#include "splinewave/app/view_lattice.hpp"
#include "splinewave/compress/compressor.hpp"
#include "splinewave/ui/project.hpp"
#include "splinewave/ui/work_clock.hpp"

#include <QObject>
#include <QString>

#include <atomic>
#include <vector>
#include <functional>
#include <memory>

class QTimer;

namespace splinewave::ui {

class Document;
class LatestJob;
class TerrainReconstructor;
struct DrawTarget;
struct ChannelResult;
class ProgressionDecoder;
struct LargeGridCompression;

/// Runs the studio's pipeline for one Document.
class Computation : public QObject {
  Q_OBJECT

public:
  /// The viewport's drawing parameters now (called on the GUI thread at each submission).
  using TargetProvider = std::function<DrawTarget()>;
  /// Takes a compression request instead of compressing locally; true if it took it (a remote
  /// stream asks its server for the region).
  using CompressionHandler = std::function<bool()>;

  Computation(Document* document, TargetProvider target, QObject* parent = nullptr);
  ~Computation() override;

  /// Recompress automatically after every change (default true).
  void setAutoCompress(bool on) { m_autoCompress = on; }
  void setCompressionHandler(CompressionHandler handler) { m_handler = std::move(handler); }
  /// Whether a player is playing the stream now (reconstructAgain then waits for its channels).
  void setPlayingProvider(std::function<bool()> playing) { m_playing = std::move(playing); }

  /// Compresses after a short delay (edits in quick succession make one compression).
  void scheduleCompression();
  /// Starts compressing the dataset now (a request made while one runs supersedes it).
  void requestCompression();
  /// Discards the running compression (its result is thrown away when it finishes).
  void cancelCompression();
  /// Shows the reconstruction from the first \p channels channels (−1: all), in the background.
  void showChannels(int channels);
  /// Meshes and contours the channels shown again.
  void reconstructAgain();
  /// The player (simulated or network) has decoded \p channels channels in \p bytes bytes: the
  /// channels after the last one plotted are reconstructed and shown in turn.
  void channelArrived(int channels, quint64 bytes);
  /// channelArrived() as a new progression from channel 1 (a fresh progressive mesh) whose
  /// results, when they come, restart the plot (progressionRestarted()); a step of the previous
  /// progression still running is shown first. For a network stream whose last byte arrived.
  void replayArrived(int channels, quint64 bytes);
  /// The next arriving channel starts a new progression (fresh progressive mesh, plot from 1).
  void restartProgression();
  /// A stream opened for viewing (Document::streamView) shows \p channels channels after it
  /// opens, in one step (a screenshot); 0 (default): it is refined channel by channel to the last.
  void setOpenChannels(int channels) { m_openChannels = std::max(0, channels); }
  /// What exportFullResolution() writes.
  enum class FullExport { Mesh, Grid };
  /// A viewed stream's export at every sample (full_resolution_export.hpp), in the background:
  /// exportFinished() or exportFailed() follows unless cancelExport() comes first.
  void exportFullResolution(FullExport what, const QString& path);
  /// Discards the running export (nothing is written).
  void cancelExport();
  /// True while an export runs.
  bool exporting() const;
  /// A viewed terrain stream zoomed in (issue 12): evaluates its B-spline at the channels shown on
  /// \p lattice (stream_view.hpp's detailLattice) in the background; detailEvaluated follows
  /// (only for the newest request).
  void requestDetail(const app::ViewLattice& lattice);
  /// Cancels every job (shutdown, a new dataset).
  void cancelAll();

  /// True while a job runs or waits, or a reaction to the document is pending.
  bool isBusy() const;
  /// Blocks until every job finished and its result is applied (tests, headless).
  void waitForIdle();
  /// True while a compression runs or waits.
  bool compressing() const;
  /// Milliseconds the last clip-plane move took to filter the cached tetrahedra (−1: none yet).
  double lastClipMs() const { return m_lastClipMs; }
  /// What one channel of the playing stream cost, in ms: on the worker its terrain refinement,
  /// OpenMesh mesh (or, progressive, the LatticeTerrain snapshot that replaces it) and viewport
  /// geometry and the whole channel's wall time (ChannelResult), on the
  /// GUI thread applying it (the document, the viewport taking its geometry, the statistics).
  struct ChannelCost {
    int channels = 0;
    std::size_t triangles = 0;
    WorkTime refine, mesh, geometry, apply;
    double workerMs = 0;
  };
  /// The channels of the current progression shown so far (cleared when it restarts).
  const std::vector<ChannelCost>& channelCosts() const { return m_channelCosts; }

signals:
  /// requestDetail's patch and the lattice it was evaluated on.
  void detailEvaluated(std::shared_ptr<const grid::Grid> patch, const app::ViewLattice& lattice);
  /// A compression started (\p what for the status bar).
  void compressionStarted(const QString& what);
  /// compressing() changed.
  void busyChanged(bool compressing);
  /// A compression's stream and report are now the document's (before its reconstruction is
  /// shown): the player takes the stream, the statistics the report.
  void streamReplaced(const compress::CompressReport& report, double ms);
  /// A compression finished and its reconstruction is shown (\p what: status text).
  void compressionFinished(const QString& what, const compress::CompressReport& report, double ms);
  /// A compression failed.
  void compressionFailed(const QString& message);
  /// A large grid file (Document::largeGrid) was read whole and compressed: its stream's view
  /// with the first channel is ready to replace the preview (MainWindow::setDataset).
  void largeGridCompressed(std::shared_ptr<const LargeGridCompression> result);
  /// The document's results now show the reconstruction from results().channels channels;
  /// \p newPoint: a newly arrived channel (\p bytes: stream bytes up to its end) to plot.
  void resultShown(bool newPoint, quint64 bytes);
  /// A job's results are all shown (the status bar, the reconstructionShown signal).
  void reconstructionShown(int channels);
  /// The plot starts again: the results that follow are a new progression's.
  void progressionRestarted();
  /// A reconstruction failed.
  void reconstructionFailed(const QString& message);
  /// exportFullResolution() wrote its file (\p what: status text).
  void exportFinished(const QString& what);
  /// exportFullResolution() failed.
  void exportFailed(const QString& message);

private:
  void react();
  void submitProgression(int channels, quint64 bytes, bool restart);
  /// True if \p now differs from \p before only in the clip plane of a shown interior volume.
  bool clipOnly(const Project& before, const Project& now) const;
  void apply(const ChannelResult& result);
  /// A viewed stream: the next channel up to m_viewGoal, one job at a time (each one shown).
  void advanceView();
  /// A viewed stream: channel count \p channels on the lattice; \p step: a progression step
  /// (plotted, followed by the next).
  void submitView(int channels, bool step);
  DrawTarget target() const;
  /// requestCompression() of a large grid file: read whole and compressed in the background.
  void compressLargeGrid();

  Document* m_document;
  TargetProvider m_target;
  CompressionHandler m_handler;
  std::function<bool()> m_playing;
  LatestJob* m_compressJob = nullptr;
  LatestJob* m_reconstructJob = nullptr;
  LatestJob* m_exportJob = nullptr;
  LatestJob* m_detailJob = nullptr; ///< requestDetail's evaluations
  std::shared_ptr<std::atomic<bool>> m_exportCancelled; ///< of the export running
  QTimer* m_compressDelay = nullptr;
  std::shared_ptr<TerrainReconstructor> m_terrain; ///< follows the played stream channel by channel
  std::shared_ptr<ProgressionDecoder> m_decoder;   ///< decodes it, with m_terrain (reset with it)
  int m_plottedChannels = 0;
  int m_openChannels = 0;      ///< setOpenChannels()
  int m_viewGoal = 0;          ///< a viewed stream: the progression goes up to this channel count
  bool m_viewStepRunning = false;
  double m_lastClipMs = -1;
  std::vector<ChannelCost> m_channelCosts;
  bool m_autoCompress = true;
  bool m_reactionPending = false;
  bool m_compressWanted = false; ///< a pending reaction recompresses (geometry edits)
  Project m_seen;                ///< the settings the last reaction saw
  struct PhaseRelay;             ///< a worker's progress text, posted while this object lives
  std::shared_ptr<PhaseRelay> m_phases;
};

} // namespace splinewave::ui
