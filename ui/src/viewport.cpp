// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio's OpenGL viewport: scene selection by rank, camera interaction, lazy upload.
#include "splinewave/ui/viewport.hpp"

#include "splinewave/error.hpp"

#include <QAction>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <cmath>

namespace splinewave::ui {

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(64, 64);
  createViewActions();
}

Viewport::~Viewport() {
  // Free the GL objects here, while the members exist; the context's aboutToBeDestroyed must
  // not call back into this half-destroyed object from ~QOpenGLWidget.
  if (QOpenGLContext* ctx = context()) {
    disconnect(ctx, nullptr, this, nullptr);
    if (m_renderer.isInitialized()) {
      makeCurrent();
      m_renderer.release();
      doneCurrent();
    }
  }
}

void Viewport::createViewActions() {
  struct Entry {
    const char* text;
    QKeySequence shortcut;
    std::optional<StandardView> view; // nullopt: reset to the home view
  };
  const Entry entries[] = {
      {"&Reset View", QKeySequence(Qt::Key_Return), std::nullopt},
      {"&Front View", QKeySequence(Qt::Key_1), StandardView::Front},
      {"&Back View", QKeySequence(Qt::CTRL | Qt::Key_1), StandardView::Back},
      {"R&ight View", QKeySequence(Qt::Key_3), StandardView::Right},
      {"&Left View", QKeySequence(Qt::CTRL | Qt::Key_3), StandardView::Left},
      {"&Top View", QKeySequence(Qt::Key_7), StandardView::Top},
      {"B&ottom View", QKeySequence(Qt::CTRL | Qt::Key_7), StandardView::Bottom},
  };
  for (const Entry& e : entries) {
    auto* action = new QAction(tr(e.text), this);
    QList<QKeySequence> shortcuts{e.shortcut};
    if (!e.view) shortcuts.append(QKeySequence(Qt::Key_Enter)); // keypad Enter too
    action->setShortcuts(shortcuts);
    action->setShortcutContext(Qt::WidgetShortcut);
    const std::optional<StandardView> view = e.view;
    connect(action, &QAction::triggered, this, [this, view] {
      if (view)
        setStandardView(*view);
      else
        resetView();
    });
    addAction(action);
    m_viewActions.push_back(action);
  }
}

void Viewport::setGrid(std::shared_ptr<const grid::Grid> grid) {
  if (!grid) throw InvalidArgument("no grid to show");
  if (grid->dims.empty() || grid->values.size() != grid->size())
    throw InvalidArgument("grid has " + std::to_string(grid->values.size()) +
                          " values for its dimensions");
  const std::size_t rank = displayRank(*grid);
  if (rank != 2 && rank != 3)
    throw InvalidArgument("the viewport shows 2-D and 3-D grids, this one has " +
                          std::to_string(rank) + (rank == 1 ? " axis" : " axes") +
                          " of more than one sample");
  m_grid = std::move(grid);
  m_pendingSurface.reset();
  m_pendingSlice.reset();
  if (rank == 2) {
    m_mode = DisplayMode::HeightField;
    m_exaggeration = defaultExaggeration(*m_grid);
    m_camera.setHomeView(StandardView::Oblique);
    rebuildHeightField();
  } else {
    m_mode = DisplayMode::Slice;
    m_exaggeration = 1.0;
    m_sliceIndex = middleSlice(*m_grid);
    m_pendingSlice = buildSlice(*m_grid, m_sliceIndex);
    const QVector3D a = m_pendingSlice->corner;
    const QVector3D b = a + m_pendingSlice->edgeX + m_pendingSlice->edgeY;
    m_camera.setSceneBounds(QVector3D(std::min(a.x(), b.x()), std::min(a.y(), b.y()), a.z()),
                            QVector3D(std::max(a.x(), b.x()), std::max(a.y(), b.y()), a.z()));
    m_camera.setHomeView(StandardView::Top);
  }
  m_camera.setAspect(double(width()) / std::max(1, height()));
  m_camera.reset();
  m_cameraTouched = false;
  emit sceneChanged();
  update();
}

void Viewport::clearGrid() {
  m_grid.reset();
  m_mode = DisplayMode::Empty;
  m_pendingSurface.reset();
  m_pendingSlice.reset();
  m_pendingClear = true;
  emit sceneChanged();
  update();
}

void Viewport::rebuildHeightField() {
  m_pendingSurface = buildHeightField(*m_grid, m_exaggeration);
  m_camera.setSceneBounds(m_pendingSurface->boundsMin, m_pendingSurface->boundsMax);
}

void Viewport::setVerticalExaggeration(double factor) {
  if (!(factor > 0) || !std::isfinite(factor))
    throw InvalidArgument("vertical exaggeration must be positive and finite");
  if (m_mode != DisplayMode::HeightField) return;
  m_exaggeration = factor;
  rebuildHeightField();
  emit sceneChanged();
  update();
}

void Viewport::resetView() {
  m_cameraTouched = false;
  m_camera.reset();
  update();
}

void Viewport::setStandardView(StandardView view) {
  m_camera.setStandardView(view);
  m_cameraTouched = true;
  update();
}

void Viewport::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    releaseGl();
    doneCurrent();
  });
  m_renderError.clear();
  try {
    m_renderer.initialize();
    if (m_reuploadNeeded) prepareReupload();
  } catch (const Error& e) {
    m_renderError = QString::fromStdString(e.what());
    emit renderFailed(m_renderError);
  }
}

void Viewport::releaseGl() {
  m_renderer.release();
  m_reuploadNeeded = true; // a new context (e.g. after reparenting) starts without the scene
}

void Viewport::prepareReupload() {
  m_reuploadNeeded = false;
  if (!m_grid) return;
  if (m_mode == DisplayMode::HeightField && !m_pendingSurface)
    m_pendingSurface = buildHeightField(*m_grid, m_exaggeration);
  if (m_mode == DisplayMode::Slice && !m_pendingSlice)
    m_pendingSlice = buildSlice(*m_grid, m_sliceIndex);
}

void Viewport::resizeGL(int w, int h) {
  m_camera.setAspect(double(w) / std::max(1, h));
  // Before the first user interaction, keep the scene fitted to the new shape.
  if (!m_cameraTouched) m_camera.reset();
}

void Viewport::paintGL() {
  if (m_renderer.isInitialized()) {
    if (m_pendingClear) m_renderer.clearScene();
    if (m_pendingSurface) m_renderer.setSurface(*m_pendingSurface);
    if (m_pendingSlice) m_renderer.setSlice(*m_pendingSlice);
    m_pendingClear = false;
    m_pendingSurface.reset();
    m_pendingSlice.reset();
  }
  const qreal ratio = devicePixelRatioF();
  m_renderer.render(m_camera, QSize(int(std::lround(width() * ratio)),
                                    int(std::lround(height() * ratio))));
}

void Viewport::mousePressEvent(QMouseEvent* event) {
  m_lastMouse = event->position().toPoint();
  const bool shift = event->modifiers() & Qt::ShiftModifier;
  switch (event->button()) {
  case Qt::LeftButton:
    m_drag = shift ? Drag::Pan : Drag::Rotate;
    break;
  case Qt::MiddleButton:
    m_drag = Drag::Pan;
    break;
  case Qt::RightButton:
    m_drag = Drag::Zoom;
    break;
  default:
    QOpenGLWidget::mousePressEvent(event);
    return;
  }
  event->accept();
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
  if (m_drag == Drag::None) {
    QOpenGLWidget::mouseMoveEvent(event);
    return;
  }
  const QPoint now = event->position().toPoint();
  const QSizeF size(width(), height());
  switch (m_drag) {
  case Drag::Rotate:
    m_camera.rotate(m_lastMouse, now, size);
    break;
  case Drag::Pan:
    m_camera.pan(QPointF(now - m_lastMouse), size);
    break;
  case Drag::Zoom: // dragging up zooms in, as in ParaView
    m_camera.zoom(std::pow(1.01, double(now.y() - m_lastMouse.y())));
    break;
  case Drag::None:
    break;
  }
  m_lastMouse = now;
  m_cameraTouched = true;
  event->accept();
  update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
  m_drag = Drag::None;
  event->accept();
}

void Viewport::keyPressEvent(QKeyEvent* event) {
  // The view actions' shortcuts normally fire first; this covers key events delivered while
  // the shortcut map does not see the viewport as focused (e.g. synthesized events).
  const QKeySequence pressed(event->keyCombination());
  for (QAction* action : m_viewActions) {
    if (action->shortcuts().contains(pressed)) {
      action->trigger();
      event->accept();
      return;
    }
  }
  QOpenGLWidget::keyPressEvent(event);
}

void Viewport::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  m_camera.zoom(std::pow(0.85, steps)); // wheel forward zooms in
  m_cameraTouched = true;
  event->accept();
  update();
}

} // namespace splinewave::ui
