// SPDX-License-Identifier: AGPL-3.0-or-later
// The studio's OpenGL viewport: scene selection by rank, meshes, overlays, ray picking, the
// polyline and ellipse tools, camera interaction, lazy upload.
#include "splinewave/ui/viewport.hpp"

#include "splinewave/ui/document.hpp"

#include "splinewave/error.hpp"
#include "splinewave/ui/color_map.hpp"
#include "splinewave/ui/lattice_terrain.hpp"
#include "splinewave/ui/parametric_stream.hpp"

#include <QAction>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QLinearGradient>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QTimer>
#include <QVector4D>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace splinewave::ui {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The standard view facing a slice orthogonal to \p axis.
StandardView sliceView(int axis) {
  return axis == 0 ? StandardView::Right : axis == 1 ? StandardView::Front : StandardView::Top;
}
const QVector3D kIsolineColor(1.0f, 1.0f, 1.0f);


} // namespace

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(64, 64);
  setMouseTracking(true); // the data probe follows the cursor
  m_polylineTool = std::make_unique<PolylineTool>(*this, m_document);
  m_ellipseTool = std::make_unique<EllipseTool>(*this, m_document);
  setDocument(new Document(this)); // until the owner sets its own
  createViewActions();
  m_settleTimer = new QTimer(this);
  m_settleTimer->setSingleShot(true);
  m_settleTimer->setInterval(kViewSettleMs);
  connect(m_settleTimer, &QTimer::timeout, this, &Viewport::viewSettled);
}

void Viewport::cameraChanged() {
  emit cameraMoved();
  checkDisplayDetail();
  m_settleTimer->start();
}

std::optional<std::array<double, 4>> Viewport::visibleSampleWindow() const {
  if (!m_grid || m_mode != DisplayMode::HeightField || width() < 2 || height() < 2) return std::nullopt;
  const auto [low, high] = valueRange();
  const double ground = m_frame.toLocal(0, 0, (low + high) / 2).z();
  const QMatrix4x4 inverse = viewProjection().inverted();
  const auto unproject = [&](double u, double v, double depth) {
    const QVector4D p = inverse.map(QVector4D(float(u), float(v), float(depth), 1.0f));
    return QVector3D(p.x() / p.w(), p.y() / p.w(), p.z() / p.w());
  };
  std::array<double, 4> box{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (double u : {-1.0, 0.0, 1.0})
    for (double v : {-1.0, 0.0, 1.0}) {
      const QVector3D a = unproject(u, v, -1), b = unproject(u, v, 1); // the near and far planes
      const double dz = double(b.z()) - double(a.z());
      if (std::abs(dz) < 1e-9) return std::nullopt; // parallel to the ground
      const double t = (ground - double(a.z())) / dz;
      if (!(t > 0)) return std::nullopt; // the plane is behind the eye on this ray
      const std::array<double, 3> s = m_frame.toSample(a + (b - a) * float(t));
      box = {std::min(box[0], s[0]), std::min(box[1], s[1]), std::max(box[2], s[0]), std::max(box[3], s[1])};
    }
  return box;
}

void Viewport::setDetailPatch(std::shared_ptr<const grid::Grid> patch, std::array<double, 2> first) {
  if (patch && displayRank(*patch) != 2) throw InvalidArgument("a detail patch is a 2-D grid");
  if (!patch && !m_detail) return;
  m_detail = std::move(patch);
  m_detailFirst = first;
  rebuildDetail();
  update();
}

void Viewport::rebuildDetail() {
  if (!m_detail || !m_grid || m_mode != DisplayMode::HeightField) {
    m_pendingDetail = SurfaceMesh{}; // removes what was uploaded
    return;
  }
  SurfaceMesh patch = buildHeightField(*m_detail, m_exaggeration, displayVertexBudget(), valueRange(), m_colorMap);
  // Its vertices are in its own samples: move them to where its first point lies in the grid's.
  const auto [low, high] = valueRange();
  const QVector3D offset = m_frame.toLocal(m_detailFirst[0], m_detailFirst[1], low) - m_frame.toLocal(0, 0, low);
  for (SurfaceVertex& v : patch.vertices) {
    v.position[0] += offset.x();
    v.position[1] += offset.y();
  }
  patch.boundsMin += QVector3D(offset.x(), offset.y(), 0);
  patch.boundsMax += QVector3D(offset.x(), offset.y(), 0);
  // x or y may run backwards (a north-up raster's rows): the hole is the patch's box either way.
  const QVector3D a = patch.boundsMin, b = patch.boundsMax;
  patch.boundsMin = QVector3D(std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::min(a.z(), b.z()));
  patch.boundsMax = QVector3D(std::max(a.x(), b.x()), std::max(a.y(), b.y()), std::max(a.z(), b.z()));
  m_pendingDetail = std::move(patch);
}

void Viewport::setDocument(Document* document) {
  if (!document || document == m_document) return;
  for (auto& c : m_documentConnections) disconnect(c);
  m_document = document;
  m_documentConnections[0] = connect(document, &Document::geometryChanged, this, [this] {
    m_polylineTool->geometryChanged();
    m_ellipseTool->geometryChanged();
    toolChanged();
  });
  // The isolines drawn are the document's (of the reconstruction shown).
  m_documentConnections[1] = connect(document, &Document::resultsChanged, this, &Viewport::showDocument);
  m_documentConnections[2] = connect(document, &Document::viewChanged, this, &Viewport::showDocument);
  m_documentConnections[3] = connect(document, &Document::datasetChanged, this, &Viewport::showDocument);
  m_polylineTool->reset();
  m_ellipseTool->reset();
  m_polylineTool->clearSelection();
  m_ellipseTool->clearSelection();
  toolChanged();
}

void Viewport::showDocument() {
  // What the document shows now: its view options, and its reconstruction (or dataset) with
  // its mesh. The geometry is rebuilt only for a grid or mesh other than the one it was built
  // from (m_grid / m_mesh are the sources of the geometry on the GPU, not a second state).
  const Document& d = *m_document;
  const ViewOptions& v = d.view();
  setColorMap(v.colorMap);
  const auto shown = d.shownGrid();
  const auto mesh = d.shownMesh();
  const auto terrain = d.shownTerrain();
  if (d.isParametric()) { // the surface mesh of the reconstruction, once there is one, with its edges
    setSliceWithMesh(false);
    if (!d.showingReconstruction() || !mesh) return;
    if (shown != m_grid)
      setGrid(shown, false, mesh);
    else if (mesh != m_mesh)
      setMesh(mesh);
    return;
  }
  setOverlayVisibility(v.showConstraints, v.showRegions, v.showIsolines); // also redraws the isolines
  setColorBarVisible(v.colorBar);
  setSlice(v.sliceAxis, v.sliceIndex);
  setSliceWithMesh(v.sliceWithSurface);
  setWireframe(wireframe() || v.wireframe);
  if (shown && shown != m_grid)
    setGrid(shown, false, mesh, d.shownSurface(), terrain);
  else if (shown && (mesh != m_mesh || terrain != m_terrain))
    setMesh(mesh, d.shownSurface(), terrain);
  if (shown && isCurve(*shown)) setCurve(d.showingReconstruction() ? d.results().curve : nullptr, d.dataset());
}

const std::vector<ConstraintPath>& Viewport::constraints() const { return m_document->constraints(); }
const std::vector<EllipseRegion>& Viewport::regions() const { return m_document->regions(); }

void Viewport::toolChanged() {
  rebuildOverlays();
  update();
}

ui::Tool* Viewport::activeTool() const {
  switch (m_tool) {
  case Tool::Polyline:
    return m_polylineTool.get();
  case Tool::Ellipse:
    return m_ellipseTool.get();
  case Tool::Navigate:
    break;
  }
  return nullptr;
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
      else if (!finishPolyline()) // Enter finishes a polyline being drawn, else resets
        resetView();
    });
    addAction(action);
    m_viewActions.push_back(action);
  }
  auto* edges = new QAction(tr("Show &Edges"), this);
  edges->setCheckable(true);
  edges->setShortcut(QKeySequence(Qt::Key_E));
  edges->setShortcutContext(Qt::WidgetShortcut);
  connect(edges, &QAction::toggled, this, &Viewport::setWireframe);
  addAction(edges);
  m_viewActions.push_back(edges);
}

void Viewport::setGrid(std::shared_ptr<const grid::Grid> grid, bool resetCamera,
                       std::shared_ptr<const mesh::TriMesh> mesh,
                       std::shared_ptr<const PreparedSurface> prepared,
                       std::shared_ptr<const LatticeTerrain> terrain) {
  if (!grid) throw InvalidArgument("no grid to show");
  if (grid->dims.empty() || grid->values.size() != grid->size())
    throw InvalidArgument("grid has " + std::to_string(grid->values.size()) +
                          " values for its dimensions");
  const bool curve = isCurve(*grid);
  const std::size_t rank = curve ? 1 : displayRank(*grid);
  if (rank != 1 && rank != 2 && rank != 3)
    throw InvalidArgument("the viewport shows 2-D and 3-D grids, this one has " +
                          std::to_string(rank) + (rank == 1 ? " axis" : " axes") +
                          " of more than one sample");
  const bool rankChanged = !m_grid || (isCurve(*m_grid) ? 1 : displayRank(*m_grid)) != rank;
  if (m_detail && (!m_grid || m_grid->dims != grid->dims)) { // another lattice
    m_detail.reset();
    m_pendingDetail = SurfaceMesh{};
  }
  m_grid = std::move(grid);
  m_mesh = std::move(mesh);
  m_terrain = m_mesh ? nullptr : std::move(terrain);
  m_prepared = std::move(prepared);
  if (resetCamera || rankChanged) m_exaggerationFixed = false;
  if (rank == 1) {
    m_exaggeration = 1.0;
    m_camera.setHomeView(StandardView::Top);
  } else if (rank == 2) {
    if (!m_exaggerationFixed) m_exaggeration = defaultExaggeration(*m_grid);
    m_camera.setHomeView(StandardView::Oblique);
  } else {
    m_exaggeration = 1.0;
    resolveSlice();
    m_camera.setHomeView(sliceView(m_sliceAxis));
  }
  rebuildSurface();
  if (resetCamera || rankChanged) {
    m_camera.setAspect(double(width()) / std::max(1, height()));
    m_camera.reset();
    m_cameraTouched = false;
  }
  fitUntouchedCamera();
  rebuildOverlays();
  emit sceneChanged();
  update();
}

void Viewport::clearGrid() {
  m_grid.reset();
  m_mesh.reset();
  m_terrain.reset();
  m_curve.reset();
  m_curveReference.reset();
  m_mode = DisplayMode::Empty;
  m_triangleCount = 0;
  m_drawnTriangles = 0;
  m_displayMesh = false;
  m_sliceShown = false;
  m_pendingSurface.reset();
  m_pendingSlice.reset();
  m_pendingLines.reset();
  m_pendingDetail.reset();
  m_detail.reset();
  m_pendingClear = true;
  emit sceneChanged();
  update();
}

std::shared_ptr<const mesh::TriMesh> Viewport::mesh() const {
  if (m_mesh) return m_mesh;
  return m_terrain ? m_terrain->mesh() : nullptr;
}

const void* Viewport::surfaceSource() const {
  if (m_mesh) return m_mesh.get();
  return m_terrain.get();
}

std::size_t Viewport::meshFaces() const {
  if (m_mesh) return m_mesh->n_faces();
  return m_terrain ? m_terrain->faceCount() : 0;
}

void Viewport::setMesh(std::shared_ptr<const mesh::TriMesh> mesh, std::shared_ptr<const PreparedSurface> prepared,
                       std::shared_ptr<const LatticeTerrain> terrain) {
  if ((mesh || terrain) && !m_grid) throw InvalidArgument("a mesh needs the grid it was made from");
  m_mesh = std::move(mesh);
  m_terrain = m_mesh ? nullptr : std::move(terrain);
  m_prepared = std::move(prepared);
  rebuildSurface();
  fitUntouchedCamera();
  emit sceneChanged();
  update();
}

void Viewport::setColorMap(const QString& name) {
  const QString known = colorMapNames().contains(name) ? name : QString("terrain");
  if (known == m_colorMap) return;
  m_colorMap = known;
  if (m_grid) {
    rebuildSurface();
    rebuildOverlays();
    emit sceneChanged();
    update();
  }
}

void Viewport::setValueRange(std::optional<std::pair<double, double>> range) {
  m_valueRange = range;
  if (m_grid) {
    rebuildSurface();
    rebuildOverlays();
    update();
  }
}

SampleFrame Viewport::frameFor(const grid::Grid& g) const {
  const bool keep = m_exaggerationFixed && m_grid && displayRank(*m_grid) == displayRank(g);
  const double exaggeration = displayRank(g) != 2 ? 1.0 : keep ? m_exaggeration : defaultExaggeration(g);
  SampleFrame frame = SampleFrame::of(g, exaggeration, m_valueRange ? m_valueRange->first : g.valueRange().first);
  frame.colorMap = m_colorMap;
  return frame;
}

std::pair<double, double> Viewport::valueRange() const {
  if (m_valueRange) return *m_valueRange;
  return m_grid ? m_grid->valueRange() : std::pair<double, double>{0, 1};
}

void Viewport::rebuildSurface() {
  m_pendingSurface.reset();
  m_pendingSlice.reset();
  if (!m_grid) return;
  const auto [low, high] = valueRange();
  m_frame = SampleFrame::of(*m_grid, m_exaggeration, low);
  m_frame.colorMap = m_colorMap;
  m_displayMesh = false;
  m_displayMaxError = m_displayBuiltErrorPixels = 0;
  if (isCurve(*m_grid)) {
    // Lines only (rebuildOverlays draws the curve): no surface, no slice.
    m_mode = DisplayMode::Curve;
    m_frame.heightField = false; // no colour bar, no height-field picking
    m_pendingClear = true;
    m_triangleCount = m_drawnTriangles = 0;
    m_sliceShown = false;
    m_curveFrame = CurveFrame::of(m_curveReference ? *m_curveReference : *m_grid, valueRange());
    std::vector<QVector3D> points = curvePoints(m_curveReference ? *m_curveReference : *m_grid, m_curveFrame);
    const std::vector<QVector3D> more = curvePoints(*m_grid, m_curveFrame);
    points.insert(points.end(), more.begin(), more.end());
    QVector3D lo(0, 0, 0), hi(1, 1, 0);
    if (!points.empty()) lo = hi = points.front();
    for (const QVector3D& p : points) {
      lo = QVector3D(std::min(lo.x(), p.x()), std::min(lo.y(), p.y()), std::min(lo.z(), p.z()));
      hi = QVector3D(std::max(hi.x(), p.x()), std::max(hi.y(), p.y()), std::max(hi.z(), p.z()));
    }
    const float pad = std::max(1e-6f, (hi - lo).length() * 0.01f);
    m_camera.setSceneBounds(lo - QVector3D(0, 0, pad), hi + QVector3D(0, 0, pad));
    return;
  }
  if (m_mesh || m_terrain) {
    m_mode = DisplayMode::Mesh;
    // A surface prepared for another exaggeration is rescaled (its colours, e.g. the interior /
    // exterior tints, stay); anything else in the frame or range means building it again.
    SampleFrame preparedFrame = m_prepared ? m_prepared->frame : SampleFrame{};
    preparedFrame.exaggeration = m_frame.exaggeration;
    if (m_prepared && m_prepared->source == surfaceSource() && preparedFrame == m_frame &&
        m_prepared->low == low && m_prepared->high == high) {
      m_pendingSurface = m_prepared->surface; // built on a worker thread
      rescaleHeights(*m_pendingSurface, m_prepared->frame.exaggeration, m_frame.exaggeration);
      m_displayMesh = m_prepared->simplified;
      m_displayMaxError = m_prepared->maxError;
      m_displayBuiltErrorPixels = m_prepared->maxError * m_prepared->pixelsPerDataUnit;
    } else if (m_frame.heightField && meshFaces() > displayDetail().triangleBudget &&
               (m_mesh || m_grid->dims.size() == 2)) { // (terrainDisplayMesh's grids)
      // Not prepared by a worker (rare): the display mesh here, rather than drawing every triangle.
      const DisplayMesh d = m_mesh ? terrainDisplayMesh(m_mesh, *m_grid, {}, m_exaggeration, displayDetail())
                                   : terrainDisplayMesh(meshFaces(), *m_grid, {}, m_exaggeration, displayDetail());
      m_pendingSurface = buildDisplaySurface(*d.mesh, m_frame, low, high, m_grid.get());
      m_displayMesh = d.simplified;
      m_displayMaxError = d.maxError;
      m_displayBuiltErrorPixels = d.errorPixels;
    } else if (m_terrain) {
      m_pendingSurface = buildLatticeSurface(m_terrain->topology(), m_terrain->values(), m_frame, low, high,
                                             ColorMap::named(m_frame.colorMap, low, high));
    } else {
      m_pendingSurface = buildDisplaySurface(*m_mesh, m_frame, low, high, m_grid.get());
    }
    m_detailRequested = false;
  } else if (displayRank(*m_grid) == 2) {
    m_mode = DisplayMode::HeightField;
    m_pendingSurface = buildHeightField(*m_grid, m_exaggeration, displayVertexBudget(), valueRange(), m_colorMap);
    m_surfaceStride = m_pendingSurface->stride;
  } else {
    m_mode = DisplayMode::Slice;
    m_pendingSlice = buildSlice(*m_grid, m_sliceIndex, m_sliceAxis);
    m_sliceShown = true;
    m_triangleCount = 0;
    m_drawnTriangles = 0;
    const QVector3D a = m_pendingSlice->corner;
    const QVector3D b = a + m_pendingSlice->edgeX + m_pendingSlice->edgeY;
    m_camera.setSceneBounds(QVector3D(std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::min(a.z(), b.z())),
                            QVector3D(std::max(a.x(), b.x()), std::max(a.y(), b.y()), std::max(a.z(), b.z())));
    return;
  }
  m_drawnTriangles = m_pendingSurface->indices.size() / 3;
  m_triangleCount = m_mesh || m_terrain ? meshFaces() : m_drawnTriangles;
  m_camera.setSceneBounds(m_pendingSurface->boundsMin, m_pendingSurface->boundsMax);
  if (m_detail || m_mode != DisplayMode::HeightField) rebuildDetail(); // a mesh shown: no patch
  m_sliceShown = false;
  if (m_mesh && m_sliceWithMesh && displayRank(*m_grid) == 3 && !isParametricSurface(*m_grid)) addSliceToMesh();
}

void Viewport::addSliceToMesh() {
  m_pendingSlice = buildSlice(*m_grid, m_sliceIndex, m_sliceAxis);
  m_sliceShown = true;
  // The scene is the mesh and the slice's rectangle (the volume's extent along the other axes).
  QVector3D lo = m_pendingSurface ? m_pendingSurface->boundsMin : m_pendingSlice->corner;
  QVector3D hi = m_pendingSurface ? m_pendingSurface->boundsMax : m_pendingSlice->corner;
  const QVector3D c = m_pendingSlice->corner;
  for (const QVector3D& p : {c, c + m_pendingSlice->edgeX, c + m_pendingSlice->edgeY,
                             c + m_pendingSlice->edgeX + m_pendingSlice->edgeY}) {
    lo = QVector3D(std::min(lo.x(), p.x()), std::min(lo.y(), p.y()), std::min(lo.z(), p.z()));
    hi = QVector3D(std::max(hi.x(), p.x()), std::max(hi.y(), p.y()), std::max(hi.z(), p.z()));
  }
  m_camera.setSceneBounds(lo, hi);
}

void Viewport::setCurve(std::shared_ptr<const mesh::CurveInsertion> adaptive, std::shared_ptr<const grid::Grid> reference) {
  m_curve = std::move(adaptive);
  m_curveReference = std::move(reference);
  if (!m_grid || !isCurve(*m_grid)) return;
  rebuildSurface();
  fitUntouchedCamera();
  rebuildOverlays();
  emit sceneChanged();
  update();
}

void Viewport::setSliceWithMesh(bool on) {
  if (on == m_sliceWithMesh) return;
  m_sliceWithMesh = on;
  if (!m_grid || !m_mesh || displayRank(*m_grid) != 3) return;
  rebuildSurface();
  emit sceneChanged();
  update();
}

DisplayDetail Viewport::displayDetail() const {
  const double ratio = devicePixelRatioF();
  const double heightPx = double(height()) * ratio;
  const double visible = 2.0 * m_camera.distance() * std::tan(m_camera.verticalFieldOfView() * M_PI / 360.0);
  DisplayDetail d;
  d.pixelsPerUnit = visible > 0 && std::isfinite(visible) ? heightPx / visible : 0.0;
  d.triangleBudget = displayTriangleBudget(double(width()) * double(height()) * ratio * ratio);
  // Isosurfaces: four times the terrain budget, and only where drawing them in full would stall
  // the GUI thread for seconds (a software rasteriser) and the view is interactive.
  if (m_softwareRenderer && m_interactiveLevelOfDetail) d.isosurfaceBudget = 4 * d.triangleBudget;
  return d;
}

double Viewport::displayErrorPixels() const {
  if (!m_displayMesh) return 0.0;
  return m_displayMaxError * displayDetail().pixelsPerUnit * m_exaggeration;
}

void Viewport::checkDisplayDetail() {
  // Only a display mesh coarser than the budget can get finer for a closer view: one made to
  // the budget is already the finest drawn.
  if (!m_displayMesh || m_detailRequested || m_drawnTriangles * 10 >= displayDetail().triangleBudget * 9) return;
  const double now = displayErrorPixels();
  if (now > 1.0 && now > 1.5 * m_displayBuiltErrorPixels) {
    m_detailRequested = true;
    emit displayDetailWanted();
  }
}

void Viewport::resolveSlice() {
  if (!m_grid || displayRank(*m_grid) != 3) return;
  const std::size_t n = m_grid->dims[std::size_t(m_sliceAxis)];
  m_sliceIndex = m_sliceRequest < 0 ? middleSlice(*m_grid, m_sliceAxis)
                                    : std::min(std::size_t(m_sliceRequest), n - 1);
}

void Viewport::setSlice(int axis, long index) {
  axis = std::clamp(axis, 0, 2);
  if (axis == m_sliceAxis && index == m_sliceRequest) return;
  const bool axisChanged = axis != m_sliceAxis;
  m_sliceAxis = axis;
  m_sliceRequest = index;
  if (!m_grid || displayRank(*m_grid) != 3) return;
  resolveSlice();
  if (m_mesh) { // the slice moves through the mesh (or shows again without it)
    if (m_sliceWithMesh && !isParametricSurface(*m_grid)) {
      addSliceToMesh();
      emit sceneChanged();
      update();
    }
    return;
  }
  rebuildSurface();
  if (axisChanged) {
    m_cameraTouched = false; // face the new slice
    fitUntouchedCamera();
  }
  emit sceneChanged();
  update();
}

double Viewport::volumeValue(const std::array<double, 3>& p) const {
  if (!m_grid || displayRank(*m_grid) != 3) return kNaN;
  std::size_t index = 0, stride = 1;
  for (std::size_t a = 0; a < 3; ++a) {
    const long i = std::lround(p[a]);
    if (i < 0 || i >= long(m_grid->dims[a])) return kNaN;
    index += std::size_t(i) * stride;
    stride *= m_grid->dims[a];
  }
  return m_grid->values[index];
}

void Viewport::fitUntouchedCamera() {
  // A volume's slice is seen from the top, its isosurface from the oblique home view; until the
  // user moves the camera, it follows what is shown.
  const StandardView home = m_mode == DisplayMode::Slice ? sliceView(m_sliceAxis)
                            : m_mode == DisplayMode::Curve ? StandardView::Top
                                                           : StandardView::Oblique;
  if (m_cameraTouched || !m_grid) return;
  m_camera.setHomeView(home);
  m_camera.reset();
}

void Viewport::setVerticalExaggeration(double factor) {
  if (!(factor > 0) || !std::isfinite(factor))
    throw InvalidArgument("vertical exaggeration must be positive and finite");
  if (!m_grid || displayRank(*m_grid) != 2) return;
  m_exaggeration = factor;
  m_exaggerationFixed = true;
  rebuildSurface();
  rebuildOverlays();
  emit sceneChanged();
  checkDisplayDetail();
  update();
}

void Viewport::setOverlayVisibility(bool constraints, bool regions, bool isolines) {
  m_showConstraints = constraints;
  m_showRegions = regions;
  m_showIsolines = isolines;
  rebuildOverlays();
  update();
}

void Viewport::setWireframe(bool on) {
  m_renderer.setWireframe(on);
  QAction* edges = m_viewActions.back();
  if (edges->isChecked() != on) edges->setChecked(on);
  update();
}

void Viewport::setColorBarVisible(bool on) {
  m_colorBar = on;
  update();
}

void Viewport::setTool(Tool tool) {
  m_tool = tool;
  m_polylineTool->reset();
  m_ellipseTool->reset();
  m_drag = Drag::None;
  setCursor(tool == Tool::Navigate ? Qt::ArrowCursor : Qt::CrossCursor);
  rebuildOverlays();
  update();
}

double Viewport::valueAt(double x, double y) const {
  if (!m_grid || m_grid->dims.size() < 2 || m_mode == DisplayMode::Curve) return kNaN;
  if (displayRank(*m_grid) == 2) return bilinearValue(*m_grid, x, y);
  const std::size_t nx = m_grid->dims[0], ny = m_grid->dims[1];
  const long i = std::lround(x), j = std::lround(y);
  if (i < 0 || j < 0 || i >= long(nx) || j >= long(ny)) return kNaN;
  return m_grid->values[std::size_t(i) + nx * (std::size_t(j) + ny * m_sliceIndex)];
}

std::vector<QVector3D> Viewport::drape(const std::vector<std::array<double, 2>>& points,
                                       bool closed) const {
  std::vector<QVector3D> out;
  if (!m_grid || points.empty()) return out;
  const bool height = m_frame.heightField;
  auto place = [&](double x, double y) {
    if (!height) return m_frame.toLocal(x, y, double(m_sliceIndex));
    double v = valueAt(x, y);
    if (!std::isfinite(v)) v = valueRange().first;
    return m_frame.toLocal(x, y, v);
  };
  std::vector<std::array<double, 2>> path = points;
  if (closed && path.size() > 2) path.push_back(path.front());
  out.push_back(place(path[0][0], path[0][1]));
  for (std::size_t k = 1; k < path.size(); ++k) {
    const auto& a = path[k - 1];
    const auto& b = path[k];
    const int steps = std::max(1, int(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]))));
    for (int s = 1; s <= steps; ++s) {
      const double t = double(s) / steps;
      out.push_back(place(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])));
    }
  }
  return out;
}

void Viewport::rebuildOverlays() {
  LineSet lines;
  if (!m_grid) {
    m_pendingLines = lines;
    return;
  }
  const QVector3D extent = m_camera.sceneExtent();
  const float marker = std::max(1e-6f, extent.length() * 0.006f);
  if (m_mode == DisplayMode::Curve) {
    m_pendingLines = buildCurveLines(m_curveReference ? *m_curveReference : *m_grid, *m_grid, m_curve.get(),
                                     m_curveFrame, marker);
    return;
  }
  if (m_showIsolines && (m_frame.heightField || m_mode == DisplayMode::Mesh)) {
    const LineSet iso = buildPolylines(m_document->shownIsolines(), m_frame, kIsolineColor);
    lines.vertices.insert(lines.vertices.end(), iso.vertices.begin(), iso.vertices.end());
  }
  const auto& constraints = m_document->constraints();
  if (m_showConstraints) {
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      if (m_polylineTool->drawsConstraint(i)) continue; // selected: the tool draws it
      lines.addPolyline(drape(constraints[i].points, constraints[i].closed), false, kConstraintOverlayColor);
      for (const auto& q : constraints[i].points)
        lines.addMarker(drape({q}, false).front(), marker, kConstraintOverlayColor);
    }
  }
  if (m_showConstraints && m_frame.heightField) // the opened stream's own polylines, read-only
    for (const ConstraintPath& c : m_document->streamConstraints())
      lines.addPolyline(drape(c.points, c.closed), false, kStreamConstraintColor);
  const auto& regions = m_document->regions();
  if (m_showRegions) {
    for (std::size_t i = 0; i < regions.size(); ++i)
      if (!m_ellipseTool->drawsRegion(i))
        lines.addPolyline(drape(EllipseTool::outline(regions[i]), true), true, kRegionOverlayColor);
  }
  /// The tools draw their selection and preview through the drape.
  struct Painter : OverlayPainter {
    const Viewport& view;
    LineSet& lines;
    float marker;
    Painter(const Viewport& v, LineSet& l, float m) : view(v), lines(l), marker(m) {}
    void polyline(const std::vector<std::array<double, 2>>& points, bool closed, const QVector3D& color) override {
      lines.addPolyline(view.drape(points, closed), false, color); // the drape closes it
    }
    void markers(const std::vector<std::array<double, 2>>& points, float scale, const QVector3D& color) override {
      for (const auto& q : points) lines.addMarker(view.drape({q}, false).front(), marker * scale, color);
    }
  } painter(*this, lines, marker);
  m_polylineTool->paint(painter, m_tool == Tool::Polyline);
  m_ellipseTool->paint(painter, m_tool == Tool::Ellipse);
  m_pendingLines = std::move(lines);
}

void Viewport::resetView() {
  m_cameraTouched = false;
  m_camera.reset();
  m_settleTimer->start();
  update();
}

void Viewport::setStandardView(StandardView view) {
  m_camera.setStandardView(view);
  m_cameraTouched = true;
  cameraChanged();
  update();
}

CameraState Viewport::cameraState() const {
  CameraState s;
  s.valid = m_cameraTouched;
  const QVector3D f = m_camera.focalPoint();
  const QQuaternion q = m_camera.orientation();
  s.focalPoint = {f.x(), f.y(), f.z()};
  s.orientation = {q.scalar(), q.x(), q.y(), q.z()};
  s.distance = m_camera.distance();
  return s;
}

void Viewport::setCameraState(const CameraState& s) {
  if (!s.valid) {
    resetView();
    return;
  }
  m_camera.setPose(QVector3D(float(s.focalPoint[0]), float(s.focalPoint[1]), float(s.focalPoint[2])),
                   QQuaternion(float(s.orientation[0]), float(s.orientation[1]),
                               float(s.orientation[2]), float(s.orientation[3])),
                   s.distance);
  m_cameraTouched = true;
  m_settleTimer->start();
  update();
}

QMatrix4x4 Viewport::viewProjection() const {
  return m_camera.projectionMatrix(double(width()) / std::max(1, height())) * m_camera.viewMatrix();
}

QPointF Viewport::widgetPosition(double x, double y) const {
  double z = m_frame.heightField ? valueAt(x, y) : double(m_sliceIndex);
  if (!std::isfinite(z)) z = valueRange().first;
  return widgetPosition(x, y, z);
}

QPointF Viewport::widgetPosition(double x, double y, double z) const {
  const QVector4D clip = viewProjection() * QVector4D(m_frame.toLocal(x, y, z), 1.0f);
  const double w = clip.w() != 0 ? clip.w() : 1.0;
  return QPointF((clip.x() / w + 1.0) / 2.0 * width(), (1.0 - clip.y() / w) / 2.0 * height());
}

std::optional<std::array<double, 3>> Viewport::pick(const QPointF& pos) const {
  if (!m_grid || width() <= 0 || height() <= 0 || m_mode == DisplayMode::Curve) return std::nullopt;
  bool invertible = false;
  const QMatrix4x4 inverse = viewProjection().inverted(&invertible);
  if (!invertible) return std::nullopt;
  const float nx = float(2.0 * pos.x() / width() - 1.0), ny = float(1.0 - 2.0 * pos.y() / height());
  const QVector4D a = inverse * QVector4D(nx, ny, -1, 1), b = inverse * QVector4D(nx, ny, 1, 1);
  const QVector3D origin = a.toVector3DAffine(), end = b.toVector3DAffine();
  const QVector3D dir = end - origin;
  if (!m_frame.heightField) {
    const int a = m_sliceAxis;
    std::array<double, 3> onSlice{0, 0, 0};
    onSlice[std::size_t(a)] = double(m_sliceIndex);
    const double c0 = double(m_frame.toLocal(onSlice[0], onSlice[1], onSlice[2])[a]);
    if (std::abs(dir[a]) < 1e-12f) return std::nullopt;
    const double t = (c0 - origin[a]) / dir[a];
    if (t < 0 || t > 1) return std::nullopt;
    auto s = m_frame.toSample(origin + float(t) * dir);
    s[std::size_t(a)] = double(m_sliceIndex);
    if (!std::isfinite(volumeValue(s))) return std::nullopt;
    return s;
  }
  // Height field: march along the ray inside the data's bounding box, then bisect the first
  // crossing from above to below the bilinear surface.
  const std::size_t gx = m_grid->dims[0], gy = m_grid->dims[1];
  const auto [low, high] = valueRange();
  const QVector3D c0 = m_frame.toLocal(0, 0, std::min(low, m_grid->valueRange().first));
  const QVector3D c1 = m_frame.toLocal(double(gx - 1), double(gy - 1), std::max(high, m_grid->valueRange().second));
  double t0 = 0, t1 = 1;
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = std::min(c0[axis], c1[axis]), hi = std::max(c0[axis], c1[axis]);
    const double pad = (hi - lo) * 1e-3 + 1e-6;
    if (std::abs(dir[axis]) < 1e-20f) {
      if (origin[axis] < lo - pad || origin[axis] > hi + pad) return std::nullopt;
      continue;
    }
    double ta = (lo - pad - origin[axis]) / dir[axis], tb = (hi + pad - origin[axis]) / dir[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 >= t1) return std::nullopt;
  auto above = [&](double t) { // ray height minus surface height (NaN off the data)
    const QVector3D p = origin + float(t) * dir;
    const auto s = m_frame.toSample(p);
    const double v = bilinearValue(*m_grid, s[0], s[1]);
    return std::isfinite(v) ? double(p.z()) - double(m_frame.toLocal(s[0], s[1], v).z()) : kNaN;
  };
  constexpr int kSteps = 2000;
  double previousT = t0, previous = above(t0);
  for (int k = 1; k <= kSteps; ++k) {
    const double t = t0 + (t1 - t0) * k / kSteps;
    const double h = above(t);
    if (std::isfinite(h) && h <= 0 && std::isfinite(previous) && previous > 0) {
      double lo = previousT, hi = t;
      for (int i = 0; i < 40; ++i) {
        const double mid = (lo + hi) / 2;
        const double hm = above(mid);
        (std::isfinite(hm) && hm > 0 ? lo : hi) = mid;
      }
      const auto s = m_frame.toSample(origin + float(hi) * dir);
      return std::array<double, 3>{s[0], s[1], bilinearValue(*m_grid, s[0], s[1])};
    }
    if (std::isfinite(h) && h <= 0 && !std::isfinite(previous)) {
      // entered the data below its surface (through a side): hit the side wall
      const auto s = m_frame.toSample(origin + float(t) * dir);
      return std::array<double, 3>{s[0], s[1], bilinearValue(*m_grid, s[0], s[1])};
    }
    previousT = t;
    previous = h;
  }
  return std::nullopt;
}

void Viewport::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    releaseGl();
    doneCurrent();
  });
  m_renderError.clear();
  if (const auto* name = reinterpret_cast<const char*>(context()->functions()->glGetString(GL_RENDERER))) {
    const QString renderer = QString::fromLatin1(name);
    m_softwareRenderer = renderer.contains("llvmpipe") || renderer.contains("softpipe") ||
                         renderer.contains("SwiftShader") || renderer.contains("Software Rasterizer");
  }
  try {
    const qreal ratio = devicePixelRatioF();
    m_renderer.initialize(QSize(std::max(8, int(std::lround(width() * ratio))), std::max(8, int(std::lround(height() * ratio)))));
    if (m_reuploadNeeded) prepareReupload();
  } catch (const Error& e) {
    m_renderError = QString::fromStdString(e.what());
    emit renderFailed(m_renderError);
  }
}

void Viewport::releaseGl() {
  m_renderer.release();
  m_colorBarKey.clear();
  m_reuploadNeeded = true; // a new context (e.g. after reparenting) starts without the scene
}

void Viewport::prepareReupload() {
  m_reuploadNeeded = false;
  if (!m_grid) return;
  if (!m_pendingSurface && !m_pendingSlice) rebuildSurface();
  if (!m_pendingLines) rebuildOverlays();
}

std::size_t Viewport::displayVertexBudget() const {
  // About one vertex per 4 device pixels: finer detail is not visible, and the software
  // renderer's cost is in the vertices (a 403 × 344 DEM draws in a third of the time at stride 2).
  const double ratio = devicePixelRatioF();
  const double pixels = double(width()) * double(height()) * ratio * ratio;
  return std::max<std::size_t>(kMinDisplayVertices, std::size_t(pixels / 4.0));
}

void Viewport::resizeGL(int w, int h) {
  m_camera.setAspect(double(w) / std::max(1, h));
  if (m_grid && !m_mesh && !m_terrain && displayRank(*m_grid) == 2 && !m_pendingSurface) {
    const std::size_t n = m_grid->dims[0] * m_grid->dims[1];
    const auto stride = std::max<std::size_t>(
        1, std::size_t(std::ceil(std::sqrt(double(n) / double(displayVertexBudget())))));
    if (stride != m_surfaceStride) {
      rebuildSurface();
      rebuildOverlays();
    }
  }
  // Before the first user interaction, keep the scene fitted to the new shape.
  if (!m_cameraTouched) m_camera.reset();
}

void Viewport::paintGL() {
  QElapsedTimer clock;
  clock.start();
  m_paintTiming = {};
  auto finish = [this] {
    if (m_paintProfiling && m_renderer.isInitialized()) QOpenGLContext::currentContext()->functions()->glFinish();
  };
  if (m_renderer.isInitialized()) {
    if (m_pendingClear) m_renderer.clearScene();
    if (m_pendingSurface) {
      m_renderer.setSurface(*m_pendingSurface);
      m_paintTiming.uploadedBytes += m_pendingSurface->vertices.size() * sizeof(SurfaceVertex) +
                                     m_pendingSurface->indices.size() * sizeof(std::uint32_t);
    }
    if (m_pendingSlice) m_renderer.setSlice(*m_pendingSlice, m_mode == DisplayMode::Mesh);
    if (m_pendingDetail) {
      m_renderer.setDetailSurface(*m_pendingDetail);
      m_paintTiming.uploadedBytes += m_pendingDetail->vertices.size() * sizeof(SurfaceVertex) +
                                     m_pendingDetail->indices.size() * sizeof(std::uint32_t);
    }
    if (m_pendingLines) {
      m_renderer.setLines(*m_pendingLines);
      m_paintTiming.uploadedBytes += m_pendingLines->vertices.size() * sizeof(LineVertex);
    }
    m_pendingClear = false;
    m_pendingSurface.reset();
    m_pendingSlice.reset();
    m_pendingLines.reset();
    m_pendingDetail.reset();
  }
  finish();
  m_paintTiming.uploadMs = double(clock.nsecsElapsed()) / 1e6;
  clock.restart();
  if (m_renderer.isInitialized()) {
    if (m_colorBar && m_grid && m_frame.heightField) {
      paintColorBar();
    } else if (!m_colorBarKey.isEmpty()) {
      m_colorBarKey.clear();
      m_renderer.setOverlayImage(QImage(), QPoint());
    }
  }
  const qreal ratio = devicePixelRatioF();
  m_renderer.render(m_camera, QSize(int(std::lround(width() * ratio)),
                                    int(std::lround(height() * ratio))));
  finish();
  m_paintTiming.drawMs = double(clock.nsecsElapsed()) / 1e6;
}

void Viewport::paintColorBar() {
  // Drawn by the renderer as a screen-space textured quad: painting it with QPainter on the
  // GL widget costs the GL paint engine's start-up (≈ 60–80 ms on llvmpipe at the first frame)
  // and per-frame state changes; the image is made with the raster engine once per range / size.
  const qreal ratio = devicePixelRatioF();
  const auto [low, high] = valueRange();
  const int barWidth = 16, barHeight = std::min(220, height() / 2);
  const QRect bar(width() - barWidth - 64, height() - barHeight - 24, barWidth, barHeight);
  const QRect box = bar.adjusted(-6, -14, 64, 10);
  const QString key = QString("%1 %2 %3 %4 %5 %6")
                          .arg(low, 0, 'g', 17)
                          .arg(high, 0, 'g', 17)
                          .arg(width())
                          .arg(height())
                          .arg(ratio)
                          .arg(m_colorMap);
  if (key != m_colorBarKey) {
    m_colorBarKey = key;
    QImage image(QSize(int(std::ceil(box.width() * ratio)), int(std::ceil(box.height() * ratio))),
                 QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(ratio);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.translate(-box.topLeft());
    const QColor backdrop = m_renderer.background();
    painter.setPen(Qt::NoPen);
    painter.setBrush(backdrop);
    painter.drawRoundedRect(box, 4, 4);
    const ColorMap colors = ColorMap::named(m_colorMap, low, high);
    QLinearGradient gradient(bar.bottomLeft(), bar.topLeft());
    for (int k = 0; k <= 16; ++k) {
      const QVector3D c = colors.map(k / 16.0);
      gradient.setColorAt(k / 16.0, QColor::fromRgbF(c.x(), c.y(), c.z()));
    }
    painter.fillRect(bar, gradient);
    painter.setPen(QColor(230, 230, 235));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(bar);
    QFont font = painter.font();
    font.setPixelSize(12);
    painter.setFont(font);
    painter.drawText(QPoint(bar.right() + 6, bar.top() + 10), QString::number(high, 'g', 5));
    painter.drawText(QPoint(bar.right() + 6, bar.bottom()), QString::number(low, 'g', 5));
    painter.end();
    m_renderer.setOverlayImage(image, QPoint(int(std::lround(box.left() * ratio)), int(std::lround(box.top() * ratio))));
  }
}

void Viewport::mousePressEvent(QMouseEvent* event) {
  m_lastMouse = event->position().toPoint();
  const bool shift = event->modifiers() & Qt::ShiftModifier;
  switch (event->button()) {
  case Qt::LeftButton:
    if (ui::Tool* tool = activeTool(); tool && !shift && tool->mousePress(event->position())) {
      // One selection at a time: a press with one tool drops the other's.
      (tool == m_polylineTool.get() ? static_cast<ui::Tool*>(m_ellipseTool.get()) : m_polylineTool.get())->clearSelection();
      m_drag = Drag::Tool;
      toolChanged();
      event->accept();
      return;
    }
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

void Viewport::mouseDoubleClickEvent(QMouseEvent* event) {
  if (ui::Tool* tool = activeTool(); tool && event->button() == Qt::LeftButton && tool->mouseDoubleClick(event->position())) {
    event->accept();
    return;
  }
  mousePressEvent(event);
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
  const QPoint now = event->position().toPoint();
  if (m_drag == Drag::None) {
    const auto hit = pick(event->position());
    if (hit)
      emit probed(true, (*hit)[0], (*hit)[1], m_frame.heightField ? (*hit)[2] : volumeValue(*hit));
    else
      emit probed(false, 0, 0, 0);
    QOpenGLWidget::mouseMoveEvent(event);
    return;
  }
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
  case Drag::Tool:
    if (ui::Tool* tool = activeTool()) tool->mouseMove(event->position());
    m_lastMouse = now;
    event->accept();
    return;
  case Drag::None:
    break;
  }
  m_lastMouse = now;
  m_cameraTouched = true;
  cameraChanged();
  event->accept();
  update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
  if (m_drag == Drag::Tool) {
    m_drag = Drag::None; // before the tool's command redraws
    if (ui::Tool* tool = activeTool()) tool->mouseRelease(event->position());
  }
  m_drag = Drag::None;
  event->accept();
}

void Viewport::keyPressEvent(QKeyEvent* event) {
  // The selection's tool takes Delete whichever tool is active (a polyline first); Escape
  // drops the draft polyline.
  if (m_polylineTool->key(event->key()) || m_ellipseTool->key(event->key())) {
    event->accept();
    return;
  }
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
  const double before = m_camera.distance();
  const auto hit = pick(event->position());
  m_camera.zoom(std::pow(0.85, steps)); // wheel forward zooms in
  if (hit) { // toward the point under the cursor: it stays under the cursor
    const QVector3D target = m_frame.toLocal((*hit)[0], (*hit)[1], (*hit)[2]);
    const double ratio = m_camera.distance() / before;
    m_camera.translate((target - m_camera.focalPoint()) * float(1.0 - ratio));
  }
  m_cameraTouched = true;
  cameraChanged();
  event->accept();
  update();
}

} // namespace splinewave::ui
