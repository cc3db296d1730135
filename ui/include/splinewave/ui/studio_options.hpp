// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Command line of splinewave-studio:
///   splinewave-studio [FILE] [--screenshot OUT.png [--size WIDTHxHEIGHT] [--channels K]]
/// FILE is a grid, a .swv stream or a .swproj project.
#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

namespace splinewave::ui {

/// What the command line asks for.
struct StudioOptions {
  QString file;             ///< grid to open, empty for none
  QString screenshotPath;   ///< non-empty: render FILE once, write this PNG, exit
  QSize size{1280, 800};    ///< viewport size of the screenshot, device pixels
  int channels = -1;        ///< --channels K: reconstruct from the first K channels (−1: all)
  bool channelCosts = false; ///< --channel-costs: play channel by channel, print each one's cost
  /// --full-resolution: open a stream larger than the screen at its samples (every triangle)
  /// instead of on the display lattice (stream_view.hpp)
  bool fullResolution = false;
  /// --first-picture: the screenshot shows what opening FILE draws first, before the background work
  bool firstPicture = false;
  bool showHelp = false;    ///< --help / -h: print helpText and exit 0
  bool showVersion = false; ///< --version: print the version and exit 0
  QString helpText;         ///< usage, filled in by parseStudioArguments
};

/// The project version, "MAJOR.MINOR.PATCH".
QString studioVersion();

/// Parses "WIDTHxHEIGHT" (e.g. "1280x800", 'X' accepted too) with both sides in 1 … 16384;
/// std::nullopt for anything else.
std::optional<QSize> parseSize(const QString& text);

/// Parses \p arguments (arguments[0] is the program). Throws splinewave::InvalidArgument naming
/// the offending option for unknown options, a bad --size or --channels (a positive integer),
/// --size, --channels or --channel-costs without --screenshot, a
/// screenshot without FILE, or more than one FILE.
StudioOptions parseStudioArguments(const QStringList& arguments);

} // namespace splinewave::ui
