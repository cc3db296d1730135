// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio's main window: docks, menus, tool bar, files and projects, status bar.
#include "splinewave/ui/main_window.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/dicom_series.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/mesh/mesh_format.hpp"
#include "splinewave/mesh/vtu_writer.hpp"
#include "splinewave/mesh/world_transform.hpp"
#include "splinewave/parametric/surface_insertion.hpp"
#include "splinewave/app/source.hpp"
#include "splinewave/stream/component_bundle.hpp"
#include "splinewave/stream/stream_decoder.hpp"
#include "splinewave/ui/color_map.hpp"
#include "splinewave/ui/computation.hpp"
#include "splinewave/ui/draw_target.hpp"
#include "splinewave/ui/document.hpp"
#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/latest_job.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/parametric_stream.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/stream_player.hpp"
#include "splinewave/ui/network_stream_player.hpp"
#include "splinewave/net/remote_stream.hpp"
#include "splinewave/ui/terrain_reconstruction.hpp"
#include "splinewave/ui/viewport.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QProgressDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGuiApplication>
#include <QInputDialog>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSaveFile>
#include <QScreen>
#include <QStyle>
#include <QTabBar>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

#include <exception>

namespace splinewave::ui {

namespace {

/// Shows the wait cursor for the lifetime of the object.
class WaitCursor {
public:
  WaitCursor() { QGuiApplication::setOverrideCursor(Qt::WaitCursor); }
  ~WaitCursor() { QGuiApplication::restoreOverrideCursor(); }
  WaitCursor(const WaitCursor&) = delete;
  WaitCursor& operator=(const WaitCursor&) = delete;
};

/// Number for the status bar: up to 6 significant digits.
QString number(double value) { return QString::number(value, 'g', 6); }

constexpr int kMaxRecent = 8;
/// QSettings key of the window geometry saved on close.
constexpr const char* kGeometryKey = "window/geometry";

bool isProjectFile(const QString& path) { return path.endsWith(".swproj", Qt::CaseInsensitive); }
bool isStreamFile(const QString& path) { return path.endsWith(".swv", Qt::CaseInsensitive); }

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  m_document = new Document(this);
  m_viewport = new Viewport(this);
  m_viewport->setDocument(m_document);
  setCentralWidget(m_viewport);
  m_player = new StreamPlayer(this);
  m_computation = new Computation(m_document, [this] { return drawTarget(); }, this);
  m_openJob = new LatestJob(this);

  m_probe = new QLabel(this);
  m_probe->setMinimumWidth(260);
  statusBar()->addWidget(m_probe);
  m_summary = new QLabel(this);
  statusBar()->addPermanentWidget(m_summary, 1);
  createDocks();
  createMenus();
  createToolBar();
  connectDocument();
  connectComputation();
  connectViewport();
  connectPlayer();
  connect(m_viewport, &Viewport::sceneChanged, this, &MainWindow::updateStatus);
  connect(m_viewport, &Viewport::renderFailed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("OpenGL unavailable: %1").arg(message));
  });
  setAcceptDrops(true);
  for (SettingsPanel* panel : std::initializer_list<SettingsPanel*>{
           m_compressionPanel, m_reconstructionPanel, m_implicitPanel, m_slicePanel, m_streamPanel})
    panel->load(m_document->project());
  m_reconstructionPanel->setNote(tr("Adaptive quadtree / octree point insertion (paper §4); "
                                    "progressive refines with every arriving channel, "
                                    "ε(s) = ε0·e^(M−s)."));
  m_implicitPanel->setNote(tr("Edge crossings are found on the continuous B-spline (or linearly, "
                              "for comparison); interior means f > τ."));
  updateTitle();
  updateStatus();
  restoreWindowGeometry();
  showPanelFor(nullptr);
  m_viewport->setFocus();
}

void MainWindow::restoreWindowGeometry() {
  // The last geometry (saved on close), else most of the screen, the viewport taking most of it.
  if (restoreGeometry(QSettings().value(kGeometryKey).toByteArray())) return;
  const QScreen* s = screen() ? screen() : QGuiApplication::primaryScreen();
  if (!s) return;
  const QRect available = s->availableGeometry();
  const QSize size(int(available.width() * 0.85), int(available.height() * 0.85));
  setGeometry(QStyle::alignedRect(Qt::LeftToRight, Qt::AlignCenter, size, available));
  m_fitDocks = true; // on the first show, once the layout has its size
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // The dock tabs keep their whole titles (scroll buttons when they do not fit).
  for (QTabBar* bar : findChildren<QTabBar*>()) {
    bar->setElideMode(Qt::ElideNone);
    bar->setUsesScrollButtons(true);
  }
  if (!m_fitDocks) return;
  m_fitDocks = false;
  // Docks at most a fifth of the width each side (their contents allowing): the viewport gets
  // the rest, some 60 % or more.
  const int side = std::max(240, width() / 5);
  auto* left = findChild<QDockWidget*>("compressionDock");
  auto* right = findChild<QDockWidget*>("statisticsDock");
  if (left && right) resizeDocks({left, right}, {side, side}, Qt::Horizontal);
}

void MainWindow::showPanelFor(const grid::Grid* dataset) {
  // Slices are for volumes; everything else starts at its compression settings.
  const bool volume = dataset && displayRank(*dataset) == 3 && !isParametricSurface(*dataset);
  if (auto* dock = findChild<QDockWidget*>(volume ? "sliceDock" : "compressionDock")) dock->raise();
}

MainWindow::~MainWindow() {
  m_player->pause();
  m_computation->cancelAll();
}

void MainWindow::createDocks() {
  m_datasetPanel = new DatasetPanel(this);
  m_compressionPanel = new CompressionPanel(this);
  m_reconstructionPanel = new ReconstructionPanel(this);
  m_implicitPanel = new ImplicitPanel(this);
  m_slicePanel = new SlicePanel(this);
  m_streamPanel = new StreamPanel(this);
  m_statisticsPanel = new StatisticsPanel(this);
  struct Dock {
    QWidget* widget;
    const char* title;
    const char* name;
    Qt::DockWidgetArea area;
  };
  const Dock docks[] = {
      {m_datasetPanel, "Dataset", "dataset", Qt::LeftDockWidgetArea},
      {m_compressionPanel, "Compression", "compression", Qt::LeftDockWidgetArea},
      {m_reconstructionPanel, "Reconstruction", "reconstruction", Qt::LeftDockWidgetArea},
      {m_implicitPanel, "Implicit", "implicit", Qt::LeftDockWidgetArea},
      {m_slicePanel, "Slice", "slice", Qt::LeftDockWidgetArea},
      {m_streamPanel, "Stream", "stream", Qt::RightDockWidgetArea},
      {m_statisticsPanel, "Statistics", "statistics", Qt::RightDockWidgetArea},
  };
  QDockWidget* previousLeft = nullptr;
  for (const Dock& d : docks) {
    // Narrow docks put a long field under its label rather than widening the dock (and
    // narrowing the viewport).
    for (QFormLayout* form : d.widget->findChildren<QFormLayout*>()) form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    auto* dock = new QDockWidget(tr(d.title), this);
    dock->setObjectName(QString(d.name) + "Dock");
    dock->setWidget(d.widget);
    addDockWidget(d.area, dock);
    // Left: Dataset and Compression stacked, Reconstruction and Implicit tabbed behind them.
    if (d.area == Qt::LeftDockWidgetArea) {
      if (previousLeft && (d.widget == m_reconstructionPanel || d.widget == m_implicitPanel ||
                           d.widget == m_slicePanel))
        tabifyDockWidget(previousLeft, dock);
      else
        previousLeft = dock;
    }
  }
  for (SettingsPanel* panel : std::initializer_list<SettingsPanel*>{m_compressionPanel, m_streamPanel,
                                                                    m_reconstructionPanel, m_implicitPanel,
                                                                    m_slicePanel})
    connect(panel, &SettingsPanel::edited, this, &MainWindow::panelEdited);
  connect(m_compressionPanel, &CompressionPanel::compressRequested, this, &MainWindow::requestCompression);
  connect(m_compressionPanel, &CompressionPanel::cancelRequested, this, &MainWindow::cancelCompression);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open…"), this, &MainWindow::showOpenDialog);
  file->addAction(tr("Open &URL…"), this, &MainWindow::showOpenUrlDialog);
  open->setShortcut(QKeySequence::Open);
  file->addAction(tr("Open &Folder (DICOM Series)…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open DICOM Series Folder"),
                                                          QFileInfo(currentFile()).absolutePath());
    if (!dir.isEmpty()) openFile(dir);
  });
  m_recentFiles = file->addMenu(tr("Open &Recent"));
  m_recentProjects = file->addMenu(tr("Recent &Projects"));
  file->addSeparator();
  QAction* saveAction = file->addAction(tr("&Save Project"), this, &MainWindow::save);
  saveAction->setShortcut(QKeySequence::Save);
  QAction* saveAsAction = file->addAction(tr("Save Project &As…"), this, &MainWindow::saveAs);
  saveAsAction->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  QMenu* exportMenu = file->addMenu(tr("&Export"));
  exportMenu->addAction(tr("Compressed &Stream (.swv)…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Stream"), {}, tr("Streams (*.swv)"));
    if (path.isEmpty()) return;
    try {
      exportStream(path);
    } catch (const std::exception& e) {
      reportError(tr("Export Failed"), QString::fromStdString(e.what()));
    }
  });
  exportMenu->addAction(tr("&Decompressed Grid (GeoTIFF, NIfTI, NRRD, MetaImage, raw)…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Decompressed Grid"), {},
        tr("Grids (*.tif *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd *.raw *.asc)"));
    if (path.isEmpty()) return;
    if (m_document->streamView()) { // viewed at screen resolution: decode every sample for the file
      exportFullResolution(Computation::FullExport::Grid, path);
      return;
    }
    try {
      exportReconstruction(path);
    } catch (const std::exception& e) {
      reportError(tr("Export Failed"), QString::fromStdString(e.what()));
    }
  });
  auto exportTo = [this](const QString& title, const QString& filter, auto write) {
    const QString path = QFileDialog::getSaveFileName(this, title, {}, filter);
    if (path.isEmpty()) return;
    try {
      write(path);
    } catch (const std::exception& e) {
      reportError(tr("Export Failed"), QString::fromStdString(e.what()));
    }
  };
  exportMenu->addAction(tr("&Mesh (OBJ, VTU, VTP, PLY, STL)…"), this, [this, exportTo] {
    exportTo(tr("Export Mesh"), tr("Meshes (*.obj *.vtu *.vtp *.ply *.stl)"), [this](const QString& p) {
      if (m_document->streamView()) exportFullResolution(Computation::FullExport::Mesh, p); // every sample
      else exportMesh(p);
    });
  });
  exportMenu->addAction(tr("Interior &Volume Tetrahedra (VTU)…"), this, [this, exportTo] {
    exportTo(tr("Export Interior Volume"), tr("VTK unstructured grid (*.vtu)"),
             [this](const QString& p) { exportInteriorVolume(p); });
  });
  exportMenu->addAction(tr("&Isolines (OBJ, VTU, VTP)…"), this, [this, exportTo] {
    exportTo(tr("Export Isolines"), tr("Polylines (*.obj *.vtu *.vtp)"), [this](const QString& p) { exportIsolines(p); });
  });
  QAction* shot = exportMenu->addAction(tr("Viewport &Image (PNG)…"), this, &MainWindow::saveScreenshotDialog);
  shot->setShortcut(QKeySequence(Qt::Key_F12));
  addAction(shot); // F12 works wherever the focus is
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QAction* action : m_viewport->viewActions()) view->addAction(action);
  view->addSeparator();
  QAction* more = view->addAction(tr("&Increase Vertical Exaggeration"), this,
                                  [this] { scaleExaggeration(2.0); });
  more->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Up));
  QAction* less = view->addAction(tr("&Decrease Vertical Exaggeration"), this,
                                  [this] { scaleExaggeration(0.5); });
  less->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Down));
  view->addSeparator();
  struct Toggle {
    const char* text;
    bool ViewOptions::*field;
  };
  const Toggle toggles[] = {{"Show &Reconstruction (else the original)", &ViewOptions::showReconstruction},
                            {"Show Iso&lines", &ViewOptions::showIsolines},
                            {"Show &Constraint Polylines", &ViewOptions::showConstraints},
                            {"Show Local-Oracle &Ellipses", &ViewOptions::showRegions},
                            {"Show Colour &Bar", &ViewOptions::colorBar}};
  for (const Toggle& t : toggles) {
    QAction* a = view->addAction(tr(t.text));
    a->setCheckable(true);
    a->setChecked(m_document->view().*(t.field));
    connect(a, &QAction::toggled, this, [this, field = t.field](bool on) {
      if (m_document->view().*field == on) return;
      ViewOptions v = m_document->view();
      v.*field = on;
      m_document->setView(v);
      markModified();
    });
    connect(m_document, &Document::viewChanged, a, [this, a, field = t.field] { a->setChecked(m_document->view().*field); });
  }
  QMenu* maps = view->addMenu(tr("Colour &Map"));
  auto* mapGroup = new QActionGroup(maps);
  const std::pair<const char*, const char*> mapTitles[] = {{"terrain", "&Terrain"},
                                                           {"bathymetry", "&Bathymetry (sea level at 0)"},
                                                           {"grey", "&Grey"},
                                                           {"viridis", "&Viridis (perceptually uniform)"}};
  for (const auto& [name, title] : mapTitles) {
    QAction* a = maps->addAction(tr(title));
    a->setCheckable(true);
    a->setData(QString(name));
    a->setObjectName(QString("colorMap_") + name);
    a->setChecked(m_document->view().colorMap == name);
    mapGroup->addAction(a);
    connect(a, &QAction::triggered, this, [this, map = QString(name)] { setColorMap(map); });
    connect(m_document, &Document::viewChanged, a, [this, a] { a->setChecked(m_document->view().colorMap == a->data().toString()); });
  }
  view->addSeparator();
  QMenu* panels = view->addMenu(tr("&Panels"));
  for (QDockWidget* dock : findChildren<QDockWidget*>()) panels->addAction(dock->toggleViewAction());
  rebuildRecentMenus();
}

void MainWindow::createToolBar() {
  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName("toolsToolBar");
  m_tools = new QActionGroup(this);
  struct Tool {
    const char* text;
    Viewport::Tool tool;
    QKeySequence key;
  };
  const Tool tools[] = {{"Navigate", Viewport::Tool::Navigate, QKeySequence(Qt::Key_N)},
                        {"Draw Polyline", Viewport::Tool::Polyline, QKeySequence(Qt::Key_P)},
                        {"Place Ellipse", Viewport::Tool::Ellipse, QKeySequence(Qt::Key_O)}};
  for (const Tool& t : tools) {
    QAction* a = bar->addAction(tr(t.text));
    a->setCheckable(true);
    a->setShortcut(t.key);
    a->setChecked(t.tool == Viewport::Tool::Navigate);
    m_tools->addAction(a);
    connect(a, &QAction::triggered, this, [this, tool = t.tool] { m_viewport->setTool(tool); });
  }
  bar->addSeparator();
  bar->addAction(undoStack()->createUndoAction(bar, tr("Undo")));
  bar->addAction(undoStack()->createRedoAction(bar, tr("Redo")));
}

// ---- files --------------------------------------------------------------------------------

void MainWindow::showOpenDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open"), QFileInfo(currentFile()).absolutePath(),
      tr("Projects, grids and streams (*.swproj *.swv *.tif *.tiff *.nii *.nii.gz *.nrrd *.nhdr *.mha *.mhd "
         "*.dcm *.raw *.json *.asc *.hgt *.img *.dem);;All files (*)"));
  if (!path.isEmpty()) openFile(path);
}

int MainWindow::viewportPixels() const {
  return int(std::max(m_viewport->width(), m_viewport->height()) * m_viewport->devicePixelRatioF());
}

std::shared_ptr<const grid::Grid> MainWindow::readDataset(const QString& path,
                                                          std::shared_ptr<const std::vector<std::uint8_t>>& stream,
                                                          std::optional<StreamView>& view,
                                                          std::optional<LargeGridSource>& large) const {
  WaitCursor wait;
  const std::string file = path.toStdString();
  // A stream larger than the screen: its first channel on the display lattice, the rest refined
  // in the background (stream_view.hpp); else its full decode.
  const int screen = viewportPixels();
  auto decodeStream = [&](std::shared_ptr<const std::vector<std::uint8_t>> bytes) -> std::shared_ptr<const grid::Grid> {
    stream = bytes;
    std::shared_ptr<const grid::Grid> first;
    if (!m_fullResolution && (view = openStreamView(bytes, file, screen, first))) return first;
    return std::make_shared<const grid::Grid>(stream::decodeGrid(*bytes, file, 0));
  };
  if (net::isUrl(file)) // all at once (the screenshot mode, projects); openUrl() plays it as it arrives
    return decodeStream(std::make_shared<const std::vector<std::uint8_t>>(net::readStream(file, 0)));
  if (!isStreamFile(path)) {
    // A grid larger than the screen: its preview, then compressed whole in the background (large_grid.hpp).
    try {
      return readForDisplay(file, {}, screen, m_fullResolution, large);
    } catch (const io::SeveralDicomSeries& e) { // a DICOM folder of several series: ask which
      QStringList uids;
      for (const std::string& uid : e.uids()) uids << QString::fromStdString(uid);
      bool ok = false;
      const QString uid = QInputDialog::getItem(
          QApplication::activeWindow(), QCoreApplication::translate("MainWindow", "Choose a DICOM Series"),
          QString::fromStdString(e.what()), uids, 0, false, &ok);
      if (!ok) throw;
      return readForDisplay(file, {uid.toStdString()}, screen, m_fullResolution, large);
    }
  }
  QFile in(path);
  if (!in.open(QIODevice::ReadOnly)) throw FileError(file, in.errorString().toStdString());
  const QByteArray bytes = in.readAll();
  auto data = std::make_shared<std::vector<std::uint8_t>>(bytes.begin(), bytes.end());
  if (stream::isComponentBundle(*data)) // a parametric surface's x, y, z streams: its surface, compressed anew
    return std::make_shared<const grid::Grid>(app::surfaceSource(*data, 0, file).samples);
  return decodeStream(std::move(data));
}

void MainWindow::loadFile(const QString& path) {
  const std::string file = path.toStdString();
  std::shared_ptr<const std::vector<std::uint8_t>> stream;
  std::optional<StreamView> view;
  std::optional<LargeGridSource> large;
  auto grid = readDataset(path, stream, view, large);
  try {
    setDataset(std::move(grid), path, std::move(stream), std::move(view), std::move(large));
  } catch (const FileError&) {
    throw;
  } catch (const Error& e) {
    throw FileError(file, e.what()); // name the file for what the viewport rejects
  }
}

bool MainWindow::opening() const { return m_openJob->busy(); }

void MainWindow::openInBackground(const QString& path) {
  statusBar()->showMessage(tr("Reading %1…").arg(path));
  m_openJob->submit(
      [this, path, screen = viewportPixels(), full = m_fullResolution]() -> LatestJob::Apply {
        std::optional<LargeGridSource> large;
        auto grid = readForDisplay(path.toStdString(), {}, screen, full, large);
        return [this, path, grid, large] {
          try {
            setDataset(grid, path, nullptr, std::nullopt, large);
            addRecent("recentFiles", path);
            statusBar()->clearMessage();
          } catch (const std::exception& e) {
            QString message = QString::fromStdString(e.what());
            if (!message.contains(path)) message = path + ": " + message;
            reportError(tr("Cannot Open File"), message);
          }
        };
      },
      [this, path](const QString& error) {
        statusBar()->clearMessage();
        reportError(tr("Cannot Open File"), error.contains(path) ? error : path + ": " + error);
      });
}

bool MainWindow::openFile(const QString& path) {
  if (net::isUrl(path.toStdString())) {
    openUrl(path);
    return true;
  }
  if (m_network) m_network->cancel(); // a file opened meanwhile wins over a stream still arriving
  m_openJob->cancel();                // and over a file still being read
  m_player->blockSignals(false);
  if (isProjectFile(path)) return openProject(path);
  const QFileInfo info(path);
  if (m_backgroundOpen && info.isFile() && !isStreamFile(path) && !path.endsWith(".dcm", Qt::CaseInsensitive)) {
    openInBackground(path); // DICOM folders may ask which series: read here
    return true;
  }
  try {
    loadFile(path);
    addRecent("recentFiles", path);
    return true;
  } catch (const std::bad_alloc&) {
    reportError(tr("Cannot Open File"), tr("%1: not enough memory to load this grid.").arg(path));
  } catch (const std::exception& e) {
    // splinewave::Error and anything else the readers let through: never crash on a file.
    QString message = QString::fromStdString(e.what());
    if (!message.contains(path)) message = path + ": " + message;
    reportError(tr("Cannot Open File"), message);
  }
  return false;
}

void MainWindow::setGrid(std::shared_ptr<const grid::Grid> grid, const QString& displayName) {
  setDataset(std::move(grid), displayName, nullptr);
}

void MainWindow::setDataset(std::shared_ptr<const grid::Grid> grid, const QString& path,
                            std::shared_ptr<const std::vector<std::uint8_t>> stream, std::optional<StreamView> view,
                            std::optional<LargeGridSource> large) {
  // A parametric surface (dims {nu, nv, 3}, components x, y, z; paper §4.3, Fig. 17) is shown as
  // the core's adaptive surface mesh with its wireframe, then compressed as three coordinate
  // streams (parametric_stream.hpp) and played channel by channel.
  std::shared_ptr<const mesh::TriMesh> surface;
  if (isParametricSurface(*grid)) {
    surface = surfaceMesh(*grid, m_document->project().reconstruction.epsilon0);
  }
  m_detailAsked.reset(); // a zoomed-in patch belongs to the stream it was evaluated from
  m_viewport->setDetailPatch(nullptr, {});
  // A large grid's view replacing its preview (or a recompression's): the same data, the same camera.
  const bool sameData = large && m_document->largeGrid() && m_document->largeGrid()->path == large->path &&
                        m_document->datasetName() == path;
  m_viewport->setGrid(grid, !sameData, surface); // throws before changing anything
  if (surface) m_viewport->setWireframe(true);
  m_player->pause();
  m_viewport->setValueRange(view ? view->range : grid->valueRange()); // a viewed stream: the data's, not channel 1's
  if (displayRank(*grid) == 2)
    m_viewport->setVerticalExaggeration(view ? defaultExaggeration(*grid, view->range) : m_viewport->verticalExaggeration());
  m_statisticsPanel->setMethodTriangles(std::nullopt);
  m_statisticsPanel->clearPlot();
  const bool viewed = view.has_value();
  m_document->setDataset(grid, path, stream, std::move(view), std::move(large)); // the viewport and the computation follow
  if (stream && !m_document->largeGrid() && !net::isUrl(path.toStdString())) // a remote stream's arrive last (finished)
    if (const QString problem = m_document->readStreamConstraints(); !problem.isEmpty()) {
      statusBar()->showMessage(tr("Constraint polylines not shown: %1").arg(problem), 15000);
      emit errorReported(tr("Constraint polylines not shown: %1").arg(problem));
    }
  if (surface) {
    DerivedResults r = m_document->results();
    r.mesh = surface; // drawn until the first compression
    r.terrain.reset();
    m_document->setResults(std::move(r));
  }
  m_datasetPanel->setDataset(grid.get(), path);
  m_slicePanel->setDims(displayRank(*grid) == 3 ? grid->dims : std::vector<std::size_t>{});
  m_slicePanel->load(m_document->project());
  m_player->setIndexOnly(viewed); // a viewed stream is decoded by the background jobs, not here
  m_player->setStream(stream);
  if (stream && !viewed) {
    DerivedResults r = m_document->results();
    r.channels = int(m_player->channelCount());
    m_document->setResults(std::move(r));
  }
  showPanelFor(grid.get());
  updateTitle();
  updateStatus();
  emit fileOpened(path);
}

// ---- projects -----------------------------------------------------------------------------

Project MainWindow::project() const {
  Project p = m_document->projectInGridSamples(); // saved in the grid's samples, whatever lattice shows it
  p.camera = m_viewport->cameraState();
  if (dataset() && displayRank(*dataset()) == 2) p.view.exaggeration = m_viewport->verticalExaggeration();
  return p;
}

void MainWindow::setProject(const Project& project) {
  m_document->setProject(project); // the viewport, the menus and the computation follow
  for (SettingsPanel* panel : std::initializer_list<SettingsPanel*>{
           m_compressionPanel, m_reconstructionPanel, m_implicitPanel, m_slicePanel, m_streamPanel})
    panel->load(m_document->project());
  m_player->setBandwidth(project.stream.bandwidthKBps);
  if (project.view.exaggeration > 0 && dataset() && displayRank(*dataset()) == 2)
    m_viewport->setVerticalExaggeration(project.view.exaggeration);
  if (project.camera.valid) m_viewport->setCameraState(project.camera);
  markModified();
  emit projectChanged(m_projectPath);
}

void MainWindow::loadProject(const QString& path) {
  Project loaded = ui::loadProject(path); // throws; nothing changed yet
  std::shared_ptr<const grid::Grid> grid;
  std::shared_ptr<const std::vector<std::uint8_t>> stream;
  std::optional<StreamView> view;
  std::optional<LargeGridSource> large;
  if (!loaded.datasetPath.isEmpty()) grid = readDataset(loaded.datasetPath, stream, view, large);
  if (const app::ViewLattice* lattice = large ? &large->lattice : view ? &view->lattice : nullptr) {
    std::vector<double> inverse; // the geometry is saved in the grid's samples, drawn on the lattice
    for (double s : lattice->step) inverse.push_back(1.0 / s);
    loaded = scaledGeometry(loaded, inverse);
  }
  undoStack()->clear();
  if (grid) {
    Project first = m_document->project(); // so the first compression already uses them
    first.constraints = loaded.constraints;
    first.regions = loaded.regions;
    first.compression = loaded.compression;
    m_document->setProject(first);
    setDataset(grid, loaded.datasetPath, stream, std::move(view), std::move(large));
  }
  setProject(loaded);
  m_document->setDatasetPath(loaded.datasetPath);
  m_projectPath = QFileInfo(path).absoluteFilePath();
  m_document->setModified(false);
  updateTitle();
  addRecent("recentProjects", m_projectPath);
  emit projectChanged(m_projectPath);
}

bool MainWindow::openProject(const QString& path) {
  if (!maybeSave()) return false;
  try {
    loadProject(path);
    return true;
  } catch (const std::exception& e) {
    QString message = QString::fromStdString(e.what());
    if (!message.contains(path)) message = path + ": " + message;
    reportError(tr("Cannot Open Project"), message);
  }
  return false;
}

void MainWindow::saveProjectAs(const QString& path) {
  const Project saved = project();
  ui::saveProject(saved, path);
  m_document->setCamera(saved.camera);
  m_projectPath = QFileInfo(path).absoluteFilePath();
  m_document->setModified(false);
  undoStack()->setClean();
  updateTitle();
  addRecent("recentProjects", m_projectPath);
  emit projectChanged(m_projectPath);
}

bool MainWindow::save() {
  if (m_projectPath.isEmpty()) return saveAs();
  try {
    saveProjectAs(m_projectPath);
    statusBar()->showMessage(tr("Saved %1").arg(m_projectPath), 4000);
    return true;
  } catch (const std::exception& e) {
    reportError(tr("Cannot Save Project"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::saveAs() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), m_projectPath,
                                              tr("Splinewave projects (*.swproj)"));
  if (path.isEmpty()) return false;
  if (!isProjectFile(path)) path += ".swproj";
  m_projectPath = path;
  return save();
}

bool MainWindow::maybeSave() {
  if (!isModified() || !m_errorDialogs) return true;
  const auto answer = QMessageBox::warning(
      this, tr("Unsaved Changes"),
      tr("The project %1 has unsaved changes. Save them?")
          .arg(m_projectPath.isEmpty() ? tr("(untitled)") : QFileInfo(m_projectPath).fileName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return save();
  return answer == QMessageBox::Discard;
}

void MainWindow::markModified() { m_document->setModified(true); }

void MainWindow::updateTitle() {
  const QString& file = currentFile();
  QString name = m_projectPath.isEmpty() ? (file.isEmpty() ? QString() : QFileInfo(file).fileName())
                                         : QFileInfo(m_projectPath).fileName();
  if (name.isEmpty()) {
    setWindowTitle(tr("Splinewave Studio"));
    return;
  }
  if (!m_projectPath.isEmpty() && !file.isEmpty())
    name += " (" + QFileInfo(file).fileName() + ")";
  setWindowTitle(tr("%1%2 — Splinewave Studio").arg(name, isModified() ? "*" : ""));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  QSettings().setValue(kGeometryKey, saveGeometry());
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile()) return;
  event->acceptProposedAction();
  const QString path = urls.front().toLocalFile();
  QTimer::singleShot(0, this, [this, path] { openFile(path); }); // not inside the drop
}

void MainWindow::addRecent(const QString& key, const QString& path) {
  QSettings settings;
  QStringList list = settings.value(key).toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  list.removeAll(absolute);
  list.prepend(absolute);
  while (list.size() > kMaxRecent) list.removeLast();
  settings.setValue(key, list);
  rebuildRecentMenus();
}

void MainWindow::rebuildRecentMenus() {
  QSettings settings;
  for (auto [menu, key] : {std::pair{m_recentFiles, "recentFiles"}, {m_recentProjects, "recentProjects"}}) {
    menu->clear();
    const QStringList list = settings.value(key).toStringList();
    for (const QString& path : list)
      menu->addAction(QFileInfo(path).fileName(), this, [this, path] { openFile(path); })->setToolTip(path);
    menu->setEnabled(!list.isEmpty());
  }
}

// ---- export -------------------------------------------------------------------------------

void MainWindow::exportStream(const QString& path) const {
  const auto& stream = compressedStream();
  if (!stream) throw FileError(path.toStdString(), "nothing compressed yet");
  // A parametric surface: its three coordinate streams as one component bundle (as `compress` writes).
  const std::vector<std::uint8_t> bytes = parametricStreams() ? app::bundleSurface(*parametricStreams()) : *stream;
  QSaveFile out(path);
  if (!out.open(QIODevice::WriteOnly) ||
      out.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size())) != qint64(bytes.size()) ||
      !out.commit())
    throw FileError(path.toStdString(), out.errorString().toStdString());
}

void MainWindow::exportReconstruction(const QString& path) const {
  if (!reconstruction()) throw FileError(path.toStdString(), "no reconstruction to export");
  io::writeGrid(*reconstruction(), path.toStdString());
}

void MainWindow::exportMesh(const QString& path) const {
  if (!dataset()) throw FileError(path.toStdString(), "no dataset");
  // PLY and STL hold triangles only: the isolines go into the other formats (and Export ▸ Isolines).
  const auto format = mesh::meshFormatOf(path.toStdString());
  std::span<const mesh::Polyline3> lines = isolines();
  if (format == mesh::MeshFormat::Ply || format == mesh::MeshFormat::Stl) lines = {};
  mesh::writeMesh(path.toStdString(), {reconstructionMesh().get(), nullptr, lines, {}},
                  mesh::WorldTransform::forGrid(*dataset()));
}

void MainWindow::exportFullResolution(Computation::FullExport what, const QString& path) {
  // In the background with a progress dialog; Cancel discards it and writes nothing.
  auto* progress = new QProgressDialog(what == Computation::FullExport::Mesh
                                           ? tr("Meshing every sample of %1…").arg(currentFile())
                                           : tr("Decoding every sample of %1…").arg(currentFile()),
                                       tr("Cancel"), 0, 0, this);
  progress->setWindowTitle(tr("Full-Resolution Export"));
  progress->setAttribute(Qt::WA_DeleteOnClose);
  progress->setMinimumDuration(300);
  auto done = std::make_shared<QMetaObject::Connection[2]>();
  auto finish = [progress, done] {
    QObject::disconnect(done[0]);
    QObject::disconnect(done[1]);
    progress->close();
  };
  done[0] = connect(m_computation, &Computation::exportFinished, this, [this, finish](const QString& message) {
    finish();
    statusBar()->showMessage(message, 8000);
  });
  done[1] = connect(m_computation, &Computation::exportFailed, this, [this, finish](const QString& message) {
    finish();
    reportError(tr("Export Failed"), message);
  });
  connect(progress, &QProgressDialog::canceled, this, [this, finish] {
    m_computation->cancelExport();
    finish();
    statusBar()->showMessage(tr("Export cancelled: nothing written"), 4000);
  });
  m_computation->exportFullResolution(what, path);
}

void MainWindow::exportInteriorVolume(const QString& path) const {
  if (!dataset()) throw FileError(path.toStdString(), "no dataset");
  if (!interiorVolume())
    throw InvalidArgument("no interior volume: tick \"Interior volume\" in the Implicit panel of a volume with an isovalue");
  mesh::VtuContent content;
  content.tetrahedra = interiorVolume().get();
  mesh::writeVtu(path.toStdString(), content, mesh::WorldTransform::forGrid(*dataset()));
}

void MainWindow::exportIsolines(const QString& path) const {
  if (!dataset()) throw FileError(path.toStdString(), "no dataset");
  mesh::writeMesh(path.toStdString(), {nullptr, nullptr, isolines(), {}}, mesh::WorldTransform::forGrid(*dataset()));
}

void MainWindow::saveScreenshotDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save Viewport Image"), "splinewave.png",
                                                    tr("Images (*.png)"));
  if (path.isEmpty()) return;
  try {
    writeScreenshot(m_viewport->grabFramebuffer(), path);
    statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
  } catch (const std::exception& e) {
    reportError(tr("Cannot Save Image"), QString::fromStdString(e.what()));
  }
}

// ---- status -------------------------------------------------------------------------------

void MainWindow::scaleExaggeration(double factor) {
  if (m_viewport->displayMode() != Viewport::DisplayMode::HeightField &&
      m_viewport->displayMode() != Viewport::DisplayMode::Mesh)
    return;
  m_viewport->setVerticalExaggeration(m_viewport->verticalExaggeration() * factor);
  markModified();
}

void MainWindow::setColorMap(const QString& name) {
  if (m_document->view().colorMap == name || !colorMapNames().contains(name)) return;
  ViewOptions v = m_document->view();
  v.colorMap = name;
  m_document->setView(v); // the viewport and the menu follow
  markModified();
}

QString MainWindow::statusSummary() const { return m_summary->text(); }
QString MainWindow::probeText() const { return m_probe->text(); }

void MainWindow::updateStatus() {
  const auto& grid = dataset() ? dataset() : m_viewport->grid();
  if (!grid) {
    m_summary->setText(tr("No grid — File ▸ Open…"));
    return;
  }
  QStringList dims;
  for (std::size_t d : grid->dims) dims << QString::number(d);
  const auto [low, high] = grid->valueRange();
  QStringList parts;
  parts << tr("dims %1").arg(dims.join(" × "))
        << tr("values %1 … %2").arg(number(low), number(high));
  if (grid->hasNoData()) parts << tr("%1 no-data").arg(grid->noDataCount());
  switch (m_viewport->displayMode()) {
  case Viewport::DisplayMode::HeightField:
  case Viewport::DisplayMode::Mesh:
    parts << tr("vertical exaggeration ×%1").arg(number(m_viewport->verticalExaggeration()));
    parts << tr("%1 triangles").arg(m_viewport->triangleCount());
    if (m_viewport->drawingDisplayMesh() && displayRank(*grid) == 3)
      parts << tr("drawn as %1 (display surface on a coarser lattice)").arg(m_viewport->drawnTriangleCount());
    else if (m_viewport->drawingDisplayMesh())
      parts << tr("drawn as %1 (display mesh, error %2 px)")
                   .arg(m_viewport->drawnTriangleCount())
                   .arg(m_viewport->displayErrorPixels(), 0, 'f', 1);
    break;
  case Viewport::DisplayMode::Slice:
    parts << tr("slice %1 = %2 of %3")
                 .arg(QChar("xyz"[m_viewport->sliceAxis()]))
                 .arg(m_viewport->sliceIndex())
                 .arg(grid->dims[std::size_t(m_viewport->sliceAxis())]);
    break;
  case Viewport::DisplayMode::Curve:
    parts << tr("curve of %1 samples").arg(grid->dims[0]);
    if (m_viewport->curveSegmentCount() > 0) parts << tr("%1 adaptive segments").arg(m_viewport->curveSegmentCount());
    break;
  case Viewport::DisplayMode::Empty:
    break;
  }
  if (shownChannels() > 0) parts << tr("%1 channels").arg(shownChannels());
  m_summary->setText(parts.join("   ·   "));
}

void MainWindow::reportError(const QString& title, const QString& message) {
  statusBar()->showMessage(message, 10000);
  emit errorReported(message);
  if (m_errorDialogs) QMessageBox::critical(this, title, message);
}

} // namespace splinewave::ui
