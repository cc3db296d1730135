// SPDX-License-Identifier: AGPL-3.0-or-later
// Default OpenGL surface format of the studio.
#include "splinewave/ui/surface_format.hpp"

namespace splinewave::ui {

QSurfaceFormat studioSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  return format;
}

void setDefaultSurfaceFormat() { QSurfaceFormat::setDefaultFormat(studioSurfaceFormat()); }

} // namespace splinewave::ui
