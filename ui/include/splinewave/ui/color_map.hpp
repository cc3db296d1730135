// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Piecewise-linear colour maps from a scalar in [0, 1] to RGB in [0, 1].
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

  /// Colour at \p t; t is clamped to [0, 1], NaN gives the first stop's colour.
  QVector3D map(double t) const;

private:
  std::vector<Stop> m_stops;
};

} // namespace splinewave::ui
