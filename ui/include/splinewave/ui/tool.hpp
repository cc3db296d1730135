// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The viewport's editing tools (issue 10): each turns mouse and key events on the viewport
/// into undo commands on the Document (as avogadrolibs' tool plugins do) and draws its own
/// preview. The Viewport forwards the left button and the keys to the active tool; navigation
/// (rotate, pan, zoom) stays in the Viewport.
#include "splinewave/ui/project.hpp"

#include <QPointF>
#include <QVector3D>

#include <array>
#include <optional>
#include <vector>

namespace splinewave::ui {

class Document;
class Viewport;

/// Where a tool draws its preview: polylines and markers in sample-index (x, y), draped over
/// the surface by the viewport.
class OverlayPainter {
public:
  virtual ~OverlayPainter() = default;
  virtual void polyline(const std::vector<std::array<double, 2>>& points, bool closed, const QVector3D& color) = 0;
  /// A marker at each of \p points, \p scale times the viewport's marker size.
  virtual void markers(const std::vector<std::array<double, 2>>& points, float scale, const QVector3D& color) = 0;
};

/// Colours of the overlays.
inline const QVector3D kConstraintOverlayColor(0.95f, 0.2f, 0.85f);
inline const QVector3D kSelectedOverlayColor(1.0f, 0.95f, 0.2f);
inline const QVector3D kDraftOverlayColor(0.2f, 0.95f, 1.0f);
inline const QVector3D kRegionOverlayColor(1.0f, 0.55f, 0.1f);
/// The polylines an opened stream carries (read-only; Document::streamConstraints).
inline const QVector3D kStreamConstraintColor(0.55f, 0.35f, 1.0f);

/// The interface of a tool. Positions are widget coordinates of the viewport.
class Tool {
public:
  Tool(Viewport& viewport, Document*& document) : m_viewport(viewport), m_document(document) {}
  virtual ~Tool() = default;
  Tool(const Tool&) = delete;
  Tool& operator=(const Tool&) = delete;

  /// Left button pressed at \p pos; false lets the viewport navigate instead.
  virtual bool mousePress(const QPointF& pos) = 0;
  /// The mouse moved with the button held after a press the tool took.
  virtual void mouseMove(const QPointF& pos) = 0;
  /// The button was released after a press the tool took.
  virtual void mouseRelease(const QPointF& pos) = 0;
  /// A double click; true if taken.
  virtual bool mouseDoubleClick(const QPointF&) { return false; }
  /// Key \p key (Qt::Key); true if taken.
  virtual bool key(int key) = 0;
  /// Forgets what is in progress (tool switched, dataset replaced).
  virtual void reset() = 0;
  /// The document's geometry changed: drop selections that no longer exist.
  virtual void geometryChanged() = 0;
  /// Draws the tool's selection and preview (draft, the shape being edited; handles while it is
  /// the \p active tool).
  virtual void paint(OverlayPainter& painter, bool active) const = 0;
  /// True if the tool draws polyline \p index itself (selected) instead of the viewport.
  virtual bool drawsConstraint(std::size_t) const { return false; }
  /// True if the tool draws ellipse \p index itself (selected) instead of the viewport.
  virtual bool drawsRegion(std::size_t) const { return false; }
  /// Drops the selection (another tool selected something).
  virtual void clearSelection() = 0;

protected:
  /// Widget distance in pixels within which a press grabs a vertex or handle.
  static constexpr double kPickRadiusPixels = 9.0;
  /// Redraws the overlays.
  void changed() const;
  /// Distance in pixels between widget positions.
  static double pixelDistance(const QPointF& a, const QPointF& b);
  Document& document() const { return *m_document; }
  Viewport& m_viewport;

private:
  Document*& m_document; ///< the viewport's, followed if it changes
};

/// Draws a polyline by clicks (double click or Enter finishes, Escape drops it), drags its
/// vertices, deletes the selected one (Delete); each finished edit is one undo command.
class PolylineTool : public Tool {
public:
  using Tool::Tool;
  bool mousePress(const QPointF& pos) override;
  void mouseMove(const QPointF& pos) override;
  void mouseRelease(const QPointF& pos) override;
  bool mouseDoubleClick(const QPointF& pos) override;
  bool key(int key) override;
  void reset() override;
  void geometryChanged() override;
  void paint(OverlayPainter& painter, bool active) const override;
  bool drawsConstraint(std::size_t index) const override;
  void clearSelection() override { m_selected = -1; }

  /// Finishes the unfinished polyline (one undo command "Add Polyline"); false if none.
  bool finish();
  /// Points of the unfinished polyline.
  const std::vector<std::array<double, 2>>& draft() const { return m_draft; }
  /// The selected polyline (−1: none).
  int selected() const { return m_selected; }
  /// Width (samples) of the polylines it finishes.
  void setNewWidth(double width) { m_newWidth = width; }
  double newWidth() const { return m_newWidth; }

private:
  std::vector<std::array<double, 2>> m_draft;
  int m_selected = -1;
  int m_dragVertex = -1;
  std::optional<std::array<double, 2>> m_vertexPreview;
  double m_newWidth = 2.0;
};

/// Drags out an ellipse (local-oracle region), selects one by a click, edits the selected one
/// by its handles (centre, the two semi-axes, rotation), deletes it (Delete); each finished edit
/// is one undo command.
class EllipseTool : public Tool {
public:
  using Tool::Tool;
  bool mousePress(const QPointF& pos) override;
  void mouseMove(const QPointF& pos) override;
  void mouseRelease(const QPointF& pos) override;
  bool key(int key) override;
  void reset() override;
  void geometryChanged() override;
  void paint(OverlayPainter& painter, bool active) const override;
  bool drawsRegion(std::size_t index) const override;
  void clearSelection() override { m_selected = -1; }

  /// The selected ellipse (−1: none).
  int selected() const { return m_selected; }
  /// Falloff (samples) of the ellipses it places.
  void setNewFalloff(double falloff) { m_newFalloff = falloff; }
  double newFalloff() const { return m_newFalloff; }

  /// The outline of \p e (72 points) and its handles: centre, +axis 0, +axis 1, −axis 0 (rotate).
  static std::vector<std::array<double, 2>> outline(const EllipseRegion& e);
  static std::array<std::array<double, 2>, 4> handles(const EllipseRegion& e);

private:
  enum class Drag { None, New, Handle };
  enum class Handle { Center, Axis0, Axis1, Rotate };
  Drag m_drag = Drag::None;
  Handle m_handle = Handle::Center;
  std::array<double, 2> m_dragStart{0, 0};
  std::optional<EllipseRegion> m_preview; ///< the ellipse being placed or edited
  int m_selected = -1;
  double m_newFalloff = 4.0;
};

} // namespace splinewave::ui
