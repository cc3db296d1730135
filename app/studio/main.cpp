// SPDX-License-Identifier: AGPL-3.0-or-later
// splinewave-studio [FILE] [--full-resolution] [--screenshot OUT.png [--size WIDTHxHEIGHT] [--channels K | --first-picture]
//                   [--channel-costs]]
// Interactive: opens the main window (and FILE: a grid, .swv stream or .swproj project). With
// --screenshot: opens FILE, computes (compression and reconstruction, from the first K channels
// if asked), renders one frame, writes the image and exits 0, or prints the problem and exits
// non-zero (1: file, project, compression or rendering error, 2: bad command line). With
// --channel-costs it then plays the stream again one channel at a time (as the Stream panel's
// Step does) and prints one JSON line per channel: what refining, meshing (a progressive step:
// the snapshot of its lattice triangles, no mesh) and preparing the viewport geometry took on the
// worker and applying it on the GUI thread (ms).
#include "splinewave/error.hpp"
#include "splinewave/util/allocator_tuning.hpp"
#include "splinewave/ui/computation.hpp"
#include "splinewave/ui/main_window.hpp"
#include "splinewave/ui/panels.hpp"
#include "splinewave/ui/stream_player.hpp"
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

/// Plays \p window's stream from the start one channel at a time and prints each one's cost.
void printChannelCosts(splinewave::ui::MainWindow& window) {
  QMetaObject::invokeMethod(window.streamPanel(), "resetRequested");
  window.waitForIdle();
  splinewave::ui::StreamPlayer* player = window.streamPlayer();
  while (player->totalBytes() > 0 && !player->atEnd()) {
    QMetaObject::invokeMethod(window.streamPanel(), "stepRequested");
    window.waitForIdle();
  }
  for (const auto& k : window.computation()->channelCosts()) {
    // total: the channel's wall time on the worker + applying it
    const splinewave::ui::WorkTime total{k.workerMs + k.apply.wallMs,
                                         k.refine.cpuMs + k.mesh.cpuMs + k.geometry.cpuMs + k.apply.cpuMs};
    std::printf("{\"channels\": %d, \"triangles\": %zu", k.channels, k.triangles);
    for (const auto& [name, t] : {std::pair{"refine", k.refine}, {"mesh", k.mesh}, {"geometry", k.geometry},
                                  {"apply", k.apply}, {"total", total}})
      std::printf(", \"%s_ms\": %.3f, \"%s_cpu_ms\": %.3f", name, t.wallMs, name, t.cpuMs);
    std::printf(", \"worker_ms\": %.3f}\n", k.workerMs);
  }
  std::fflush(stdout);
}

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
      if (options.channelCosts) printChannelCosts(window);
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
