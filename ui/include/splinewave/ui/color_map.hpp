// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Piecewise-linear colour maps from a scalar in [0, 1] to RGB in [0, 1].
#include <QString>
#include <QStringList>
#include <QVector3D>

#include <vector>

namespace splinewave::ui {

/// A colour map given by stops (position in [0, 1], colour), interpolated linearly in RGB.
class ColorMap {
public:
  /// One stop: the colour at \p position.
  struct Stop {
    double position;
    QVector3D color;
  };

  /// A map through \p stops, which must be sorted by position and cover [0, 1] (asserted).
  explicit ColorMap(std::vector<Stop> stops);

  /// Hypsometric tints: green lowlands, tan hills, brown mountains, white peaks.
  static ColorMap terrain();
  /// Black to white.
  static ColorMap greyscale();
  /// Viridis (perceptually uniform, dark violet to yellow), through its published colours at
  /// t = 0, 0.1, …, 1.
  static ColorMap viridis();
  /// Bathymetry and topography for values low … high: blues below sea level (value 0), the
  /// terrain tints above it, the coast at the position of 0 when the range crosses it; all blue
  /// (deep to shallow) when high ≤ 0, all terrain when low ≥ 0.
  static ColorMap bathymetry(double low, double high);
  /// The studio's colour map named \p name (colorMapNames(): "terrain", "bathymetry", "grey",
  /// "viridis"; anything else gives terrain) for values low … high.
  static ColorMap named(const QString& name, double low, double high);

  /// Colour at \p t; t is clamped to [0, 1], NaN gives the first stop's colour.
  QVector3D map(double t) const;

private:
  std::vector<Stop> m_stops;
};

/// The names ColorMap::named() knows, in menu order (the project's view.color_map).
const QStringList& colorMapNames();

} // namespace splinewave::ui
