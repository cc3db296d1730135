// SPDX-License-Identifier: AGPL-3.0-or-later
// Curves by point insertion (paper §4.1) with thresholds from the settings and true errors.
#include "splinewave/app/curve_meshing.hpp"

#include "splinewave/app/dataset_kind.hpp"
#include "splinewave/error.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::app {

namespace {

bool parametric(const grid::Grid& g) { return classify(g) == DatasetKind::ParametricCurve; }

double diagonal(const grid::Grid& g) {
  const std::size_t n = g.dims[0];
  double sum = 0;
  for (std::size_t c = 0; c < g.dims[1]; ++c) {
    const auto [lo, hi] = std::minmax_element(g.values.begin() + std::ptrdiff_t(c * n),
                                              g.values.begin() + std::ptrdiff_t((c + 1) * n));
    sum += (*hi - *lo) * (*hi - *lo);
  }
  return std::sqrt(sum);
}

} // namespace

double curveEpsilon(const grid::Grid& g, const MeshSettings& s) {
  if (s.maxTriangles > 0) throw InvalidSetting("max_triangles", "curves take a threshold, not an element budget");
  if (s.epsilon) return *s.epsilon;
  double scale = 0;
  if (parametric(g)) {
    scale = diagonal(g);
  } else {
    const auto [lo, hi] = g.valueRange();
    scale = hi - lo;
  }
  return s.epsilonRel.value_or(s.defaultEpsilonRel) * (scale > 0 ? scale : 1.0);
}

mesh::CurveInsertion meshCurve(const grid::Grid& g, const MeshSettings& settings, Report& report) {
  Stopwatch clock;
  const double eps = curveEpsilon(g, settings);
  grid::Grid curve = g;
  const bool param = parametric(g);
  if (!param) curve.dims = {g.dims[0]};
  const mesh::CurveInsertion c = mesh::insertCurvePoints(curve, eps);
  report.timings["insert"] = clock.lap();
  report.values["epsilon"] = eps;
  report.values["segments"] = c.kept.size() - 1;
  report.values["max_error"] = jsonNumber(c.maxError);
  // RMS of the same distance the insertion uses, over every sample, against its final segment.
  const std::size_t n = g.dims[0], dim = param ? g.dims[1] : 1;
  double sumSq = 0.0;
  for (std::size_t k = 0; k + 1 < c.kept.size(); ++k) {
    const std::size_t a = c.kept[k], b = c.kept[k + 1];
    for (std::size_t i = a + 1; i < b; ++i) {
      double d2 = 0.0;
      if (dim == 1) {
        const double t = double(i - a) / double(b - a);
        const double lin = (1 - t) * g.values[a] + t * g.values[b];
        d2 = (g.values[i] - lin) * (g.values[i] - lin);
      } else {
        double ab2 = 0, apab = 0;
        for (std::size_t q = 0; q < dim; ++q) {
          const double ab = g.values[b + n * q] - g.values[a + n * q], ap = g.values[i + n * q] - g.values[a + n * q];
          ab2 += ab * ab;
          apab += ap * ab;
        }
        const double t = ab2 > 0 ? std::clamp(apab / ab2, 0.0, 1.0) : 0.0;
        for (std::size_t q = 0; q < dim; ++q) {
          const double e = g.values[i + n * q] - (g.values[a + n * q] + t * (g.values[b + n * q] - g.values[a + n * q]));
          d2 += e * e;
        }
      }
      sumSq += d2;
    }
  }
  report.values["rms_error"] = jsonNumber(std::sqrt(sumSq / double(n)));
  report.timings["error"] = clock.lap();
  return c;
}

GeometryCounts writeCurve(const std::string& path, const grid::Grid& g, const mesh::CurveInsertion& c) {
  grid::Grid world = g;
  world.components = parametric(g) ? std::vector<std::string>{"x", "y", "z"} : std::vector<std::string>{};
  const std::vector<mesh::Polyline3> lines = {c.polyline};
  return writeGeometry(path, world, {.lines = lines});
}

} // namespace splinewave::app
