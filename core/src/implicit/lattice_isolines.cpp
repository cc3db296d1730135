// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.1 on the full lattice: marching triangles over the two triangles of every cell, swept
// row by row. The crossings are numbered as mesh::uniformGridTriMesh numbers its edges (in the
// order add_face creates them: per cell the bottom edge on the first row, the right edge, the
// diagonal, the top edge, the left edge in the first column; each in the direction of the face
// that creates it), so the chained polylines equal extractIsolines' on that mesh.
#include "splinewave/implicit/lattice_isolines.hpp"

#include "splinewave/error.hpp"
#include "splinewave/implicit/edge_crossing.hpp"
#include "splinewave/implicit/segment_chaining.hpp"

#include <cstdint>

namespace splinewave::implicit {

namespace {

struct Sweep {
  std::size_t nx;
  std::span<const double> values;      ///< empty when inside is given (the B-spline method)
  const std::uint8_t* inside = nullptr; ///< isInterior() of every sample, if given
  const wavelet::BSplineField* field;
  double tau;
  Method method;
  std::vector<std::array<double, 2>> points; ///< the crossings (x, y); z is τ

  bool interior(std::size_t i, std::size_t j) const {
    return inside ? inside[i + nx * j] != 0 : isInterior(values[i + nx * j], tau);
  }
  /// The crossing of the edge from sample (i0, j0) to (i1, j1), or −1 if its ends agree.
  std::int32_t cross(std::size_t i0, std::size_t j0, std::size_t i1, std::size_t j1) {
    const bool in0 = interior(i0, j0);
    if (in0 == interior(i1, j1)) return -1;
    const double p0[2] = {double(i0), double(j0)}, p1[2] = {double(i1), double(j1)};
    const double t = method == Method::BSpline ? bsplineCrossing(*field, p0, p1, in0, tau)
                                               : linearCrossing(values[i0 + nx * j0], values[i1 + nx * j1], tau);
    points.push_back({p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1])});
    return std::int32_t(points.size() - 1);
  }
};

/// The segment of the counter-clockwise triangle with vertex sides \p in and edge crossings
/// \p e (e[k] on the edge from vertex k to vertex k + 1), if it is crossed.
void triangle(const bool in[3], const std::int32_t e[3], std::vector<IsolineSegment>& out) {
  const unsigned bits = unsigned(in[0]) | unsigned(in[1]) << 1 | unsigned(in[2]) << 2;
  if (bits == 0 || bits == 7) return;
  const int lone = (bits == 1 || bits == 6) ? 0 : (bits == 2 || bits == 5) ? 1 : 2;
  const std::int32_t outgoing = e[lone], incoming = e[(lone + 2) % 3];
  // The interior on the left: from the lone vertex's outgoing crossing if it is interior.
  out.push_back(in[lone] ? IsolineSegment{outgoing, incoming} : IsolineSegment{incoming, outgoing});
}

/// One isovalue's sweep of the lattice (rows of cells, two triangles each), chained into \p out.
/// \p done (the flags the sweep read, if owned) is freed before the chaining: on a large lattice
/// the chaining's polylines are the peak.
void sweepLattice(Sweep& s, std::size_t ny, std::vector<mesh::Polyline3>& out, std::vector<std::uint8_t>* done = nullptr) {
  const std::size_t nx = s.nx;
  std::vector<IsolineSegment> segments;
  std::vector<std::int32_t> below(nx - 1), above(nx - 1); // horizontal edges of the row's bottom / top
  for (std::size_t j = 0; j + 1 < ny; ++j) {
    std::int32_t left = -1; // the left edge of cell (i, j): the previous cell's right edge
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      // Vertices a = (i, j), b = (i + 1, j), c = (i, j + 1), d = (i + 1, j + 1); faces
      // (a, b, d) and (a, d, c), both counter-clockwise.
      if (j == 0) below[i] = s.cross(i, j, i + 1, j);   // a → b
      const std::int32_t right = s.cross(i + 1, j, i + 1, j + 1); // b → d
      const std::int32_t diagonal = s.cross(i + 1, j + 1, i, j);  // d → a
      above[i] = s.cross(i + 1, j + 1, i, j + 1);                 // d → c
      if (i == 0) left = s.cross(i, j + 1, i, j);                  // c → a
      const bool a = s.interior(i, j), b = s.interior(i + 1, j), c = s.interior(i, j + 1), d = s.interior(i + 1, j + 1);
      const bool lower[3] = {a, b, d}, upper[3] = {a, d, c};
      const std::int32_t lowerEdges[3] = {below[i], right, diagonal}, upperEdges[3] = {diagonal, above[i], left};
      triangle(lower, lowerEdges, segments);
      triangle(upper, upperEdges, segments);
      left = right;
    }
    std::swap(below, above);
  }
  if (done) std::vector<std::uint8_t>().swap(*done); // released (`*done = {}` assigns nothing and keeps the room)
  s.inside = nullptr;
  chainSegments(segments, s.points, s.tau, out);
}

} // namespace

std::vector<mesh::Polyline3> latticeIsolines(std::array<std::size_t, 2> dims, std::span<const double> values,
                                             const wavelet::BSplineField* field, std::span<const double> taus,
                                             Method method) {
  const std::size_t nx = dims[0], ny = dims[1];
  if (nx < 2 || ny < 2) throw InvalidArgument("latticeIsolines: needs at least 2 × 2 samples");
  if (values.size() != nx * ny) throw InvalidArgument("latticeIsolines: values do not match the dims");
  if (method == Method::BSplineCubes) throw InvalidArgument("method: bspline-mc is for full grids (gridIsosurface)");
  if (method == Method::BSpline && (field == nullptr || field->rank() != 2))
    throw InvalidArgument("field: the B-spline method needs a 2-D field");
  std::vector<mesh::Polyline3> out;
  for (const double tau : taus) {
    Sweep s{nx, values, nullptr, field, tau, method, {}};
    sweepLattice(s, ny, out);
  }
  return out;
}

std::vector<mesh::Polyline3> latticeIsolines(std::array<std::size_t, 2> dims, std::vector<std::vector<std::uint8_t>> inside,
                                             const wavelet::BSplineField& field, std::span<const double> taus) {
  const std::size_t nx = dims[0], ny = dims[1];
  if (nx < 2 || ny < 2) throw InvalidArgument("latticeIsolines: needs at least 2 × 2 samples");
  if (field.rank() != 2) throw InvalidArgument("field: the B-spline method needs a 2-D field");
  if (inside.size() != taus.size()) throw InvalidArgument("latticeIsolines: one set of flags per isovalue");
  std::vector<mesh::Polyline3> out;
  for (std::size_t t = 0; t < taus.size(); ++t) {
    if (inside[t].size() != nx * ny) throw InvalidArgument("latticeIsolines: flags do not match the dims");
    Sweep s{nx, {}, inside[t].data(), &field, taus[t], Method::BSpline, {}};
    sweepLattice(s, ny, out, &inside[t]);
  }
  return out;
}

} // namespace splinewave::implicit
