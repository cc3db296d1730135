// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Headless rendering: one frame of a MainWindow's viewport into an image, and writing it.
/// Works with the normal window on any X server, Xvfb included (the viewport renders into its
/// own framebuffer object, so the window need not fit the screen).
#include <QImage>
#include <QSize>
#include <QString>

namespace splinewave::ui {

class MainWindow;

/// Shows \p window with its viewport at \p size device pixels, waits until it is exposed and
/// returns the viewport's grabFramebuffer(), scaled to \p size if the device pixel ratio made it
/// differ. Throws splinewave::Error if OpenGL could not be initialized or nothing was rendered.
QImage renderScreenshot(MainWindow& window, const QSize& size);

/// Gives \p window's viewport the size of a screenshot of \p size device pixels now (the window
/// stays hidden), so that work submitted before renderScreenshot — e.g. a display mesh sized to
/// the viewport's triangle budget — is made for the image's size.
void sizeForScreenshot(MainWindow& window, const QSize& size);

/// Writes \p image to \p path (format from the extension, PNG if none is recognised). Throws
/// splinewave::FileError naming the path if the directory does not exist or writing fails.
void writeScreenshot(const QImage& image, const QString& path);

} // namespace splinewave::ui
