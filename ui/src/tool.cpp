// SPDX-License-Identifier: AGPL-3.0-or-later
// The tools' common part: redrawing the viewport's overlays.
#include "splinewave/ui/tool.hpp"

#include "splinewave/ui/viewport.hpp"

#include <cmath>

namespace splinewave::ui {

void Tool::changed() const { m_viewport.toolChanged(); }

double Tool::pixelDistance(const QPointF& a, const QPointF& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

} // namespace splinewave::ui
