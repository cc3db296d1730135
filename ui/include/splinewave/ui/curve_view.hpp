// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// 1-D datasets in the viewport (paper §4.1, Figs. 12 and 14): a curve f(i) (dims {n}) or a
/// parametric curve (dims {n, 2} or {n, 3} whose last axis stacks the components x, y [, z]),
/// drawn as the adaptive line segments of the core's point insertion (mesh::insertCurvePoints)
/// on the reconstruction, over the original samples.
#include "splinewave/grid/grid.hpp"
#include "splinewave/mesh/curve_insertion.hpp"
#include "splinewave/ui/mesh_geometry.hpp"

#include <QVector3D>

#include <utility>
#include <vector>

namespace splinewave::ui {

/// True for a curve: one axis of more than one sample and no components, or dims {n, 2 | 3}
/// (n ≥ 2) with as many named components.
bool isCurve(const grid::Grid& g);
/// True for a parametric curve (points, not a function of the sample index).
bool isParametricCurve(const grid::Grid& g);

/// Sample-index coordinates of a curve → viewport local coordinates, in the x-y plane: f(i) at
/// (i · spacing, (f − low) · scale) with the value range drawn half as tall as the curve is
/// long; a parametric curve's points as they are.
struct CurveFrame {
  bool parametric = false;
  double spacing = 1.0;
  double low = 0.0;
  double scale = 1.0;
  /// The frame of curve \p g with values in \p range (non-parametric).
  static CurveFrame of(const grid::Grid& g, std::pair<double, double> range);
};

/// One local point per sample of curve \p g (NaN samples are skipped).
std::vector<QVector3D> curvePoints(const grid::Grid& g, const CurveFrame& frame);

/// What the viewport draws for a curve: the \p original samples as a thin grey polyline with a
/// dot each, the adaptive segments through \p adaptive's kept samples of \p reconstruction in
/// orange, their vertices marked (\p marker: half-size of a marker, local units). Without
/// \p adaptive, the reconstruction's samples in orange.
LineSet buildCurveLines(const grid::Grid& original, const grid::Grid& reconstruction,
                        const mesh::CurveInsertion* adaptive, const CurveFrame& frame, float marker);

/// The adaptive segments of curve \p g with ε = \p epsilon0 × the value range (parametric: ×
/// the points' bounding-box diagonal): app::meshCurve, as `splinewave mesh --epsilon-rel` makes them.
mesh::CurveInsertion adaptiveCurve(const grid::Grid& g, double epsilon0);

} // namespace splinewave::ui
