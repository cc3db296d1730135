// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
// Shared helpers of the GUI tests: sample paths, image statistics, failure images.
#include <QDir>
#include <QFile>
#include <QtGlobal>
#include <QFileInfo>
#include <QImage>
#include <QSet>
#include <QString>

#include "splinewave/grid/grid.hpp"

#include <cmath>
#include <memory>

namespace splinewave::ui::test {

/// The sample DEM in the source tree's sample_data/ (empty if it is missing).
inline QString sampleDem() { return QFileInfo::exists(SPLINEWAVE_SAMPLE_DEM) ? QString(SPLINEWAVE_SAMPLE_DEM) : QString(); }

/// An n × n × n volume f = radius − distance from the centre: the ball of \p radius is f > 0
/// and the sphere f = 0.
inline std::shared_ptr<grid::Grid> ballVolume(std::size_t n, double radius) {
  auto g = std::make_shared<grid::Grid>(grid::Grid::filled({n, n, n}));
  const double c = double(n - 1) / 2;
  for (std::size_t z = 0; z < n; ++z)
    for (std::size_t y = 0; y < n; ++y)
      for (std::size_t x = 0; x < n; ++x)
        g->values[x + n * (y + n * z)] = radius - std::hypot(double(x) - c, double(y) - c, double(z) - c);
  return g;
}

/// Number of distinct RGB colours in \p image.
inline int distinctColors(const QImage& image) {
  QSet<QRgb> colors;
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < rgb.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
    for (int x = 0; x < rgb.width(); ++x) colors.insert(line[x] & 0xFFFFFF);
  }
  return int(colors.size());
}

/// Prints \p line and appends it to test_output/ui/event_loop.txt (measured numbers: printed
/// and recorded, never asserted).
inline void recordMeasurement(const QString& line) {
  qInfo("%s", qPrintable(line));
  QFile f(QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath("event_loop.txt"));
  if (f.open(QIODevice::Append | QIODevice::Text)) f.write((line + "\n").toUtf8());
}

/// Number of pixels of \p source whose RGB \p test accepts.
template <class Test> int countPixels(const QImage& source, Test&& test) {
  const QImage image = source.convertToFormat(QImage::Format_RGB32);
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    for (int x = 0; x < image.width(); ++x) n += test(line[x]) ? 1 : 0;
  }
  return n;
}

/// Number of pixels much redder than green and blue (the interior tint).
inline int warmPixels(const QImage& source) {
  return countPixels(source, [](QRgb c) { return qRed(c) > qGreen(c) + 70 && qRed(c) > qBlue(c) + 70; });
}

/// Writes \p image to the test output folder as NAME.png so a person can look; returns the path.
inline QString writeTestImage(const QImage& image, const QString& name) {
  const QString path = QDir(SPLINEWAVE_TEST_OUTPUT_DIR).filePath(name + ".png");
  image.save(path);
  return path;
}

} // namespace splinewave::ui::test
