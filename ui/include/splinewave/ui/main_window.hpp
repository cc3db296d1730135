// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The studio's main window: File ▸ Open…, a central Viewport, View actions and a status bar
/// with the grid's dims and value range. This milestone has one viewport and no panels; panels,
/// tools and streaming dock around it later.
#include "splinewave/grid/grid.hpp"

#include <QMainWindow>
#include <QString>

#include <memory>

class QLabel;

namespace splinewave::ui {

class Viewport;

/// Top-level window of splinewave-studio.
class MainWindow : public QMainWindow {
  Q_OBJECT

public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Reads \p path with splinewave::io::readGrid and shows it. Throws splinewave::Error (FileError
  /// naming the file for read failures and for grids the viewport cannot show); the previous
  /// grid stays on screen then.
  void loadFile(const QString& path);
  /// loadFile() for user actions: on error, reports it (a message box naming the file, unless
  /// disabled, and errorReported()) and returns false.
  bool openFile(const QString& path);
  /// Shows an in-memory grid under \p displayName (tests, generated data). Throws like
  /// Viewport::setGrid.
  void setGrid(std::shared_ptr<const grid::Grid> grid, const QString& displayName);

  /// The central viewport.
  Viewport* viewport() const { return m_viewport; }
  /// Path (or display name) of the grid shown; empty if none.
  const QString& currentFile() const { return m_currentFile; }
  /// The text of the status bar's permanent summary (dims, value range, …).
  QString statusSummary() const;

  /// Whether openFile() shows a modal message box on errors (default true; headless runs turn
  /// it off and rely on errorReported()).
  void setErrorDialogsEnabled(bool enabled) { m_errorDialogs = enabled; }

public slots:
  /// Asks for a file and opens it.
  void showOpenDialog();

signals:
  /// A grid from \p path is now shown.
  void fileOpened(const QString& path);
  /// openFile() failed; \p message names the file and the problem.
  void errorReported(const QString& message);

private:
  void createMenus();
  void updateStatus();
  void scaleExaggeration(double factor);
  void reportError(const QString& title, const QString& message);

  Viewport* m_viewport = nullptr;
  QLabel* m_summary = nullptr;
  QString m_currentFile;
  bool m_errorDialogs = true;
};

} // namespace splinewave::ui
