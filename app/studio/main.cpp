// SPDX-License-Identifier: AGPL-3.0-or-later
// splinewave-studio [FILE] [--full-resolution] [--screenshot OUT.png [--size WIDTHxHEIGHT] [--channels K | --first-picture]]
// Interactive: opens the main window (and FILE: a grid, .swv stream or .swproj project). With
// --screenshot: opens FILE, computes (compression and reconstruction, from the first K channels
// if asked), renders one frame, writes the image and exits 0, or prints the problem and exits
// non-zero (1: file, project, compression or rendering error, 2: bad command line).
#include "splinewave/error.hpp"
#include "splinewave/util/allocator_tuning.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/latest_job.hpp"
#include "splinewave/ui/screenshot.hpp"
#include "splinewave/ui/studio_options.hpp"
#include "splinewave/ui/surface_format.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>

#include <limits>

#include <cstdio>

namespace {

void printError(const QString& message) {
  std::fprintf(stderr, "splinewave-studio: error: %s\n", message.toLocal8Bit().constData());
}

} // namespace

int main(int argc, char* argv[]) {
  splinewave::util::tuneAllocator(argv);
  splinewave::ui::setDefaultSurfaceFormat(); // before QApplication
  QApplication app(argc, argv);
  QApplication::setApplicationName("splinewave-studio");
  QApplication::setApplicationVersion(splinewave::ui::studioVersion());
  QApplication::setOrganizationName("Splinewave");

  splinewave::ui::StudioOptions options;
  try {
    options = splinewave::ui::parseStudioArguments(QApplication::arguments());
  } catch (const splinewave::Error& e) {
    printError(QString::fromStdString(e.what()));
    std::fprintf(stderr, "Try 'splinewave-studio --help'.\n");
    return 2;
  }
  if (options.showHelp) {
    std::printf("%s", options.helpText.toLocal8Bit().constData());
    return 0;
  }
  if (options.showVersion) {
    std::printf("splinewave-studio %s\n", splinewave::ui::studioVersion().toLocal8Bit().constData());
    return 0;
  }

  splinewave::ui::MainWindow window;
  window.setFullResolution(options.fullResolution);
  if (!options.screenshotPath.isEmpty()) {
    splinewave::ui::LatestJob::setLowerPriority(false); // headless: nothing to keep responsive
    window.setErrorDialogsEnabled(false);
    QString backgroundError;
    QObject::connect(&window, &splinewave::ui::MainWindow::errorReported, &window,
                     [&backgroundError](const QString& m) { if (backgroundError.isEmpty()) backgroundError = m; });
    try {
      splinewave::ui::sizeForScreenshot(window, options.size); // display meshes for the image's size
      // A viewed stream: the channel count asked for in one step, not every channel in turn.
      window.setOpenChannels(options.firstPicture ? 1 : options.channels > 0 ? options.channels : std::numeric_limits<int>::max());
      if (options.firstPicture) window.setAutoCompress(false); // nothing in the background
      QElapsedTimer clock;
      clock.start();
      if (options.file.endsWith(".swproj", Qt::CaseInsensitive))
        window.loadProject(options.file);
      else
        window.loadFile(options.file);
      if (!options.firstPicture) window.waitForIdle();
      if (options.channels > 0) {
        window.showChannels(options.channels);
        window.waitForIdle();
      }
      if (!backgroundError.isEmpty()) throw std::runtime_error(backgroundError.toStdString());
      const QImage image = splinewave::ui::renderScreenshot(window, options.size);
      if (options.firstPicture) // what a benchmark reads: opening to a rendered picture, without the process start
        std::printf("first picture of %s in %.1f ms\n", options.file.toLocal8Bit().constData(),
                    double(clock.nsecsElapsed()) / 1e6);
      splinewave::ui::writeScreenshot(image, options.screenshotPath);
    } catch (const std::exception& e) {
      printError(QString::fromStdString(e.what()));
      return 1;
    }
    return 0;
  }

  window.show();
  window.setBackgroundOpen(true); // interactive: a grid file is read off the GUI thread
  if (!options.file.isEmpty()) {
    // Open after the event loop starts, so the error dialog (if any) has a visible parent.
    QTimer::singleShot(0, &window, [&window, file = options.file] { window.openFile(file); });
  }
  return QApplication::exec();
}
