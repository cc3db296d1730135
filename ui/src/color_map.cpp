// SPDX-License-Identifier: AGPL-3.0-or-later
// Piecewise-linear colour maps.
#include "splinewave/ui/color_map.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace splinewave::ui {

ColorMap::ColorMap(std::vector<Stop> stops) : m_stops(std::move(stops)) {
  assert(m_stops.size() >= 2);
  assert(m_stops.front().position <= 0.0 && m_stops.back().position >= 1.0);
  assert(std::is_sorted(m_stops.begin(), m_stops.end(),
                        [](const Stop& a, const Stop& b) { return a.position < b.position; }));
}

ColorMap ColorMap::terrain() {
  return ColorMap({{0.00, {0.16f, 0.40f, 0.22f}},
                   {0.20, {0.35f, 0.60f, 0.30f}},
                   {0.40, {0.70f, 0.75f, 0.42f}},
                   {0.60, {0.80f, 0.66f, 0.44f}},
                   {0.80, {0.58f, 0.43f, 0.30f}},
                   {1.00, {0.96f, 0.95f, 0.93f}}});
}

ColorMap ColorMap::greyscale() { return ColorMap({{0.0, {0, 0, 0}}, {1.0, {1, 1, 1}}}); }

QVector3D ColorMap::map(double t) const {
  if (std::isnan(t)) return m_stops.front().color;
  t = std::clamp(t, 0.0, 1.0);
  auto upper = std::upper_bound(m_stops.begin(), m_stops.end(), t,
                                [](double value, const Stop& s) { return value < s.position; });
  if (upper == m_stops.begin()) return upper->color;
  if (upper == m_stops.end()) return m_stops.back().color;
  const Stop& a = *(upper - 1);
  const Stop& b = *upper;
  const double span = b.position - a.position;
  const float w = span > 0 ? float((t - a.position) / span) : 0.0f;
  return a.color * (1.0f - w) + b.color * w;
}

} // namespace splinewave::ui
