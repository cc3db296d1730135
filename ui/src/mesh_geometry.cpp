// SPDX-License-Identifier: AGPL-3.0-or-later
// Triangle meshes and polylines (sample-index coordinates) as viewport geometry.
#include "splinewave/ui/mesh_geometry.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace splinewave::ui {

SampleFrame SampleFrame::of(const grid::Grid& g, double exaggeration, double low) {
  SampleFrame f;
  for (std::size_t a = 0; a < 3; ++a) f.spacing[a] = a < g.dims.size() ? displaySpacing(g, a) : 1.0;
  f.heightField = displayRank(g) == 2;
  f.exaggeration = exaggeration;
  f.low = low;
  return f;
}

QVector3D SampleFrame::toLocal(double x, double y, double z) const {
  const double lz = heightField ? (z - low) * exaggeration : z * spacing[2];
  return QVector3D(float(x * spacing[0]), float(y * spacing[1]), float(lz));
}

std::array<double, 3> SampleFrame::toSample(const QVector3D& p) const {
  const double z = heightField ? double(p.z()) / exaggeration + low : double(p.z()) / spacing[2];
  return {double(p.x()) / spacing[0], double(p.y()) / spacing[1], z};
}

void LineSet::addPolyline(const std::vector<QVector3D>& points, bool closed, const QVector3D& color) {
  const std::array<float, 3> c{color.x(), color.y(), color.z()};
  auto add = [&](const QVector3D& a, const QVector3D& b) {
    vertices.push_back({{a.x(), a.y(), a.z()}, c});
    vertices.push_back({{b.x(), b.y(), b.z()}, c});
  };
  for (std::size_t i = 0; i + 1 < points.size(); ++i) add(points[i], points[i + 1]);
  if (closed && points.size() > 2) add(points.back(), points.front());
}

void LineSet::addMarker(const QVector3D& p, float size, const QVector3D& color) {
  for (const QVector3D& d : {QVector3D(size, 0, 0), QVector3D(0, size, 0), QVector3D(0, 0, size)})
    addPolyline({p - d, p + d}, false, color);
}

namespace {

/// True where 2-D grid \p g has a no-data (or non-finite) sample nearest to sample-index (x, y);
/// false outside the grid.
bool noDataAt(const grid::Grid& g, double x, double y) {
  const long i = std::lround(x), j = std::lround(y);
  if (i < 0 || j < 0 || i >= long(g.dims[0]) || j >= long(g.dims[1])) return false;
  const std::size_t k = std::size_t(i) + g.dims[0] * std::size_t(j);
  return (!g.noData.empty() && g.noData[k]) || !std::isfinite(g.values[k]);
}

/// \p out's triangles (out.indices, into \p positions) lit and coloured: area-weighted vertex
/// normals, colours of \p values mapped from [low, high] and the bounds (without the vertices
/// \p outOfBounds names: (index, true if no triangle uses it)).
template <class OutOfBounds>
void lightAndColour(SurfaceMesh& out, const std::vector<QVector3D>& positions, const std::vector<double>& values,
                    double low, double high, const ColorMap& colors, OutOfBounds outOfBounds) {
  const double range = high > low ? high - low : 1.0;
  std::vector<QVector3D> normals(positions.size(), QVector3D(0, 0, 0));
  for (std::size_t t = 0; t + 2 < out.indices.size(); t += 3) {
    const std::uint32_t a = out.indices[t], b = out.indices[t + 1], c = out.indices[t + 2];
    const QVector3D n = QVector3D::crossProduct(positions[b] - positions[a], positions[c] - positions[a]);
    normals[a] += n; // |n| = twice the area: area weighting
    normals[b] += n;
    normals[c] += n;
  }
  out.vertices.resize(positions.size());
  constexpr float inf = std::numeric_limits<float>::infinity();
  QVector3D lo(inf, inf, inf), hi(-inf, -inf, -inf);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const QVector3D c = colors.map((values[i] - low) / range);
    QVector3D n = normals[i].normalized();
    if (n.isNull()) n = QVector3D(0, 0, 1);
    const QVector3D& p = positions[i];
    out.vertices[i] = SurfaceVertex{{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, {c.x(), c.y(), c.z()}};
    if (outOfBounds(i, normals[i].isNull())) continue;
    lo = QVector3D(std::min(lo.x(), p.x()), std::min(lo.y(), p.y()), std::min(lo.z(), p.z()));
    hi = QVector3D(std::max(hi.x(), p.x()), std::max(hi.y(), p.y()), std::max(hi.z(), p.z()));
  }
  if (out.vertices.empty() || lo.x() > hi.x()) lo = hi = QVector3D();
  out.boundsMin = lo;
  out.boundsMax = hi;
}

} // namespace

SurfaceMesh buildTriMeshSurface(const mesh::TriMesh& mesh, const SampleFrame& frame, double low,
                                double high, const ColorMap& colors, const grid::Grid* noDataOf) {
  if (noDataOf && (displayRank(*noDataOf) != 2 || !noDataOf->hasNoData())) noDataOf = nullptr;
  SurfaceMesh out;
  const auto valueOf = findValueProperty(mesh);
  std::vector<QVector3D> positions(mesh.n_vertices());
  std::vector<double> values(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    positions[std::size_t(v.idx())] = frame.toLocal(p[0], p[1], p[2]);
    values[std::size_t(v.idx())] = valueOf.is_valid() ? mesh.property(valueOf, v) : p[2];
  }
  out.indices.reserve(mesh.n_faces() * 3);
  for (const auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> tri{};
    int k = 0;
    for (const auto v : mesh.fv_range(f)) {
      if (k < 3) tri[std::size_t(k)] = std::uint32_t(v.idx());
      ++k;
    }
    if (k != 3) continue;
    if (noDataOf) {
      int masked = 0;
      std::array<std::array<double, 2>, 3> corner{};
      double cx = 0, cy = 0;
      for (std::size_t c = 0; c < 3; ++c) {
        const auto& p = mesh.point(mesh.vertex_handle(int(tri[c])));
        corner[c] = {p[0], p[1]};
        masked += noDataAt(*noDataOf, p[0], p[1]) ? 1 : 0;
        cx += p[0] / 3.0;
        cy += p[1] / 3.0;
      }
      bool drop = masked == 3 || noDataAt(*noDataOf, cx, cy);
      // A triangle reaching into no-data from valid samples: also probe halfway to each corner
      // (the coast keeps the triangles that mostly cover data, without spikes into no-data).
      for (std::size_t c = 0; c < 3 && !drop && masked > 0; ++c)
        for (double t : {0.5, 0.75})
          drop = drop || noDataAt(*noDataOf, cx + t * (corner[c][0] - cx), cy + t * (corner[c][1] - cy));
      if (drop) continue;
    }
    out.indices.insert(out.indices.end(), tri.begin(), tri.end());
  }
  lightAndColour(out, positions, values, low, high, colors, [&](std::size_t i, bool unused) {
    // a no-data vertex of no drawn face: not part of the scene's bounds
    const auto& p = mesh.point(mesh.vertex_handle(int(i)));
    return noDataOf && unused && noDataAt(*noDataOf, p[0], p[1]);
  });
  out.edges = uniqueEdges(out.indices);
  return out;
}

LatticeSurfaceTopology latticeSurfaceTopology(const std::vector<mesh::LatticeTriangle>& triangles,
                                              std::size_t latticeSize) {
  LatticeSurfaceTopology out;
  std::vector<std::int32_t> vertexOf(latticeSize, -1);
  for (const mesh::LatticeTriangle& t : triangles)
    for (std::int32_t v : t.v) {
      if (v < 0 || std::size_t(v) >= latticeSize)
        throw InvalidArgument("lattice vertex " + std::to_string(v) + " outside the lattice of " +
                              std::to_string(latticeSize) + " samples");
      vertexOf[std::size_t(v)] = 0;
    }
  for (std::size_t i = 0; i < latticeSize; ++i)
    if (vertexOf[i] == 0) {
      vertexOf[i] = std::int32_t(out.sampleOf.size());
      out.sampleOf.push_back(std::int32_t(i));
    }
  out.indices.resize(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) out.indices[3 * t + k] = std::uint32_t(vertexOf[std::size_t(triangles[t].v[k])]);
  out.edges = uniqueEdges(out.indices);
  return out;
}

SurfaceMesh buildLatticeSurface(const LatticeSurfaceTopology& topology, const mesh::LatticeValues& heights,
                                const SampleFrame& frame, double low, double high, const ColorMap& colors) {
  const std::size_t n0 = heights.n0, lattice = heights.n0 * heights.n1;
  std::vector<QVector3D> positions(topology.sampleOf.size());
  std::vector<double> values(topology.sampleOf.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const auto i = std::size_t(topology.sampleOf[v]);
    if (i >= lattice)
      throw InvalidArgument("buildLatticeSurface: sample " + std::to_string(i) + " outside the " +
                            std::to_string(heights.n0) + " × " + std::to_string(heights.n1) + " lattice");
    values[v] = heights.atIndex(0, i);
    positions[v] = frame.toLocal(double(i % n0), double(i / n0), values[v]);
  }
  SurfaceMesh out;
  out.indices = topology.indices;
  lightAndColour(out, positions, values, low, high, colors, [](std::size_t, bool) { return false; });
  out.edges = topology.edges;
  return out;
}

void rescaleHeights(SurfaceMesh& surface, double from, double to) {
  if (!(from > 0) || !(to > 0) || from == to) return;
  const float s = float(to / from);
  for (SurfaceVertex& v : surface.vertices) {
    v.position[2] *= s;
    // n of a surface scaled by diag(1, 1, s) is diag(s, s, 1) n, renormalised.
    QVector3D n = QVector3D(v.normal[0] * s, v.normal[1] * s, v.normal[2]).normalized();
    if (n.isNull()) n = QVector3D(0, 0, 1);
    v.normal = {n.x(), n.y(), n.z()};
  }
  surface.boundsMin.setZ(surface.boundsMin.z() * s);
  surface.boundsMax.setZ(surface.boundsMax.z() * s);
}

SurfaceMesh buildDisplaySurface(const mesh::TriMesh& mesh, const SampleFrame& frame, double low, double high,
                                const grid::Grid* noDataOf) {
  const QVector3D bone(0.86f, 0.8f, 0.7f);
  const ColorMap colors =
      frame.heightField ? ColorMap::named(frame.colorMap, low, high) : ColorMap({{0.0, bone}, {1.0, bone}});
  return buildTriMeshSurface(mesh, frame, low, high, colors, frame.heightField ? noDataOf : nullptr);
}

LineSet buildPolylines(const std::vector<mesh::Polyline3>& lines, const SampleFrame& frame,
                       const QVector3D& color) {
  LineSet set;
  for (const mesh::Polyline3& line : lines) {
    std::vector<QVector3D> points;
    points.reserve(line.points.size());
    for (const auto& p : line.points) points.push_back(frame.toLocal(p[0], p[1], p[2]));
    set.addPolyline(points, line.closed, color);
  }
  return set;
}

double bilinearValue(const grid::Grid& g, double x, double y) {
  const std::size_t nx = g.dims[0], ny = g.dims.size() > 1 ? g.dims[1] : 1;
  if (!(x >= 0 && y >= 0 && x <= double(nx - 1) && y <= double(ny - 1)))
    return std::numeric_limits<double>::quiet_NaN();
  const std::size_t i = std::min<std::size_t>(std::size_t(x), nx > 1 ? nx - 2 : 0);
  const std::size_t j = std::min<std::size_t>(std::size_t(y), ny > 1 ? ny - 2 : 0);
  const double u = nx > 1 ? x - double(i) : 0, v = ny > 1 ? y - double(j) : 0;
  const std::size_t i1 = std::min(i + 1, nx - 1), j1 = std::min(j + 1, ny - 1);
  const std::size_t idx[4] = {i + nx * j, i1 + nx * j, i + nx * j1, i1 + nx * j1};
  for (std::size_t k : idx)
    if ((!g.noData.empty() && g.noData[k]) || !std::isfinite(g.values[k]))
      return std::numeric_limits<double>::quiet_NaN();
  return (1 - v) * ((1 - u) * g.values[idx[0]] + u * g.values[idx[1]]) +
         v * ((1 - u) * g.values[idx[2]] + u * g.values[idx[3]]);
}

} // namespace splinewave::ui
