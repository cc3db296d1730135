// SPDX-License-Identifier: AGPL-3.0-or-later
// The Polyline tool: constraint polylines drawn, moved and deleted as undo commands.
#include "splinewave/ui/document.hpp"
#include "splinewave/ui/tool.hpp"
#include "splinewave/ui/viewport.hpp"

#include <QObject>

#include <cmath>

namespace splinewave::ui {

bool PolylineTool::mousePress(const QPointF& pos) {
  const auto& constraints = document().constraints();
  for (std::size_t i = 0; i < constraints.size() && m_viewport.constraintsShown(); ++i) {
    const auto& points = constraints[i].points;
    for (std::size_t v = 0; v < points.size(); ++v) {
      if (pixelDistance(m_viewport.widgetPosition(points[v][0], points[v][1]), pos) <= kPickRadiusPixels) {
        m_selected = int(i);
        m_dragVertex = int(v);
        m_vertexPreview.reset();
        changed();
        return true;
      }
    }
  }
  if (const auto hit = m_viewport.pick(pos)) {
    const std::array<double, 2> p{(*hit)[0], (*hit)[1]};
    m_selected = -1;
    if (m_draft.empty() || pixelDistance(m_viewport.widgetPosition(m_draft.back()[0], m_draft.back()[1]), pos) > 2.0)
      m_draft.push_back(p);
    changed();
  }
  return true;
}

void PolylineTool::mouseMove(const QPointF& pos) {
  if (m_dragVertex < 0) return;
  if (const auto hit = m_viewport.pick(pos)) {
    m_vertexPreview = std::array<double, 2>{(*hit)[0], (*hit)[1]};
    changed();
  }
}

void PolylineTool::mouseRelease(const QPointF& pos) {
  mouseMove(pos);
  const int index = m_selected, vertex = m_dragVertex;
  const auto to = m_vertexPreview;
  m_vertexPreview.reset();
  m_dragVertex = -1;
  changed();
  auto c = document().constraints();
  if (!to || vertex < 0 || index < 0 || index >= int(c.size()) || vertex >= int(c[std::size_t(index)].points.size()))
    return;
  c[std::size_t(index)].points[std::size_t(vertex)] = *to;
  document().editGeometry(QObject::tr("Move Polyline Vertex"), std::move(c), document().regions());
}

bool PolylineTool::mouseDoubleClick(const QPointF&) {
  finish();
  return true;
}

bool PolylineTool::finish() {
  if (m_draft.empty()) return false;
  ConstraintPath path;
  path.points = std::move(m_draft);
  path.width = m_newWidth;
  m_draft.clear();
  changed();
  auto c = document().constraints();
  c.push_back(std::move(path));
  document().editGeometry(QObject::tr("Add Polyline"), std::move(c), document().regions());
  return true;
}

bool PolylineTool::key(int key) {
  if ((key == Qt::Key_Delete || key == Qt::Key_Backspace) && m_selected >= 0) {
    auto c = document().constraints();
    if (m_selected < int(c.size())) {
      c.erase(c.begin() + m_selected);
      document().editGeometry(QObject::tr("Delete Polyline"), std::move(c), document().regions());
    }
    return true;
  }
  if (key == Qt::Key_Escape && !m_draft.empty()) {
    m_draft.clear();
    changed();
    return true;
  }
  return false;
}

void PolylineTool::reset() {
  m_draft.clear();
  m_dragVertex = -1;
  m_vertexPreview.reset();
}

void PolylineTool::geometryChanged() {
  if (m_selected >= int(document().constraints().size())) m_selected = -1;
}

bool PolylineTool::drawsConstraint(std::size_t index) const { return int(index) == m_selected; }

void PolylineTool::paint(OverlayPainter& painter, bool) const {
  const auto& constraints = document().constraints();
  if (m_selected >= 0 && m_selected < int(constraints.size())) {
    const ConstraintPath& c = constraints[std::size_t(m_selected)];
    std::vector<std::array<double, 2>> points = c.points;
    if (m_vertexPreview && m_dragVertex >= 0 && m_dragVertex < int(points.size()))
      points[std::size_t(m_dragVertex)] = *m_vertexPreview;
    if (m_viewport.constraintsShown()) {
      painter.polyline(points, c.closed, kSelectedOverlayColor);
      painter.markers(points, 1.0f, kSelectedOverlayColor);
    }
  }
  if (!m_draft.empty()) {
    painter.polyline(m_draft, false, kDraftOverlayColor);
    painter.markers(m_draft, 1.0f, kDraftOverlayColor);
  }
}

} // namespace splinewave::ui
