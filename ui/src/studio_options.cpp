// SPDX-License-Identifier: AGPL-3.0-or-later
// Command-line parsing of splinewave-studio.
#include "splinewave/ui/studio_options.hpp"

#include "splinewave/error.hpp"

#include <QCommandLineParser>
#include <QRegularExpression>

namespace splinewave::ui {

QString studioVersion() { return QStringLiteral(SPLINEWAVE_VERSION); }

std::optional<QSize> parseSize(const QString& text) {
  static const QRegularExpression pattern(R"(^\s*(\d{1,5})\s*[xX]\s*(\d{1,5})\s*$)");
  const QRegularExpressionMatch match = pattern.match(text);
  if (!match.hasMatch()) return std::nullopt;
  const int width = match.captured(1).toInt(), height = match.captured(2).toInt();
  constexpr int kMaxSide = 16384;
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) return std::nullopt;
  return QSize(width, height);
}

StudioOptions parseStudioArguments(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Splinewave Studio: inspect uniformly sampled terrain and volume grids.");
  const QCommandLineOption help({"h", "help"}, "Show this help and exit.");
  const QCommandLineOption version("version", "Show the version and exit.");
  const QCommandLineOption screenshot(
      "screenshot", "Render FILE once, write the image to OUT.png and exit (no user interface).",
      "OUT.png");
  const QCommandLineOption size("size", "Screenshot size in pixels (default 1280x800).",
                                "WIDTHxHEIGHT");
  const QCommandLineOption channels(
      "channels", "Screenshot of the reconstruction from the first K channels (default: all).", "K");
  const QCommandLineOption channelCosts(
      "channel-costs", "With --screenshot: play the stream from its first channel one channel at a time and print "
                       "what each cost as one JSON line (refine, mesh, geometry on the worker, apply on the GUI "
                       "thread, ms).");
  const QCommandLineOption fullResolution(
      "full-resolution", "Open a stream larger than the screen at every sample (full-resolution grid, meshes and "
                         "isosurfaces) instead of evaluating it at screen resolution.");
  const QCommandLineOption firstPicture(
      "first-picture", "Screenshot of what opening FILE shows first (a large grid's preview, a stream's first "
                       "channel), without waiting for the compression or the later channels.");
  parser.addOption(help);
  parser.addOption(fullResolution);
  parser.addOption(firstPicture);
  parser.addOption(channels);
  parser.addOption(channelCosts);
  parser.addOption(version);
  parser.addOption(screenshot);
  parser.addOption(size);
  parser.addPositionalArgument("FILE",
                               "Project (.swproj), stream (.swv) or grid (GeoTIFF or any GDAL "
                               "raster, NIfTI, raw) to open.",
                               "[FILE]");

  StudioOptions options;
  options.helpText = parser.helpText();
  if (!parser.parse(arguments)) throw InvalidArgument(parser.errorText().toStdString());
  options.showHelp = parser.isSet(help);
  options.showVersion = parser.isSet(version);
  options.fullResolution = parser.isSet(fullResolution);
  if (options.showHelp || options.showVersion) return options;

  const QStringList files = parser.positionalArguments();
  if (files.size() > 1)
    throw InvalidArgument("one FILE at most, got " + std::to_string(files.size()));
  if (!files.isEmpty()) options.file = files.front();
  options.screenshotPath = parser.value(screenshot);
  if (parser.isSet(screenshot) && options.screenshotPath.isEmpty())
    throw InvalidArgument("--screenshot needs an output file name");
  options.firstPicture = parser.isSet(firstPicture);
  if (options.firstPicture && !parser.isSet(screenshot)) throw InvalidArgument("--first-picture needs --screenshot");
  if (options.firstPicture && parser.isSet(channels)) throw InvalidArgument("--first-picture and --channels exclude each other");
  if (parser.isSet(size)) {
    if (!parser.isSet(screenshot)) throw InvalidArgument("--size needs --screenshot");
    const std::optional<QSize> parsed = parseSize(parser.value(size));
    if (!parsed)
      throw InvalidArgument("--size: expected WIDTHxHEIGHT with sides 1 to 16384, got \"" +
                            parser.value(size).toStdString() + "\"");
    options.size = *parsed;
  }
  if (parser.isSet(channels)) {
    if (!parser.isSet(screenshot)) throw InvalidArgument("--channels needs --screenshot");
    bool ok = false;
    const int k = parser.value(channels).toInt(&ok);
    if (!ok || k < 1)
      throw InvalidArgument("--channels: expected a positive integer, got \"" +
                            parser.value(channels).toStdString() + "\"");
    options.channels = k;
  }
  options.channelCosts = parser.isSet(channelCosts);
  if (options.channelCosts && !parser.isSet(screenshot)) throw InvalidArgument("--channel-costs needs --screenshot");
  if (!options.screenshotPath.isEmpty() && options.file.isEmpty())
    throw InvalidArgument("--screenshot needs a FILE to render");
  return options;
}

} // namespace splinewave::ui
