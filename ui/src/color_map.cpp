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

namespace {

QVector3D rgb(int r, int g, int b) { return QVector3D(float(r) / 255.0f, float(g) / 255.0f, float(b) / 255.0f); }

/// Sea: deep navy to pale coastal blue.
const std::vector<ColorMap::Stop>& seaStops() {
  static const std::vector<ColorMap::Stop> stops{
      {0.00, rgb(8, 29, 88)}, {0.45, rgb(34, 94, 168)}, {0.80, rgb(65, 182, 196)}, {1.00, rgb(199, 233, 240)}};
  return stops;
}

} // namespace

ColorMap ColorMap::viridis() {
  // The eleven colours viridis is usually published with (matplotlib's map at t = k / 10).
  return ColorMap({{0.0, rgb(0x44, 0x01, 0x54)}, {0.1, rgb(0x48, 0x24, 0x75)}, {0.2, rgb(0x41, 0x44, 0x87)},
                   {0.3, rgb(0x35, 0x5f, 0x8d)}, {0.4, rgb(0x2a, 0x78, 0x8e)}, {0.5, rgb(0x21, 0x91, 0x8c)},
                   {0.6, rgb(0x22, 0xa8, 0x84)}, {0.7, rgb(0x44, 0xbf, 0x70)}, {0.8, rgb(0x7a, 0xd1, 0x51)},
                   {0.9, rgb(0xbd, 0xdf, 0x26)}, {1.0, rgb(0xfd, 0xe7, 0x25)}});
}

ColorMap ColorMap::bathymetry(double low, double high) {
  if (!(high > low) || low >= 0) return terrain();
  if (high <= 0) return ColorMap(seaStops());
  const double coast = -low / (high - low); // position of value 0
  std::vector<Stop> stops;
  for (const Stop& s : seaStops()) stops.push_back({s.position * coast, s.color});
  // The land starts with the terrain map's lowland green right at the coast.
  const ColorMap land = terrain();
  for (const Stop& s : land.m_stops) {
    const double at = coast + s.position * (1.0 - coast);
    stops.push_back({s.position == 0.0 ? std::nextafter(coast, 2.0) : at, s.color});
  }
  stops.back().position = 1.0;
  return ColorMap(std::move(stops));
}

ColorMap ColorMap::named(const QString& name, double low, double high) {
  if (name == "bathymetry") return bathymetry(low, high);
  if (name == "grey") return greyscale();
  if (name == "viridis") return viridis();
  return terrain();
}

const QStringList& colorMapNames() {
  static const QStringList names{"terrain", "bathymetry", "grey", "viridis"};
  return names;
}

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
