// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §5.2, Fig. 16b and Table 3: the connectivity table for interior (and exterior) volumes —
// 5 base cases, a tetrahedron splits into up to 3 primitives per side.
#include "splinewave/implicit/interior_volume.hpp"

#include "splinewave/implicit/cut_surface_volume.hpp"
#include "splinewave/implicit/tet_mesh_crossings.hpp"
#include "splinewave/error.hpp"

#include <algorithm>
#include <cmath>

namespace splinewave::implicit {
namespace {

using Points = std::array<std::array<double, 3>, 10>;

double orientation(const Points& p, const std::array<int, 4>& t) {
  const auto& a = p[std::size_t(t[0])];
  double e[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e[r][c] = p[std::size_t(t[r + 1])][std::size_t(c)] - a[std::size_t(c)];
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}

/// Appends \p t positively oriented, unless its volume is negligible against \p reference.
void emit(const Points& p, std::array<int, 4> t, double reference, std::vector<std::array<int, 4>>& out) {
  const double det = orientation(p, t);
  if (std::abs(det) <= 1e-14 * reference) return;
  if (det < 0) std::swap(t[2], t[3]);
  out.push_back(t);
}

/// Prism with triangles (a0, a1, a2), (b0, b1, b2) and lateral edges a_i b_i, into 3 tetrahedra:
/// every quadrilateral face is split through its minimum-key vertex.
void splitPrism(std::array<int, 3> a, std::array<int, 3> b, const Points& p, const std::array<std::uint64_t, 10>& keys,
                double reference, std::vector<std::array<int, 4>>& out) {
  int best = 0;
  for (int i = 1; i < 6; ++i) {
    const int v = i < 3 ? a[std::size_t(i)] : b[std::size_t(i - 3)];
    const int w = best < 3 ? a[std::size_t(best)] : b[std::size_t(best - 3)];
    if (keys[std::size_t(v)] < keys[std::size_t(w)]) best = i;
  }
  if (best >= 3) std::swap(a, b), best -= 3;
  std::rotate(a.begin(), a.begin() + best, a.end());
  std::rotate(b.begin(), b.begin() + best, b.end());
  // a0 is the minimum: the quads a0 a1 b1 b0 and a0 a2 b2 b0 are split through a0.
  emit(p, {a[0], b[0], b[1], b[2]}, reference, out);
  const auto key = [&](int v) { return keys[std::size_t(v)]; };
  if (std::min(key(a[1]), key(b[2])) < std::min(key(a[2]), key(b[1]))) {
    emit(p, {a[0], a[1], a[2], b[2]}, reference, out);
    emit(p, {a[0], a[1], b[2], b[1]}, reference, out);
  } else {
    emit(p, {a[0], a[1], a[2], b[1]}, reference, out);
    emit(p, {a[0], b[1], a[2], b[2]}, reference, out);
  }
}

/// Local number (4…9) of the crossing on edge (u, v).
int edgePoint(int u, int v) {
  for (int e = 0; e < 6; ++e)
    if ((kTable3Edges[std::size_t(e)][0] == u && kTable3Edges[std::size_t(e)][1] == v) ||
        (kTable3Edges[std::size_t(e)][0] == v && kTable3Edges[std::size_t(e)][1] == u))
      return 4 + e;
  return -1;
}

} // namespace

TetPieces splitTetrahedron(unsigned interiorBits, const Points& points, const std::array<std::uint64_t, 10>& keys) {
  TetPieces pieces;
  const double reference = std::abs(orientation(points, {0, 1, 2, 3}));
  std::vector<int> in, out;
  for (int i = 0; i < 4; ++i) ((interiorBits >> i) & 1u ? in : out).push_back(i);
  if (in.empty() || out.empty()) {
    emit(points, {0, 1, 2, 3}, reference, in.empty() ? pieces.exterior : pieces.interior);
    return pieces;
  }
  if (in.size() == 1 || out.size() == 1) {
    // Cases 1 and 3 of Table 3: the lone vertex L keeps a corner tetrahedron, the other side is
    // the prism between the opposite face and the cut triangle.
    const bool loneInterior = in.size() == 1;
    const int lone = loneInterior ? in[0] : out[0];
    const std::vector<int>& others = loneInterior ? out : in;
    const std::array<int, 3> cut = {edgePoint(lone, others[0]), edgePoint(lone, others[1]), edgePoint(lone, others[2])};
    emit(points, {lone, cut[0], cut[1], cut[2]}, reference, loneInterior ? pieces.interior : pieces.exterior);
    splitPrism({others[0], others[1], others[2]}, cut, points, keys, reference,
               loneInterior ? pieces.exterior : pieces.interior);
    return pieces;
  }
  // Case 2: two and two — a prism on each side.
  const int p = in[0], q = in[1], r = out[0], s = out[1];
  const int pr = edgePoint(p, r), ps = edgePoint(p, s), qr = edgePoint(q, r), qs = edgePoint(q, s);
  splitPrism({p, pr, ps}, {q, qr, qs}, points, keys, reference, pieces.interior);
  splitPrism({r, pr, qr}, {s, ps, qs}, points, keys, reference, pieces.exterior);
  return pieces;
}

namespace {

/// One output side: points added on first use.
struct SideBuilder {
  mesh::TetMesh mesh;
  std::vector<std::uint32_t> original, crossing; // index into mesh.points, or ~0u

  std::uint32_t add(const std::array<double, 3>& p, double value) {
    mesh.points.push_back(p);
    mesh.values.push_back(value);
    return std::uint32_t(mesh.points.size() - 1);
  }
};

/// The volume between the cut surface of one tetrahedron (case \p bits, its triangles as
/// splitTetrahedron makes them) and the level set (levelSetHeightIntegral).
double cutCorrection(unsigned bits, const Points& p, const std::array<std::uint64_t, 10>& keys,
                     const wavelet::BSplineField& field, double tau) {
  std::vector<int> in, out;
  for (int i = 0; i < 4; ++i) ((bits >> i) & 1u ? in : out).push_back(i);
  if (in.empty() || out.empty()) return 0.0;
  std::array<double, 3> toward{0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    for (int i : out) toward[std::size_t(k)] += p[std::size_t(i)][std::size_t(k)] / double(out.size());
    for (int i : in) toward[std::size_t(k)] -= p[std::size_t(i)][std::size_t(k)] / double(in.size());
  }
  auto tri = [&](int a, int b, int c) {
    return levelSetHeightIntegral(field, tau, p[std::size_t(a)], p[std::size_t(b)], p[std::size_t(c)], toward);
  };
  if (in.size() == 1 || out.size() == 1) {
    const int lone = in.size() == 1 ? in[0] : out[0];
    int c[3], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != lone) c[n++] = edgePoint(lone, i);
    return tri(c[0], c[1], c[2]);
  }
  // Two and two: the quadrilateral pr, ps, qs, qr, split (as both prisms split it) along the
  // diagonal through its minimum-key vertex.
  const int pr = edgePoint(in[0], out[0]), ps = edgePoint(in[0], out[1]), qr = edgePoint(in[1], out[0]),
            qs = edgePoint(in[1], out[1]);
  const auto key = [&](int v) { return keys[std::size_t(v)]; };
  if (std::min(key(pr), key(qs)) < std::min(key(ps), key(qr))) return tri(pr, ps, qs) + tri(pr, qs, qr);
  return tri(ps, qs, qr) + tri(ps, qr, pr);
}

} // namespace

Volumes splitVolume(const mesh::TetMesh& input, const wavelet::BSplineField* field, double tau, Method method,
                    double tolerance) {
  if (!std::isfinite(tolerance)) throw InvalidArgument("tolerance: must be finite");
  const bool exact = method == Method::BSpline && tolerance > 0;
  Volumes result;
  mesh::TetMesh refined;
  if (exact) {
    if (field == nullptr || field->rank() != 3) throw InvalidArgument("field: the B-spline method needs a 3-D field");
    refined = refineAlongLevelSet(input, *field, tau, tolerance, &result.refinement);
    result.tolerance = tolerance;
  }
  const mesh::TetMesh& mesh = exact ? refined : input;
  double correction = 0.0;
  TetMeshCrossings crossings(mesh, field, tau, method);
  SideBuilder sides[2];
  for (auto& side : sides) side.original.assign(mesh.points.size(), ~0u);
  const std::uint64_t crossingKeyBase = mesh.points.size();
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& tet = mesh.tets[t];
    const unsigned bits = crossings.caseBits(t);
    Points points{};
    std::array<std::uint64_t, 10> keys{};
    std::array<std::uint32_t, 10> global{}; // original point or crossing index
    for (int i = 0; i < 4; ++i) {
      points[std::size_t(i)] = mesh.points[tet[std::size_t(i)]];
      keys[std::size_t(i)] = global[std::size_t(i)] = tet[std::size_t(i)];
    }
    for (int e = 0; e < 6; ++e) {
      const auto [u, v] = kTable3Edges[std::size_t(e)];
      if (((bits >> u) ^ (bits >> v)) & 1u) {
        const std::uint32_t c = crossings.crossing(tet[std::size_t(u)], tet[std::size_t(v)]);
        points[std::size_t(4 + e)] = crossings.points()[c];
        global[std::size_t(4 + e)] = c;
        keys[std::size_t(4 + e)] = crossingKeyBase + c;
      } else {
        keys[std::size_t(4 + e)] = ~std::uint64_t(0);
      }
    }
    const TetPieces pieces = splitTetrahedron(bits, points, keys);
    if (exact && bits != 0 && bits != 15) correction += cutCorrection(bits, points, keys, *field, tau);
    const std::vector<std::array<int, 4>>* lists[2] = {&pieces.interior, &pieces.exterior};
    for (int s = 0; s < 2; ++s) {
      SideBuilder& side = sides[s];
      for (const auto& piece : *lists[s]) {
        std::array<std::uint32_t, 4> out{};
        for (int i = 0; i < 4; ++i) {
          const int local = piece[std::size_t(i)];
          const std::uint32_t g = global[std::size_t(local)];
          if (local < 4) {
            if (side.original[g] == ~0u) side.original[g] = side.add(mesh.points[g], mesh.values[g]);
            out[std::size_t(i)] = side.original[g];
          } else {
            if (side.crossing.size() <= g) side.crossing.resize(std::max<std::size_t>(g + 1, 2 * side.crossing.size()), ~0u);
            if (side.crossing[g] == ~0u) side.crossing[g] = side.add(crossings.points()[g], tau);
            out[std::size_t(i)] = side.crossing[g];
          }
        }
        side.mesh.tets.push_back(out);
      }
    }
  }
  result.interiorVolume = mesh::totalVolume(sides[0].mesh) + correction;
  result.exteriorVolume = mesh::totalVolume(sides[1].mesh) - correction;
  result.interior = std::move(sides[0].mesh);
  result.exterior = std::move(sides[1].mesh);
  return result;
}

} // namespace splinewave::implicit
