// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio's main window: menus, file opening with error dialogs, status bar.
#include "splinewave/ui/main_window.hpp"

#include "splinewave/error.hpp"
#include "splinewave/io/grid_io.hpp"
#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/viewport.hpp"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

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

} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  m_viewport = new Viewport(this);
  setCentralWidget(m_viewport);
  m_summary = new QLabel(this);
  statusBar()->addPermanentWidget(m_summary, 1);
  createMenus();
  connect(m_viewport, &Viewport::sceneChanged, this, &MainWindow::updateStatus);
  connect(m_viewport, &Viewport::renderFailed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("OpenGL unavailable: %1").arg(message));
  });
  setWindowTitle(tr("Splinewave Studio"));
  updateStatus();
  m_viewport->setFocus();
}

MainWindow::~MainWindow() = default;

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open…"), this, &MainWindow::showOpenDialog);
  open->setShortcut(QKeySequence::Open);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QAction* action : m_viewport->viewActions()) view->addAction(action);
  view->addSeparator();
  QAction* more = view->addAction(tr("&Increase Vertical Exaggeration"), this,
                                  [this] { scaleExaggeration(2.0); });
  more->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Up));
  QAction* less = view->addAction(tr("&Decrease Vertical Exaggeration"), this,
                                  [this] { scaleExaggeration(0.5); });
  less->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Down));
}

void MainWindow::showOpenDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open Grid"), QFileInfo(m_currentFile).absolutePath(),
      tr("Grids (*.tif *.tiff *.nii *.nii.gz *.raw *.json *.asc *.hgt *.img *.dem);;"
         "All files (*)"));
  if (!path.isEmpty()) openFile(path);
}

void MainWindow::loadFile(const QString& path) {
  const std::string file = path.toStdString();
  auto grid = [&] {
    WaitCursor wait;
    return std::make_shared<const grid::Grid>(io::readGrid(file));
  }();
  try {
    setGrid(std::move(grid), path);
  } catch (const FileError&) {
    throw;
  } catch (const Error& e) {
    throw FileError(file, e.what()); // name the file for what the viewport rejects
  }
}

bool MainWindow::openFile(const QString& path) {
  try {
    loadFile(path);
    return true;
  } catch (const std::bad_alloc&) {
    reportError(tr("Cannot Open File"),
                tr("%1: not enough memory to load this grid.").arg(path));
  } catch (const std::exception& e) {
    // splinewave::Error and anything else the readers let through: never crash on a file.
    QString message = QString::fromStdString(e.what());
    if (!message.contains(path)) message = path + ": " + message;
    reportError(tr("Cannot Open File"), message);
  }
  return false;
}

void MainWindow::setGrid(std::shared_ptr<const grid::Grid> grid, const QString& displayName) {
  m_viewport->setGrid(std::move(grid)); // throws before changing anything
  m_currentFile = displayName;
  setWindowTitle(tr("%1 — Splinewave Studio").arg(QFileInfo(displayName).fileName()));
  updateStatus();
  emit fileOpened(displayName);
}

void MainWindow::scaleExaggeration(double factor) {
  if (m_viewport->displayMode() != Viewport::DisplayMode::HeightField) return;
  m_viewport->setVerticalExaggeration(m_viewport->verticalExaggeration() * factor);
}

QString MainWindow::statusSummary() const { return m_summary->text(); }

void MainWindow::updateStatus() {
  const auto& grid = m_viewport->grid();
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
    parts << tr("vertical exaggeration ×%1").arg(number(m_viewport->verticalExaggeration()));
    break;
  case Viewport::DisplayMode::Slice:
    parts << tr("slice z = %1 of %2").arg(m_viewport->sliceIndex()).arg(grid->dims[2]);
    break;
  case Viewport::DisplayMode::Empty:
    break;
  }
  m_summary->setText(parts.join("   ·   "));
}

void MainWindow::reportError(const QString& title, const QString& message) {
  statusBar()->showMessage(message, 10000);
  emit errorReported(message);
  if (m_errorDialogs) QMessageBox::critical(this, title, message);
}

} // namespace splinewave::ui
