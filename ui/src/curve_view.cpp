// SPDX-License-Identifier: AGPL-3.0-or-later
// Curves (1-D grids and parametric curves) as adaptive line segments over their samples.
#include "splinewave/ui/curve_view.hpp"

#include "splinewave/app/curve_meshing.hpp"
#include "splinewave/app/dataset_kind.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::ui {

namespace {

const QVector3D kSampleColor(0.62f, 0.64f, 0.7f);
const QVector3D kSegmentColor(1.0f, 0.55f, 0.1f);

std::size_t pointCount(const grid::Grid& g) { return g.dims.empty() ? 0 : g.dims[0]; }

} // namespace

bool isParametricCurve(const grid::Grid& g) { return app::classify(g) == app::DatasetKind::ParametricCurve; }

bool isCurve(const grid::Grid& g) {
  const app::DatasetKind k = app::classify(g);
  return k == app::DatasetKind::Curve || k == app::DatasetKind::ParametricCurve;
}

CurveFrame CurveFrame::of(const grid::Grid& g, std::pair<double, double> range) {
  CurveFrame f;
  f.parametric = isParametricCurve(g);
  if (f.parametric) return f;
  f.spacing = !g.spacing.empty() && g.spacing[0] > 0 ? g.spacing[0] : 1.0;
  f.low = range.first;
  const double length = f.spacing * double(std::max<std::size_t>(1, pointCount(g) - 1));
  const double height = range.second - range.first;
  f.scale = height > 0 ? 0.5 * length / height : 1.0;
  return f;
}

std::vector<QVector3D> curvePoints(const grid::Grid& g, const CurveFrame& frame) {
  std::vector<QVector3D> out;
  const std::size_t n = pointCount(g);
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (frame.parametric) {
      const std::size_t dim = g.dims[1];
      const double x = g.values[i], y = g.values[i + n], z = dim > 2 ? g.values[i + 2 * n] : 0.0;
      if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) out.emplace_back(float(x), float(y), float(z));
    } else {
      const double v = g.values[i];
      if (std::isfinite(v)) out.emplace_back(float(double(i) * frame.spacing), float((v - frame.low) * frame.scale), 0.0f);
    }
  }
  return out;
}

LineSet buildCurveLines(const grid::Grid& original, const grid::Grid& reconstruction,
                        const mesh::CurveInsertion* adaptive, const CurveFrame& frame, float marker) {
  LineSet lines;
  const std::vector<QVector3D> samples = curvePoints(original, frame);
  lines.addPolyline(samples, false, kSampleColor);
  for (const QVector3D& p : samples) lines.addPolyline({p - QVector3D(marker * 0.3f, 0, 0), p + QVector3D(marker * 0.3f, 0, 0)}, false, kSampleColor);
  const std::vector<QVector3D> shown = curvePoints(reconstruction, frame);
  if (!adaptive || shown.size() != pointCount(reconstruction)) {
    lines.addPolyline(shown, false, kSegmentColor);
    return lines;
  }
  std::vector<QVector3D> kept;
  kept.reserve(adaptive->kept.size());
  for (std::size_t i : adaptive->kept)
    if (i < shown.size()) kept.push_back(shown[i]);
  lines.addPolyline(kept, false, kSegmentColor);
  for (const QVector3D& p : kept) lines.addMarker(p, marker, kSegmentColor);
  return lines;
}

mesh::CurveInsertion adaptiveCurve(const grid::Grid& g, double epsilon0) {
  app::MeshSettings settings = app::meshSettings(app::defaults(app::kReconstruction));
  settings.epsilonRel = std::max(0.0, epsilon0);
  app::Report report;
  return app::meshCurve(g, settings, report);
}

} // namespace splinewave::ui
