// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// The OpenGL format every studio viewport uses.
#include <QSurfaceFormat>

namespace splinewave::ui {

/// OpenGL 3.3 core profile, 24-bit depth, 8-bit stencil, 4× multisampling.
QSurfaceFormat studioSurfaceFormat();

/// Makes studioSurfaceFormat() the default. Call before constructing the QApplication (Qt reads
/// the default when it creates the shared context).
void setDefaultSurfaceFormat();

} // namespace splinewave::ui
