// SPDX-License-Identifier: AGPL-3.0-or-later
// The Ellipse tool: local-oracle regions placed, edited by handles and deleted as undo commands.
#include "splinewave/ui/document.hpp"
#include "splinewave/ui/tool.hpp"
#include "splinewave/ui/viewport.hpp"

#include <QObject>

#include <cmath>

namespace splinewave::ui {

namespace {

/// True if sample-index point \p p lies inside \p e.
bool inside(const EllipseRegion& e, const std::array<double, 2>& p) {
  const double c = std::cos(e.rotation), s = std::sin(e.rotation);
  const double dx = p[0] - e.center[0], dy = p[1] - e.center[1];
  const double u = (dx * c + dy * s) / e.semiAxes[0], v = (-dx * s + dy * c) / e.semiAxes[1];
  return u * u + v * v <= 1;
}

} // namespace

std::vector<std::array<double, 2>> EllipseTool::outline(const EllipseRegion& e) {
  std::vector<std::array<double, 2>> points;
  const double c = std::cos(e.rotation), s = std::sin(e.rotation);
  constexpr int kSegments = 72;
  for (int k = 0; k < kSegments; ++k) {
    const double t = 2 * 3.14159265358979323846 * k / kSegments;
    const double u = e.semiAxes[0] * std::cos(t), v = e.semiAxes[1] * std::sin(t);
    points.push_back({e.center[0] + c * u - s * v, e.center[1] + s * u + c * v});
  }
  return points;
}

std::array<std::array<double, 2>, 4> EllipseTool::handles(const EllipseRegion& e) {
  const double c = std::cos(e.rotation), s = std::sin(e.rotation);
  const auto& m = e.center;
  return {{{m[0], m[1]},
           {m[0] + c * e.semiAxes[0], m[1] + s * e.semiAxes[0]},
           {m[0] - s * e.semiAxes[1], m[1] + c * e.semiAxes[1]},
           {m[0] - c * e.semiAxes[0], m[1] - s * e.semiAxes[0]}}};
}

bool EllipseTool::mousePress(const QPointF& pos) {
  // A handle of the selected region, else a new ellipse or a selection.
  const auto& regions = document().regions();
  if (m_selected >= 0 && m_selected < int(regions.size())) {
    const auto hs = handles(regions[std::size_t(m_selected)]);
    const Handle kinds[4] = {Handle::Center, Handle::Axis0, Handle::Axis1, Handle::Rotate};
    for (int k = 3; k >= 0; --k) {
      if (pixelDistance(m_viewport.widgetPosition(hs[std::size_t(k)][0], hs[std::size_t(k)][1]), pos) <= kPickRadiusPixels) {
        m_drag = Drag::Handle;
        m_handle = kinds[k];
        m_preview = regions[std::size_t(m_selected)];
        if (const auto hit = m_viewport.pick(pos)) m_dragStart = {(*hit)[0], (*hit)[1]};
        return true;
      }
    }
  }
  if (const auto hit = m_viewport.pick(pos)) {
    m_drag = Drag::New;
    m_dragStart = {(*hit)[0], (*hit)[1]};
    EllipseRegion e;
    e.center = m_dragStart;
    e.semiAxes = {1, 1};
    e.falloff = m_newFalloff;
    m_preview = e;
  }
  return true;
}

void EllipseTool::mouseMove(const QPointF& pos) {
  const auto hit = m_viewport.pick(pos);
  if (!hit || !m_preview) return;
  const std::array<double, 2> p{(*hit)[0], (*hit)[1]};
  const auto& regions = document().regions();
  if (m_drag == Drag::New) {
    m_preview->semiAxes = {std::max(1.0, std::abs(p[0] - m_dragStart[0])), std::max(1.0, std::abs(p[1] - m_dragStart[1]))};
  } else if (m_drag == Drag::Handle && m_selected >= 0 && m_selected < int(regions.size())) {
    const EllipseRegion& base = regions[std::size_t(m_selected)];
    const double dx = p[0] - base.center[0], dy = p[1] - base.center[1];
    const double c = std::cos(base.rotation), s = std::sin(base.rotation);
    switch (m_handle) {
    case Handle::Center:
      m_preview->center = {base.center[0] + p[0] - m_dragStart[0], base.center[1] + p[1] - m_dragStart[1]};
      break;
    case Handle::Axis0:
      m_preview->semiAxes[0] = std::max(1.0, dx * c + dy * s);
      break;
    case Handle::Axis1:
      m_preview->semiAxes[1] = std::max(1.0, -dx * s + dy * c);
      break;
    case Handle::Rotate: // the −axis-0 end follows the cursor
      m_preview->rotation = std::atan2(-dy, -dx);
      break;
    }
  }
  changed();
}

void EllipseTool::mouseRelease(const QPointF& pos) {
  mouseMove(pos);
  const Drag drag = m_drag;
  m_drag = Drag::None;
  std::optional<EllipseRegion> edited = std::move(m_preview);
  m_preview.reset();
  auto regions = document().regions();
  if (drag == Drag::New && edited) {
    if (edited->semiAxes[0] <= 1.0 && edited->semiAxes[1] <= 1.0) {
      // A click, not a drag: select the ellipse under it (if any).
      m_selected = -1;
      for (std::size_t i = 0; i < regions.size(); ++i)
        if (inside(regions[i], edited->center)) m_selected = int(i);
      changed();
      return;
    }
    m_selected = int(regions.size());
    regions.push_back(*edited);
    document().editGeometry(QObject::tr("Place Ellipse"), document().constraints(), std::move(regions));
  } else if (drag == Drag::Handle && edited && m_selected >= 0 && m_selected < int(regions.size())) {
    regions[std::size_t(m_selected)] = *edited;
    document().editGeometry(QObject::tr("Edit Ellipse"), document().constraints(), std::move(regions));
  }
  changed();
}

bool EllipseTool::key(int key) {
  if ((key == Qt::Key_Delete || key == Qt::Key_Backspace) && m_selected >= 0) {
    auto r = document().regions();
    if (m_selected < int(r.size())) {
      r.erase(r.begin() + m_selected);
      document().editGeometry(QObject::tr("Delete Ellipse"), document().constraints(), std::move(r));
    }
    return true;
  }
  return false;
}

void EllipseTool::reset() {
  m_drag = Drag::None;
  m_preview.reset();
}

void EllipseTool::geometryChanged() {
  if (m_selected >= int(document().regions().size())) m_selected = -1;
}

bool EllipseTool::drawsRegion(std::size_t index) const { return int(index) == m_selected; }

void EllipseTool::paint(OverlayPainter& painter, bool active) const {
  const auto& regions = document().regions();
  const bool editing = m_preview && m_drag == Drag::Handle;
  if (m_selected >= 0 && m_selected < int(regions.size()) && !editing && m_viewport.regionsShown()) {
    const EllipseRegion& e = regions[std::size_t(m_selected)];
    painter.polyline(outline(e), true, kSelectedOverlayColor);
    if (active) {
      const auto hs = handles(e);
      painter.markers({hs.begin(), hs.end()}, 1.5f, kSelectedOverlayColor);
    }
  }
  if (m_preview) {
    painter.polyline(outline(*m_preview), true, kSelectedOverlayColor);
    const auto hs = handles(*m_preview);
    painter.markers({hs.begin(), hs.end()}, 1.5f, kSelectedOverlayColor);
  }
}

} // namespace splinewave::ui
