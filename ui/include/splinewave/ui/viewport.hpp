// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The 3-D view of the studio: shows one grid (a height field for 2-D data, the middle z slice
/// for 3-D data) and lets the user move the camera like ParaView / 3D Slicer:
/// left drag rotates (trackball), middle drag or Shift + left drag pans, right drag or the
/// wheel zooms, Enter resets, 1 / 3 / 7 look from the front / right / top (Ctrl for the
/// opposite side). The geometry is built on the CPU when the grid is set and uploaded at the
/// next paint, so a grid may be set before the widget is shown.
#include "splinewave/grid/grid.hpp"
#include "splinewave/ui/camera.hpp"
#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/scene_renderer.hpp"

#include <QOpenGLWidget>
#include <QPoint>

#include <memory>
#include <optional>
#include <vector>

class QAction;

namespace splinewave::ui {

/// OpenGL viewport showing one grid.
class Viewport : public QOpenGLWidget {
  Q_OBJECT

public:
  /// What the viewport currently shows.
  enum class DisplayMode { Empty, HeightField, Slice };

  explicit Viewport(QWidget* parent = nullptr);
  ~Viewport() override;

  /// Shows \p grid: displayRank 2 as a height field with defaultExaggeration(), displayRank 3
  /// as its middle z slice; resets the camera. Throws splinewave::InvalidArgument (and keeps the
  /// previous scene) for any other rank or a null / inconsistent grid.
  void setGrid(std::shared_ptr<const grid::Grid> grid);
  /// Shows nothing.
  void clearGrid();
  /// The grid shown, or null.
  const std::shared_ptr<const grid::Grid>& grid() const { return m_grid; }
  /// What is shown.
  DisplayMode displayMode() const { return m_mode; }
  /// The z index of the slice shown (DisplayMode::Slice only).
  std::size_t sliceIndex() const { return m_sliceIndex; }

  /// Vertical exaggeration of the height field (1 for slices).
  double verticalExaggeration() const { return m_exaggeration; }
  /// Rebuilds the height field with \p factor (> 0) and refits the camera's scene bounds.
  void setVerticalExaggeration(double factor);

  /// The camera (call update() after changing it directly).
  Camera& camera() { return m_camera; }
  /// The camera.
  const Camera& camera() const { return m_camera; }
  /// Looks at the whole scene from the home view (Enter).
  void resetView();
  /// Looks at the whole scene from \p view.
  void setStandardView(StandardView view);

  /// The view actions (reset, front, back, right, left, top, bottom), with their shortcuts
  /// active while the viewport has focus; the main window lists them in its View menu.
  const std::vector<QAction*>& viewActions() const { return m_viewActions; }

  /// Empty, or why OpenGL could not be set up (the viewport then paints only the background).
  const QString& renderError() const { return m_renderError; }
  /// "renderer, OpenGL version" once initialized.
  QString contextDescription() const { return m_renderer.contextDescription(); }

  /// A size that suits a first window.
  QSize sizeHint() const override { return {1024, 700}; }

signals:
  /// The grid, slice or exaggeration shown changed.
  void sceneChanged();
  /// OpenGL initialization failed; \p message says why (also in renderError()).
  void renderFailed(const QString& message);

protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  enum class Drag { None, Rotate, Pan, Zoom };

  void createViewActions();
  void rebuildHeightField();
  void releaseGl();
  void prepareReupload();

  std::shared_ptr<const grid::Grid> m_grid;
  DisplayMode m_mode = DisplayMode::Empty;
  double m_exaggeration = 1.0;
  std::size_t m_sliceIndex = 0;
  std::optional<SurfaceMesh> m_pendingSurface; ///< built, not yet uploaded
  std::optional<SliceImage> m_pendingSlice;
  bool m_pendingClear = false;
  bool m_reuploadNeeded = false; ///< the GL context was lost since the last upload

  Camera m_camera;
  SceneRenderer m_renderer;
  QString m_renderError;
  bool m_cameraTouched = false; ///< moved by the user since the last reset

  Drag m_drag = Drag::None;
  QPoint m_lastMouse;
  std::vector<QAction*> m_viewActions;
};

} // namespace splinewave::ui
