// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The 3-D view of the studio: shows one grid (a height field for 2-D data, the middle z slice
/// for 3-D data) or a triangle mesh (adaptive terrain mesh, isosurface), with overlays —
/// isolines, constraint polylines, local-oracle ellipses — and a colour bar. The camera moves
/// like ParaView / 3D Slicer: left drag rotates (trackball), middle drag or Shift + left drag
/// pans, right drag or the wheel zooms (the wheel toward the point under the cursor), Enter
/// resets, 1 / 3 / 7 look from the front / right / top (Ctrl for the opposite side), E toggles
/// the edges. Geometry is built on the CPU when data is set and uploaded at the next paint.
///
/// Tools (setTool): Polyline — left clicks add points ray-picked onto the terrain, Enter or a
/// double click finishes, dragging a vertex moves it, Delete removes the selected polyline,
/// Escape drops the unfinished one. Ellipse — a left drag places an ellipse (centre at the press,
/// semi-axes to the release); its handles: the +axis-0 end resizes axis 0, the +axis-1 end
/// resizes axis 1, the −axis-0 end rotates, the centre moves it. The viewport only reports
/// edits (signals); the owner changes the project (undoably) and sets the new overlays back.
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/tri_mesh.hpp"
#include "splinewave/ui/camera.hpp"
#include "splinewave/ui/curve_view.hpp"
#include "splinewave/ui/display_lod.hpp"
#include "splinewave/ui/grid_geometry.hpp"
#include "splinewave/ui/mesh_geometry.hpp"
#include "splinewave/ui/project.hpp"
#include "splinewave/ui/scene_renderer.hpp"
#include "splinewave/ui/tool.hpp"

#include <QOpenGLWidget>
#include <QPoint>

#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QAction;

namespace splinewave::ui {

class LatticeTerrain; // lattice_terrain.hpp

class Document;

/// OpenGL viewport showing one grid or mesh, with overlays and editing tools.
class Viewport : public QOpenGLWidget {
  Q_OBJECT

public:
  /// What the viewport currently shows.
  enum class DisplayMode { Empty, HeightField, Slice, Mesh, Curve };
  /// What the left mouse button does.
  enum class Tool { Navigate, Polyline, Ellipse };

  explicit Viewport(QWidget* parent = nullptr);
  ~Viewport() override;

  /// Shows \p grid: displayRank 2 as a height field with defaultExaggeration() (unless an
  /// exaggeration was fixed by setVerticalExaggeration since the last reset), displayRank 3 as
  /// its middle z slice; resets the camera if \p resetCamera. Throws splinewave::InvalidArgument
  /// (and keeps the previous scene) for any other rank or a null / inconsistent grid.
  /// With \p mesh, shows it instead of the grid's own surface (as setMesh).
  /// \p prepared, if it was built for \p mesh with the frame and value range in force, saves
  /// building the mesh's geometry on the GUI thread. With \p terrain (a progressive terrain step,
  /// mesh null), its lattice triangles are shown as that mesh would be, without building it.
  void setGrid(std::shared_ptr<const grid::Grid> grid, bool resetCamera = true,
               std::shared_ptr<const mesh::TriMesh> mesh = nullptr,
               std::shared_ptr<const PreparedSurface> prepared = nullptr,
               std::shared_ptr<const LatticeTerrain> terrain = nullptr);
  /// Shows nothing.
  void clearGrid();
  /// The grid shown (for meshes: the grid they were made from, used for picking), or null.
  const std::shared_ptr<const grid::Grid>& grid() const { return m_grid; }
  /// Shows \p mesh (sample-index coordinates of grid(), which must be set) instead of the grid's
  /// own surface; null (and no \p terrain, as in setGrid) returns to the grid.
  void setMesh(std::shared_ptr<const mesh::TriMesh> mesh, std::shared_ptr<const PreparedSurface> prepared = nullptr,
               std::shared_ptr<const LatticeTerrain> terrain = nullptr);
  /// The frame a mesh of \p g (the grid about to be shown) would be drawn in now, and the value
  /// range: what a worker needs to build a PreparedSurface.
  SampleFrame frameFor(const grid::Grid& g) const;
  /// The mesh shown, or null (a terrain step's is built on the first call: LatticeTerrain::mesh).
  std::shared_ptr<const mesh::TriMesh> mesh() const;
  /// The progressive terrain step shown from its lattice triangles, or null.
  const std::shared_ptr<const LatticeTerrain>& terrain() const { return m_terrain; }
  /// Fixes the value range used for heights and colours (e.g. the original data's, so each
  /// reconstruction looks comparable); std::nullopt uses the grid's own.
  void setValueRange(std::optional<std::pair<double, double>> range);
  /// The value range used for heights and colours.
  std::pair<double, double> valueRange() const;
  /// Colours of height fields, terrain meshes and the colour bar: a name of colorMapNames()
  /// (unknown names give "terrain"); rebuilds what is shown.
  void setColorMap(const QString& name);
  const QString& colorMap() const { return m_colorMap; }
  /// What is shown.
  DisplayMode displayMode() const { return m_mode; }
  /// The index of the slice shown along sliceAxis() (DisplayMode::Slice only).
  std::size_t sliceIndex() const { return m_sliceIndex; }
  /// The axis the slice shown is orthogonal to (0 = x; default 2 = z).
  int sliceAxis() const { return m_sliceAxis; }
  /// Volumes: show slice \p index (clamped to the grid; −1 the middle one) orthogonal to \p axis
  /// (0 … 2) whenever the volume itself is shown (no mesh); kept for later grids.
  void setSlice(int axis, long index);
  /// Curves (curve_view.hpp; grid() a curve): draw \p adaptive's segments through the samples of
  /// grid() over the samples of \p reference (the original data; null: grid()'s own). Null
  /// \p adaptive draws grid()'s samples joined.
  void setCurve(std::shared_ptr<const mesh::CurveInsertion> adaptive, std::shared_ptr<const grid::Grid> reference);
  /// Number of adaptive segments drawn for a curve (0 if none).
  std::size_t curveSegmentCount() const { return m_curve ? m_curve->kept.size() - 1 : 0; }
  /// Volumes: draw the slice together with the mesh (isosurface, interior volume) when a mesh
  /// is shown (default on); off, a mesh hides the slice.
  void setSliceWithMesh(bool on);
  bool sliceWithMesh() const { return m_sliceWithMesh; }
  /// True if a slice is drawn (alone, or with the mesh).
  bool sliceShown() const { return m_sliceShown; }
  /// Number of triangles of what is shown: the mesh's own (the reconstruction's true count,
  /// whatever display mesh is drawn), or the height field's drawn triangles. Height fields are
  /// drawn with about one vertex per 4 device pixels of the viewport (a uniform sample stride,
  /// at least 65,536 vertices): more is invisible and costs the software renderer.
  std::size_t triangleCount() const { return m_triangleCount; }
  /// Number of triangles drawn: for a large terrain mesh its display mesh (display_lod.hpp).
  std::size_t drawnTriangleCount() const { return m_drawnTriangles; }
  /// True if a display mesh with fewer triangles than the mesh is drawn.
  bool drawingDisplayMesh() const { return m_displayMesh; }
  /// Interactive views on a software rasteriser draw large isosurfaces as display surfaces
  /// (isosurface_display.hpp); screenshots turn this off to draw every triangle.
  void setInteractiveLevelOfDetail(bool on) { m_interactiveLevelOfDetail = on; }
  /// True when OpenGL runs on a software rasteriser (Mesa llvmpipe / softpipe, SwiftShader).
  bool softwareRenderer() const { return m_softwareRenderer; }
  /// Vertical error of the display mesh drawn, in device pixels at the focal point of the
  /// current camera (0 when the mesh itself is drawn).
  double displayErrorPixels() const;
  /// What the viewport can show now (pixels per local unit at the focal point, triangle budget
  /// for its size): what a worker needs to build a display mesh.
  DisplayDetail displayDetail() const;

  /// Issue 12, "zooming in evaluates finer inside the view": the part of the ground the camera
  /// sees, in grid()'s sample-index coordinates {x0, y0, x1, y1} — the bounding box of where the
  /// rays through the viewport's corners, edge midpoints and centre meet the plane of the middle
  /// value. Nullopt unless a height field is shown, or if a ray misses that plane in front of the
  /// eye (the horizon is in view: the whole domain may be visible).
  std::optional<std::array<double, 4>> visibleSampleWindow() const;
  /// Draws \p patch — a finer lattice over part of grid()'s domain (the stream's B-spline
  /// evaluated there), its first point at sample-index position \p first of grid() — in place
  /// of the height field inside its extent. Null removes it. Only drawn over a height field; kept
  /// across grids of the same dims (later channels) and dropped by a grid of other dims.
  void setDetailPatch(std::shared_ptr<const grid::Grid> patch, std::array<double, 2> first);
  /// The patch drawn (null: none).
  const std::shared_ptr<const grid::Grid>& detailPatch() const { return m_detail; }
  /// Vertical exaggeration of the height field (1 for slices).
  double verticalExaggeration() const { return m_exaggeration; }
  /// Rebuilds the height field with \p factor (> 0) and refits the camera's scene bounds.
  void setVerticalExaggeration(double factor);

  /// The document whose polylines, ellipses and isolines the viewport draws (sample-index
  /// coordinates) and on which its tools push their undo commands. Without one the viewport uses
  /// a document of its own. The viewport keeps no copy: it reads the document when it draws.
  void setDocument(Document* document);
  Document* document() const { return m_document; }
  /// The overlays drawn: the document's polylines and ellipses.
  const std::vector<ConstraintPath>& constraints() const;
  const std::vector<EllipseRegion>& regions() const;
  /// Which overlays are drawn.
  void setOverlayVisibility(bool constraints, bool regions, bool isolines);
  bool constraintsShown() const { return m_showConstraints; }
  bool regionsShown() const { return m_showRegions; }
  /// Edges over the surface (the E key).
  void setWireframe(bool on);
  bool wireframe() const { return m_renderer.wireframe(); }
  /// The colour bar in the lower right corner.
  void setColorBarVisible(bool on);
  bool colorBarVisible() const { return m_colorBar; }

  /// The tool of the left mouse button.
  void setTool(Tool tool);
  Tool tool() const { return m_tool; }
  /// The tools (tool.hpp): they turn the left button and the keys into undo commands on the
  /// document.
  PolylineTool& polylineTool() const { return *m_polylineTool; }
  EllipseTool& ellipseTool() const { return *m_ellipseTool; }
  /// Width (samples) of polylines the Polyline tool finishes.
  void setNewConstraintWidth(double width) { m_polylineTool->setNewWidth(width); }
  /// Falloff (samples) of ellipses the Ellipse tool places.
  void setNewRegionFalloff(double falloff) { m_ellipseTool->setNewFalloff(falloff); }
  /// Points of the unfinished polyline.
  const std::vector<std::array<double, 2>>& draftPolyline() const { return m_polylineTool->draft(); }
  /// Finishes the unfinished polyline (as Enter does); false if it has no point.
  bool finishPolyline() { return m_polylineTool->finish(); }
  /// Index of the selected constraint (−1: none) and region (−1: none).
  int selectedConstraint() const { return m_polylineTool->selected(); }
  int selectedRegion() const { return m_ellipseTool->selected(); }
  /// A tool's preview or selection changed: draws the overlays again.
  void toolChanged();

  /// The camera (call update() after changing it directly).
  Camera& camera() { return m_camera; }
  /// The camera.
  const Camera& camera() const { return m_camera; }
  /// True once the user (or setCameraState) moved the camera since the last reset.
  bool cameraTouched() const { return m_cameraTouched; }
  /// Camera pose for the project; restoring it marks the camera as touched.
  CameraState cameraState() const;
  void setCameraState(const CameraState& state);
  /// Looks at the whole scene from the home view (Enter).
  void resetView();
  /// Looks at the whole scene from \p view.
  void setStandardView(StandardView view);

  /// The point of the surface (or slice) under widget position \p pos, in sample-index
  /// coordinates (x, y, value) for height fields and (x, y, z) for slices; nullopt if the ray
  /// misses. Height fields are intersected with the bilinear interpolant of grid().
  std::optional<std::array<double, 3>> pick(const QPointF& pos) const;
  /// Widget position of sample-index point (x, y) on the surface (tests, handles).
  QPointF widgetPosition(double x, double y) const;
  /// Widget position of sample-index point (x, y, z) (for height fields z is the value).
  QPointF widgetPosition(double x, double y, double z) const;
  /// The value of the data at sample-index (x, y) (bilinear; NaN outside).
  double valueAt(double x, double y) const;

  /// The view actions (reset, front, back, right, left, top, bottom, edges), with their
  /// shortcuts active while the viewport has focus; the main window lists them in its View menu.
  const std::vector<QAction*>& viewActions() const { return m_viewActions; }

  /// Empty, or why OpenGL could not be set up (the viewport then paints only the background).
  const QString& renderError() const { return m_renderError; }
  /// "renderer, OpenGL version" once initialized.
  QString contextDescription() const { return m_renderer.contextDescription(); }

  /// Where the last paintGL spent its time (ms): uploading pending geometry (buffers, slice
  /// texture) and drawing. CPU time as the driver returns unless setPaintProfiling(true), which
  /// waits for the renderer to finish (glFinish) after each part so the times are the whole cost.
  struct PaintTiming {
    double uploadMs = 0;
    double drawMs = 0;
    std::size_t uploadedBytes = 0; ///< geometry bytes handed to OpenGL in that paint
  };
  const PaintTiming& lastPaintTiming() const { return m_paintTiming; }
  /// Waits for the GPU after the upload and after the draw of each paint (measurement only:
  /// it makes every frame synchronous).
  void setPaintProfiling(bool on) { m_paintProfiling = on; }

  /// Quiet time after a camera move before viewSettled.
  static constexpr int kViewSettleMs = 250;

  /// A size that suits a first window.
  QSize sizeHint() const override { return {1024, 700}; }

signals:
  /// The grid, mesh, slice or exaggeration shown changed.
  void sceneChanged();
  /// OpenGL initialization failed; \p message says why (also in renderError()).
  void renderFailed(const QString& message);
  /// The data under the cursor: sample-index point (x, y, value or z); valid = false off the data.
  void probed(bool valid, double x, double y, double value);
  /// The user moved the camera.
  void cameraMoved();
  /// The display mesh drawn was made for a coarser view than the current one (zoomed in, or a
  /// larger exaggeration) and a finer one fits the budget: the owner should prepare the surface
  /// again with displayDetail(). Emitted once per prepared surface.
  void displayDetailWanted();
  /// The camera has not moved for kViewSettleMs after it last did: the owner may evaluate a
  /// finer patch for visibleSampleWindow() (setDetailPatch).
  void viewSettled();

protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  enum class Drag { None, Rotate, Pan, Zoom, Tool };

  void createViewActions();
  void rebuildSurface();
  void fitUntouchedCamera();
  void rebuildOverlays();
  void releaseGl();
  void prepareReupload();
  void paintColorBar();
  QMatrix4x4 viewProjection() const;
  std::size_t displayVertexBudget() const;
  static constexpr std::size_t kMinDisplayVertices = 65'536;
  std::vector<QVector3D> drape(const std::vector<std::array<double, 2>>& points, bool closed) const;
  /// The tool of the left button (null for Navigate).
  ui::Tool* activeTool() const;

  std::shared_ptr<const grid::Grid> m_grid;
  std::shared_ptr<const mesh::TriMesh> m_mesh;
  std::shared_ptr<const LatticeTerrain> m_terrain; ///< shown instead of m_mesh (setGrid)
  /// What the surface is built from: m_mesh or m_terrain (PreparedSurface::source), or null.
  const void* surfaceSource() const;
  /// Triangles of m_mesh or m_terrain (without building the terrain's mesh).
  std::size_t meshFaces() const;
  std::shared_ptr<const PreparedSurface> m_prepared;
  std::shared_ptr<const mesh::CurveInsertion> m_curve;
  std::shared_ptr<const grid::Grid> m_curveReference;
  CurveFrame m_curveFrame;
  std::optional<std::pair<double, double>> m_valueRange;
  DisplayMode m_mode = DisplayMode::Empty;
  double m_exaggeration = 1.0;
  bool m_exaggerationFixed = false;
  std::size_t m_sliceIndex = 0;
  int m_sliceAxis = 2;
  long m_sliceRequest = -1; ///< setSlice's index (−1: middle)
  bool m_sliceWithMesh = true;
  bool m_sliceShown = false;
  /// The slice with a volume's mesh: m_pendingSlice and the scene bounds.
  void addSliceToMesh();
  /// m_sliceIndex for m_grid from the request.
  void resolveSlice();
  /// Value of the volume at the sample nearest to sample-index point \p p; NaN outside.
  double volumeValue(const std::array<double, 3>& p) const;
  std::size_t m_triangleCount = 0;
  std::size_t m_drawnTriangles = 0;
  bool m_displayMesh = false;        ///< a display mesh is drawn for m_mesh
  bool m_softwareRenderer = false;   ///< GL_RENDERER is a software rasteriser (set in initializeGL)
  bool m_interactiveLevelOfDetail = true;
  double m_displayMaxError = 0;      ///< its vertical error, data units
  double m_displayBuiltErrorPixels = 0; ///< that error on screen when it was made
  bool m_detailRequested = false;    ///< displayDetailWanted emitted for it
  /// Emits displayDetailWanted if the display mesh is too coarse for the current view.
  void checkDisplayDetail();
  std::shared_ptr<const grid::Grid> m_detail; ///< setDetailPatch's patch
  std::array<double, 2> m_detailFirst{0, 0};
  std::optional<SurfaceMesh> m_pendingDetail; ///< built, not yet uploaded (empty: remove the patch)
  /// m_pendingDetail for m_detail in the current frame (an empty mesh when it is not drawn).
  void rebuildDetail();
  class QTimer* m_settleTimer = nullptr;
  /// After every camera move: cameraMoved, the display mesh's detail check, the settle timer.
  void cameraChanged();
  std::size_t m_surfaceStride = 1; ///< sample step of the height field drawn
  SampleFrame m_frame;
  std::optional<SurfaceMesh> m_pendingSurface; ///< built, not yet uploaded
  std::optional<SliceImage> m_pendingSlice;
  std::optional<LineSet> m_pendingLines;
  bool m_pendingClear = false;
  bool m_reuploadNeeded = false; ///< the GL context was lost since the last upload

  Document* m_document = nullptr; ///< observed, never copied
  QMetaObject::Connection m_documentConnections[4];
  /// Shows the document's view options and its grid and mesh (on its dataset, results and view
  /// signals).
  void showDocument();
  bool m_showConstraints = true, m_showRegions = true, m_showIsolines = true;
  bool m_colorBar = true;
  QString m_colorMap = "terrain";
  QString m_colorBarKey; ///< range and size of the colour bar image the renderer has

  Tool m_tool = Tool::Navigate;
  std::unique_ptr<PolylineTool> m_polylineTool;
  std::unique_ptr<EllipseTool> m_ellipseTool;

  Camera m_camera;
  SceneRenderer m_renderer;
  PaintTiming m_paintTiming;
  bool m_paintProfiling = false;
  QString m_renderError;
  bool m_cameraTouched = false; ///< moved by the user since the last reset

  Drag m_drag = Drag::None;
  QPoint m_lastMouse;
  std::vector<QAction*> m_viewActions;
};

} // namespace splinewave::ui
