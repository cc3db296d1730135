// SPDX-License-Identifier: AGPL-3.0-or-later
// Height-field triangulation with finite-difference normals, and volume slice images.
#include "splinewave/ui/grid_geometry.hpp"

#include "splinewave/app/dataset_kind.hpp"

#include "splinewave/ui/color_map.hpp"

#include <QString>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

namespace splinewave::ui {

std::vector<std::uint32_t> uniqueEdges(const std::vector<std::uint32_t>& indices) {
  // Grouped by the smaller index (a counting sort), each group sorted by the larger: linear in
  // the triangles (a group holds a vertex's few neighbours), ordered as sorting all pairs would.
  const std::size_t triangles = indices.size() / 3;
  std::uint32_t top = 0;
  for (std::size_t i = 0; i < 3 * triangles; ++i) top = std::max(top, indices[i]);
  std::vector<std::uint32_t> first(triangles ? std::size_t(top) + 2 : 1, 0);
  const auto forEachEdge = [&](auto&& f) {
    for (std::size_t t = 0; t < triangles; ++t)
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t a = indices[3 * t + k], b = indices[3 * t + (k + 1) % 3];
        if (a != b) f(std::min(a, b), std::max(a, b));
      }
  };
  forEachEdge([&](std::uint32_t lo, std::uint32_t) { ++first[std::size_t(lo) + 1]; });
  for (std::size_t v = 1; v < first.size(); ++v) first[v] += first[v - 1];
  std::vector<std::uint32_t> other(first.back()), fill(first.begin(), first.end() - 1);
  forEachEdge([&](std::uint32_t lo, std::uint32_t hi) { other[fill[lo]++] = hi; });
  std::vector<std::uint32_t> edges;
  edges.reserve(other.size()); // about half the pairs are distinct: two indices each
  for (std::size_t v = 0; v + 1 < first.size(); ++v) {
    const auto begin = other.begin() + first[v], end = other.begin() + first[v + 1];
    std::sort(begin, end);
    for (auto at = begin; at != end; ++at) {
      if (at != begin && *at == *(at - 1)) continue;
      edges.push_back(std::uint32_t(v));
      edges.push_back(*at);
    }
  }
  return edges;
}

namespace {

/// Sample (i, j) is valid: not flagged no-data and finite.
bool isValid(const grid::Grid& g, std::size_t index) {
  return (g.noData.empty() || g.noData[index] == 0) && std::isfinite(g.values[index]);
}

/// The 1-2-5 step (…, 0.1, 0.2, 0.5, 1, 2, 5, …) nearest to \p x on a log scale.
double nearestNiceStep(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  double best = decade;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (std::abs(std::log(m * decade / x)) < std::abs(std::log(best / x))) best = m * decade;
  }
  return best;
}

} // namespace

std::size_t displayRank(const grid::Grid& g) { return app::displayRank(g.dims); }

bool isGeographic(const grid::Grid& g) {
  if (!g.geo) return false;
  const QString wkt = QString::fromStdString(g.geo->projectionWkt).trimmed().toUpper();
  return wkt.startsWith("GEOGCS") || wkt.startsWith("GEOGCRS") || wkt.startsWith("GEODCRS") ||
         wkt.startsWith("GEOGRAPHICCRS");
}

double displaySpacing(const grid::Grid& g, std::size_t axis) {
  double s = axis < g.spacing.size() ? g.spacing[axis] : 1.0;
  if (!std::isfinite(s) || s == 0.0) return 1.0;
  if (g.geo && axis < 2) {
    // Keep the raster's orientation: GDAL rows usually run north to south (negative y step).
    const double step = g.geo->geoTransform[axis == 0 ? 1 : 5];
    if (std::isfinite(step) && step != 0.0) s = std::copysign(std::abs(s), step);
    if (isGeographic(g) && g.dims.size() >= 2) {
      // Degrees to metres at the raster's central latitude (WGS 84 series expansion).
      const auto& t = g.geo->geoTransform;
      const double latitude = (t[3] + t[5] * double(g.dims[1]) / 2.0) * 3.14159265358979323846 / 180.0;
      s *= axis == 0 ? 111412.84 * std::cos(latitude) - 93.5 * std::cos(3 * latitude)
                     : 111132.954 - 559.822 * std::cos(2 * latitude) + 1.175 * std::cos(4 * latitude);
    }
  }
  return s;
}

double defaultExaggeration(const grid::Grid& g) { return defaultExaggeration(g, g.valueRange()); }

double defaultExaggeration(const grid::Grid& g, std::pair<double, double> values) {
  assert(displayRank(g) == 2);
  const auto [low, high] = values;
  const double range = high - low;
  const double extent =
      std::max(double(g.dims[0] - 1) * std::abs(displaySpacing(g, 0)),
               double(g.dims[1] - 1) * std::abs(displaySpacing(g, 1)));
  if (!(range > 0) || !(extent > 0) || !std::isfinite(range)) return 1.0;
  const double ratio = range / extent;
  if (ratio >= 0.05 && ratio <= 0.5) return 1.0;
  return nearestNiceStep(0.12 / ratio);
}

SurfaceMesh buildHeightField(const grid::Grid& g, double exaggeration, std::size_t maxVertices,
                             std::optional<std::pair<double, double>> valueRange, const QString& colorMap) {
  assert(displayRank(g) == 2);
  assert(g.values.size() == g.dims[0] * g.dims[1]);
  const std::size_t nx = g.dims[0], ny = g.dims[1];
  SurfaceMesh mesh;
  mesh.stride = std::max<std::size_t>(
      1, std::size_t(std::ceil(std::sqrt(double(nx) * double(ny) / double(std::max<std::size_t>(
                                             maxVertices, 4))))));
  const std::size_t s = mesh.stride;
  // Vertex columns/rows: every s-th sample plus the last one.
  auto samples = [s](std::size_t n) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < n; i += s) out.push_back(i);
    if (out.back() != n - 1) out.push_back(n - 1);
    return out;
  };
  const std::vector<std::size_t> xs = samples(nx), ys = samples(ny);
  const std::size_t vx = xs.size(), vy = ys.size();

  const auto [low, high] = valueRange ? *valueRange : g.valueRange();
  const double range = high > low ? high - low : 1.0;
  const double sx = displaySpacing(g, 0), sy = displaySpacing(g, 1);
  const ColorMap colors = ColorMap::named(colorMap, low, high);

  std::vector<std::uint8_t> valid(vx * vy);
  for (std::size_t b = 0; b < vy; ++b)
    for (std::size_t a = 0; a < vx; ++a) valid[a + vx * b] = isValid(g, xs[a] + nx * ys[b]);
  auto height = [&](std::size_t a, std::size_t b) {
    return (g.values[xs[a] + nx * ys[b]] - low) * exaggeration;
  };
  // Derivative along one vertex axis: central where both neighbours are valid, else one-sided,
  // else flat. pos(k) is the world coordinate of vertex k on that axis.
  auto derivative = [](auto validAt, auto heightAt, auto pos, std::size_t k, std::size_t n) {
    const bool lower = k > 0 && validAt(k - 1);
    const bool upper = k + 1 < n && validAt(k + 1);
    if (lower && upper) return (heightAt(k + 1) - heightAt(k - 1)) / (pos(k + 1) - pos(k - 1));
    if (upper) return (heightAt(k + 1) - heightAt(k)) / (pos(k + 1) - pos(k));
    if (lower) return (heightAt(k) - heightAt(k - 1)) / (pos(k) - pos(k - 1));
    return 0.0;
  };

  mesh.vertices.resize(vx * vy);
  for (std::size_t b = 0; b < vy; ++b) {
    for (std::size_t a = 0; a < vx; ++a) {
      SurfaceVertex& v = mesh.vertices[a + vx * b];
      if (!valid[a + vx * b]) {
        v = SurfaceVertex{{0, 0, 0}, {0, 0, 1}, {0, 0, 0}};
        continue;
      }
      const double z = height(a, b);
      const double dzdx = derivative([&](std::size_t k) { return valid[k + vx * b] != 0; },
                                     [&](std::size_t k) { return height(k, b); },
                                     [&](std::size_t k) { return double(xs[k]) * sx; }, a, vx);
      const double dzdy = derivative([&](std::size_t k) { return valid[a + vx * k] != 0; },
                                     [&](std::size_t k) { return height(a, k); },
                                     [&](std::size_t k) { return double(ys[k]) * sy; }, b, vy);
      const QVector3D n = QVector3D(float(-dzdx), float(-dzdy), 1.0f).normalized();
      const QVector3D c = colors.map((g.values[xs[a] + nx * ys[b]] - low) / range);
      v.position = {float(double(xs[a]) * sx), float(double(ys[b]) * sy), float(z)};
      v.normal = {n.x(), n.y(), n.z()};
      v.color = {c.x(), c.y(), c.z()};
    }
  }

  mesh.indices.reserve((vx - 1) * (vy - 1) * 6);
  for (std::size_t b = 0; b + 1 < vy; ++b) {
    for (std::size_t a = 0; a + 1 < vx; ++a) {
      const std::uint32_t i00 = std::uint32_t(a + vx * b), i10 = i00 + 1;
      const std::uint32_t i01 = std::uint32_t(a + vx * (b + 1)), i11 = i01 + 1;
      const bool v00 = valid[i00], v10 = valid[i10], v01 = valid[i01], v11 = valid[i11];
      const int count = v00 + v10 + v01 + v11;
      if (count == 4) {
        mesh.indices.insert(mesh.indices.end(), {i00, i10, i11, i00, i11, i01});
      } else if (count == 3) {
        std::uint32_t tri[3];
        int k = 0;
        for (auto [index, ok] : {std::pair{i00, v00}, {i10, v10}, {i11, v11}, {i01, v01}})
          if (ok) tri[k++] = index;
        mesh.indices.insert(mesh.indices.end(), {tri[0], tri[1], tri[2]});
      }
    }
  }

  constexpr float inf = std::numeric_limits<float>::infinity();
  QVector3D lo(inf, inf, inf), hi(-inf, -inf, -inf);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!valid[i]) continue;
    const auto& p = mesh.vertices[i].position;
    lo = QVector3D(std::min(lo.x(), p[0]), std::min(lo.y(), p[1]), std::min(lo.z(), p[2]));
    hi = QVector3D(std::max(hi.x(), p[0]), std::max(hi.y(), p[1]), std::max(hi.z(), p[2]));
  }
  if (mesh.empty()) lo = hi = QVector3D();
  mesh.boundsMin = lo;
  mesh.boundsMax = hi;
  mesh.edges = uniqueEdges(mesh.indices);
  return mesh;
}

std::size_t middleSlice(const grid::Grid& g, int axis) {
  assert(g.dims.size() >= 3 && axis >= 0 && axis <= 2);
  return g.dims[std::size_t(axis)] / 2;
}

SliceImage buildSlice(const grid::Grid& g, std::size_t index, int axis) {
  assert(displayRank(g) == 3 && axis >= 0 && axis <= 2 && index < g.dims[std::size_t(axis)]);
  const std::size_t u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2, w = std::size_t(axis);
  const std::array<std::size_t, 3> stride{1, g.dims[0], g.dims[0] * g.dims[1]};
  const std::size_t nu = g.dims[u], nv = g.dims[v];
  const auto [low, high] = g.valueRange();
  const double scale = high > low ? 255.0 / (high - low) : 0.0;
  SliceImage slice;
  slice.index = index;
  slice.axis = axis;
  slice.image = QImage(int(nu), int(nv), QImage::Format_RGBA8888);
  for (std::size_t j = 0; j < nv; ++j) {
    uchar* line = slice.image.scanLine(int(j));
    for (std::size_t i = 0; i < nu; ++i) {
      const std::size_t sample = i * stride[u] + j * stride[v] + index * stride[w];
      uchar* px = line + 4 * i;
      if (!isValid(g, sample)) {
        px[0] = px[1] = px[2] = px[3] = 0;
        continue;
      }
      const double grey = std::clamp((g.values[sample] - low) * scale, 0.0, 255.0);
      px[0] = px[1] = px[2] = uchar(std::lround(grey));
      px[3] = 255;
    }
  }
  auto along = [&](std::size_t a, double n) {
    QVector3D d;
    d[int(a)] = float(n * displaySpacing(g, a));
    return d;
  };
  slice.corner = along(w, double(index));
  slice.edgeX = along(u, double(nu - 1));
  slice.edgeY = along(v, double(nv - 1));
  return slice;
}

} // namespace splinewave::ui
