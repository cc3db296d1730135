// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The studio's main window: the central Viewport, the dockable panels (Dataset, Compression,
/// Reconstruction, Implicit, Stream, Statistics), projects (.swproj: Save, Save As, Open, recent
/// projects, the unsaved-changes prompt), background compression and reconstruction, stream
/// playback, the polyline and ellipse tools with undo / redo, a status-bar data probe, drag and
/// drop, recent files and export. Every core call that can take long runs off the GUI thread
/// (LatestJob); errors are reported at the action level (a dialog unless disabled, and the
/// errorReported signal).
#include "splinewave/compress/compressor.hpp"
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/curve_insertion.hpp"
#include "splinewave/mesh/tet_mesh.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/ui/large_grid.hpp"
#include "splinewave/ui/computation.hpp"
#include "splinewave/ui/document.hpp"
#include "splinewave/ui/project.hpp"

#include <QMainWindow>
#include <QString>

#include <cstdint>
#include <functional>
#include <array>
#include <memory>
#include <optional>
#include <vector>

class QLabel;
class QMenu;
class QUndoStack;
class QActionGroup;

namespace splinewave::app {
struct ParametricStreams;
}

namespace splinewave::ui {

class Viewport;
class LatestJob;
class StreamPlayer;
class NetworkStreamPlayer;
class DatasetPanel;
class CompressionPanel;
class ReconstructionPanel;
class ImplicitPanel;
class SlicePanel;
class StreamPanel;
class StatisticsPanel;
class Computation;
struct PreparedSurface;
struct DrawTarget;
using app::ParametricStreams; // splinewave/app/parametric_streams.hpp

/// Top-level window of splinewave-studio. It holds the Document (the state), the Computation
/// (every background job, computation.hpp) and the views, and wires them (main_window_wiring.cpp).
class MainWindow : public QMainWindow {
  Q_OBJECT

public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // ---- data ------------------------------------------------------------------------------
  /// Reads \p path (a grid with splinewave::io::readGrid, or a .swv stream) and shows it as the
  /// dataset of a new, untitled project (keeping the current settings). Throws splinewave::Error
  /// (FileError naming the file); the previous dataset stays then.
  void loadFile(const QString& path);
  /// loadFile() for user actions (or openProject for .swproj): on error, reports it and returns
  /// false.
  bool openFile(const QString& path);
  /// Opens a .swv stream by http(s) URL and shows it refining as its channels really arrive
  /// (main_window_network.cpp); errors are reported when they happen.
  void openUrl(const QString& url);
  /// File ▸ Open URL… (asks for the URL).
  void showOpenUrlDialog();
  /// Shows an in-memory grid under \p displayName (tests, generated data) as the dataset.
  /// Throws like Viewport::setGrid.
  void setGrid(std::shared_ptr<const grid::Grid> grid, const QString& displayName);
  /// The dataset (original samples, or the full decode of an opened stream); null if none.
  const std::shared_ptr<const grid::Grid>& dataset() const { return m_document->dataset(); }

  // ---- projects --------------------------------------------------------------------------
  /// Reads the project \p path and its dataset and applies both; once compressed, the
  /// reconstruction from its stream.channels first channels is shown (if fewer than all). Throws ProjectError (corrupt,
  /// newer version, missing dataset) or splinewave::Error (the dataset cannot be read); nothing
  /// changes then, and the file is never modified.
  void loadProject(const QString& path);
  /// loadProject() for user actions: asks about unsaved changes first; reports errors; false on
  /// error or cancel.
  bool openProject(const QString& path);
  /// Writes the project to \p path (QSaveFile) and makes it the current file. Throws ProjectError.
  void saveProjectAs(const QString& path);
  /// saveProjectAs() for user actions (the current path, or ask); reports errors.
  bool save();
  /// The project as it would be saved now (camera and exaggeration from the viewport).
  Project project() const;
  /// Path of the current project file; empty while untitled.
  const QString& projectPath() const { return m_projectPath; }
  /// True if something changed since the last save or load.
  bool isModified() const { return m_document->isModified(); }
  /// Replaces the project's settings (as if typed into the panels); recompresses if needed.
  void setProject(const Project& project);
  /// Colours the terrain with the colour map \p name (colorMapNames(); View ▸ Colour Map), saved
  /// in the project's view.color_map. Unknown names are ignored.
  void setColorMap(const QString& name);

  // ---- computing -------------------------------------------------------------------------
  /// Starts compressing the dataset with the project's settings in the background (a request
  /// made while one runs supersedes it).
  void requestCompression();
  /// Discards the running compression (the core call cannot be interrupted; its result is
  /// thrown away when it finishes).
  void cancelCompression();
  /// True while a compression or reconstruction job runs or waits.
  bool isBusy() const;
  /// Blocks until every background job finished and its result is applied (tests, headless).
  void waitForIdle();
  /// The last compressed stream (null before the first compression).
  const std::shared_ptr<const std::vector<std::uint8_t>>& compressedStream() const { return m_document->results().stream; }
  /// Report of the last compression.
  const compress::CompressReport& compressReport() const { return m_document->results().report; }
  /// The reconstruction shown (null if none).
  const std::shared_ptr<const grid::Grid>& reconstruction() const { return m_document->results().reconstruction; }
  /// Its adaptive mesh (2-D; null for the "every sample" triangulation) or isosurface (3-D); a
  /// progressive terrain step's mesh is built here on the first call (DerivedResults::triangleMesh).
  std::shared_ptr<const mesh::TriMesh> reconstructionMesh() const { return m_document->results().triangleMesh(); }
  /// The interior volume f > τ of the first isovalue (3-D with the Implicit panel's "interior
  /// volume"; sample-index coordinates, unclipped), null otherwise. Its shrunken tetrahedra
  /// (clipped) are reconstructionMesh().
  const std::shared_ptr<const mesh::TetMesh>& interiorVolume() const { return m_document->results().interiorVolume; }
  /// Triangles of the B-spline, linear and marching-cubes isosurfaces shown side by side
  /// (Implicit panel "compare methods", volumes); nullopt otherwise.
  const std::optional<std::array<std::size_t, 3>>& methodTriangles() const { return m_document->results().methodTriangles; }
  /// The isolines drawn on it.
  const std::vector<mesh::Polyline3>& isolines() const { return m_document->results().isolines; }
  /// The viewport geometry prepared for reconstructionMesh() (its display mesh when large), or null.
  const std::shared_ptr<const PreparedSurface>& reconstructionSurface() const { return m_document->results().surface; }
  /// Parametric surfaces: the coordinate streams (null otherwise, or before compression).
  const std::shared_ptr<const ParametricStreams>& parametricStreams() const { return m_document->results().parametricStreams; }
  /// Curves: the adaptive segments of the reconstruction shown (null otherwise).
  const std::shared_ptr<const mesh::CurveInsertion>& reconstructionCurve() const { return m_document->results().curve; }
  /// Milliseconds the last clip-plane move took to filter the cached tetrahedra (−1: none yet).
  double lastClipMs() const;
  /// Channels of the reconstruction shown.
  int shownChannels() const { return m_document->results().channels; }
  /// Shows the reconstruction from the first \p channels channels (−1: all), computed in the
  /// background.
  void showChannels(int channels);
  /// Completed compressions (each applied result counts once).
  int compressionCount() const { return m_document->results().compressions; }

  // ---- parts -----------------------------------------------------------------------------
  Viewport* viewport() const { return m_viewport; }
  StreamPlayer* streamPlayer() const { return m_player; }
  QUndoStack* undoStack() const { return m_document->undoStack(); }
  /// The document the window shows (dataset, settings, geometry, results, undo stack).
  Document* document() const { return m_document; }
  CompressionPanel* compressionPanel() const { return m_compressionPanel; }
  StreamPanel* streamPanel() const { return m_streamPanel; }
  StatisticsPanel* statisticsPanel() const { return m_statisticsPanel; }
  DatasetPanel* datasetPanel() const { return m_datasetPanel; }
  /// The background computation (its signals: tests, the screenshot mode).
  Computation* computation() const { return m_computation; }
  /// Path (or display name) of the dataset shown; empty if none.
  const QString& currentFile() const { return m_document->datasetName(); }
  /// The text of the status bar's permanent summary (dims, value range, …).
  QString statusSummary() const;
  /// The data probe's text in the status bar.
  QString probeText() const;

  /// Whether errors show a modal message box (default true) and whether closing with unsaved
  /// changes asks (headless runs and tests turn both off and rely on errorReported()).
  void setErrorDialogsEnabled(bool enabled) { m_errorDialogs = enabled; }
  /// Recompress automatically after every change of a compression setting, polyline or ellipse
  /// (default true).
  void setAutoCompress(bool on);
  /// Open every stream at its full resolution (the studio's --full-resolution) instead of
  /// viewing one larger than the screen on a display lattice (stream_view.hpp). Default false.
  /// A grid file larger than the screen is opened the same way (large_grid.hpp): its preview on the
  /// display lattice, then its stream's view once compressed in the background.
  void setFullResolution(bool on) { m_fullResolution = on; }
  /// Whether openFile() reads a grid file on a worker thread (the interactive studio: the GUI
  /// thread never waits for a read) and shows it when read; default false (tests, headless runs:
  /// openFile() returns with the dataset shown). Errors are then reported when the read ends.
  void setBackgroundOpen(bool on) { m_backgroundOpen = on; }
  /// True while a background read of openFile() runs.
  bool opening() const;
  /// A stream opened for viewing shows \p channels channels at once (the screenshot's
  /// --channels K); 0 (default): it is refined channel by channel.
  void setOpenChannels(int channels);

  // ---- export ----------------------------------------------------------------------------
  /// A stream viewed at screen resolution: its mesh (Computation::FullExport::Mesh) or grid of
  /// every sample written to \p path in the background, with a progress dialog and Cancel.
  void exportFullResolution(Computation::FullExport what, const QString& path);
  /// Writes the compressed stream (.swv) to \p path. Throws FileError.
  void exportStream(const QString& path) const;
  /// Writes the reconstruction shown to \p path (GeoTIFF, NIfTI, … by extension; io::writeGrid).
  void exportReconstruction(const QString& path) const;
  /// Writes the mesh shown (adaptive terrain mesh or isosurface) with the isolines, in world
  /// coordinates, to \p path: `.vtu` (mesh::writeVtu), anything else OBJ (mesh::writeObj).
  /// Throws FileError / InvalidArgument (nothing to write).
  void exportMesh(const QString& path) const;
  /// Writes the interior volume's tetrahedra (unclipped) in world coordinates to \p path as
  /// `.vtu` (mesh::writeVtu). Throws FileError / InvalidArgument (no interior volume).
  void exportInteriorVolume(const QString& path) const;
  /// Writes the isolines as OBJ `l` polylines (mesh::writeObj). Throws like exportMesh.
  void exportIsolines(const QString& path) const;

public slots:
  /// Asks for a grid, stream or project and opens it.
  void showOpenDialog();
  /// Asks for a file name and saves the project there.
  bool saveAs();
  /// Asks for a file name and saves the viewport as PNG (F12).
  void saveScreenshotDialog();

signals:
  /// A dataset from \p path is now shown.
  void fileOpened(const QString& path);
  /// A project was loaded or saved (\p path).
  void projectChanged(const QString& path);
  /// An action failed; \p message names the file and the problem.
  void errorReported(const QString& message);
  /// A compression finished and its stream and report are current.
  void compressionFinished();
  /// The reconstruction shown changed (after a compression or an arriving channel).
  void reconstructionShown(int channels);

protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void createDocks();
  void createMenus();
  void createToolBar();
  /// The geometry saved on the last close, else 85 % of the available screen, centred.
  void restoreWindowGeometry();
  /// Brings the left dock's tab that fits \p dataset's kind to the front (Slice for volumes,
  /// Compression otherwise).
  void showPanelFor(const grid::Grid* dataset);
  void connectDocument();
  void connectComputation();
  void connectViewport();
  void connectPlayer();
  void updateStatus();
  void updateTitle();
  void scaleExaggeration(double factor);
  void reportError(const QString& title, const QString& message);
  bool maybeSave();
  void markModified();
  void setDataset(std::shared_ptr<const grid::Grid> grid, const QString& path,
                  std::shared_ptr<const std::vector<std::uint8_t>> stream, std::optional<StreamView> view = std::nullopt,
                  std::optional<LargeGridSource> large = std::nullopt);
  /// Reads a grid, or a .swv stream (then \p stream holds its bytes and the grid is its full
  /// decode, or with \p view its first channel on the display lattice); a grid file larger than
  /// the screen as its preview, with \p large set. Throws FileError.
  std::shared_ptr<const grid::Grid> readDataset(const QString& path, std::shared_ptr<const std::vector<std::uint8_t>>& stream,
                                                std::optional<StreamView>& view, std::optional<LargeGridSource>& large) const;
  /// The viewport's longer side in device pixels (what a display lattice is chosen for).
  int viewportPixels() const;
  /// A viewed terrain stream: asks for a finer patch of what the viewport shows when it is zoomed
  /// in (detailLattice), or removes the patch when the view needs none.
  void refreshDetail();
  std::optional<std::pair<app::ViewLattice, int>> m_detailAsked; ///< the patch's lattice and channels
  /// openFile() of a grid file on a worker thread (setBackgroundOpen).
  void openInBackground(const QString& path);
  /// A panel was edited: its settings go to the document (the computation follows).
  void panelEdited();
  /// Frame and value range the viewport draws the dataset's reconstructions in.
  DrawTarget drawTarget() const;
  /// For a stream opened by URL with a region placed: asks its server for the region's stream
  /// (GET /roi/NAME?…, `splinewave serve`) and plays that; false if the dataset is not remote.
  bool requestServerRoi();
  void addRecent(const QString& key, const QString& path);
  void rebuildRecentMenus();

  // The document: every piece of state the window shows.
  Document* m_document = nullptr;
  // Widgets and parts.
  Viewport* m_viewport = nullptr;
  QLabel* m_summary = nullptr;
  QLabel* m_probe = nullptr;
  QActionGroup* m_tools = nullptr;
  QMenu* m_recentFiles = nullptr;
  QMenu* m_recentProjects = nullptr;
  DatasetPanel* m_datasetPanel = nullptr;
  CompressionPanel* m_compressionPanel = nullptr;
  ReconstructionPanel* m_reconstructionPanel = nullptr;
  ImplicitPanel* m_implicitPanel = nullptr;
  SlicePanel* m_slicePanel = nullptr;
  StreamPanel* m_streamPanel = nullptr;
  StatisticsPanel* m_statisticsPanel = nullptr;
  StreamPlayer* m_player = nullptr;
  // The background work (compression, reconstruction) and the network player.
  Computation* m_computation = nullptr;
  NetworkStreamPlayer* m_network = nullptr; ///< created by the first openUrl()
  // The file and the window's behaviour.
  QString m_projectPath;
  bool m_errorDialogs = true;
  bool m_fullResolution = false;
  bool m_backgroundOpen = false;
  LatestJob* m_openJob = nullptr; ///< setBackgroundOpen(): the read of the file being opened
  bool m_fitDocks = false; ///< narrow the docks on the first show (no saved geometry)
};

} // namespace splinewave::ui
