// SPDX-License-Identifier: AGPL-3.0-or-later
// Headless one-frame rendering of the studio viewport.
#include "splinewave/ui/screenshot.hpp"

#include "splinewave/error.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/viewport.hpp"

#include <QApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QFileInfo>
#include <QImageWriter>
#include <QWindow>

#include <cmath>

namespace splinewave::ui {

void sizeForScreenshot(MainWindow& window, const QSize& size) {
  window.viewport()->setInteractiveLevelOfDetail(false); // one frame: draw every isosurface triangle
  const qreal ratio = window.devicePixelRatioF();
  window.viewport()->setFixedSize(QSize(int(std::ceil(size.width() / ratio)),
                                        int(std::ceil(size.height() / ratio))));
}

QImage renderScreenshot(MainWindow& window, const QSize& size) {
  Viewport* viewport = window.viewport();
  sizeForScreenshot(window, size);
  window.show();
  // Wait (at most 10 s) until the window is mapped and the viewport has initialized OpenGL.
  const QDeadlineTimer deadline(10000);
  while (!deadline.hasExpired() &&
         !(window.windowHandle() && window.windowHandle()->isExposed() && viewport->isValid())) {
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  }
  QImage image = viewport->grabFramebuffer(); // initializes GL if needed and paints one frame
  if (!viewport->renderError().isEmpty())
    throw Error("cannot render: " + viewport->renderError().toStdString());
  if (image.isNull()) throw Error("cannot render: the viewport produced no image (no OpenGL?)");
  if (image.size() != size)
    image = image.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  image.setDevicePixelRatio(1.0);
  return image;
}

void writeScreenshot(const QImage& image, const QString& path) {
  const QFileInfo info(path);
  const std::string file = path.toStdString();
  if (!info.absoluteDir().exists()) throw FileError(file, "the directory does not exist");
  if (info.isDir()) throw FileError(file, "is a directory");
  QByteArray format = QImageWriter::imageFormatsForMimeType("image/png").value(0, "png");
  const QByteArray suffix = info.suffix().toLower().toLatin1();
  if (QImageWriter::supportedImageFormats().contains(suffix)) format = suffix;
  QImageWriter writer(path, format);
  if (!writer.write(image))
    throw FileError(file, "cannot write image: " + writer.errorString().toStdString());
}

} // namespace splinewave::ui
