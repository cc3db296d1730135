// SPDX-License-Identifier: AGPL-3.0-or-later
// Tetrahedralization of the kept vertices (paper §4.2: "for subsequent triangulations we
// employed the qhull library … in 2D and 3D"; here TetGen's Delaunay tetrahedralization).
#include "splinewave/mesh/tetgen_tetrahedralize.hpp"

#include "splinewave/error.hpp"

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <string>

namespace splinewave::mesh {

namespace {

/// A deterministic value in [−1, 1) from an integer (splitmix64).
double hashUnit(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  x ^= x >> 31;
  return double(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

double orient(const std::array<double, 3>& p0, const std::array<double, 3>& p1, const std::array<double, 3>& p2,
              const std::array<double, 3>& p3) {
  double e[3][3];
  for (int k = 0; k < 3; ++k) e[0][k] = p1[k] - p0[k], e[1][k] = p2[k] - p0[k], e[2][k] = p3[k] - p0[k];
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}

} // namespace

TetMesh tetgenTetrahedralize(const std::vector<std::array<double, 3>>& points, const std::vector<double>& values,
                             const TetgenOptions& options, TetgenReport* report) {
  if (points.size() != values.size())
    throw InvalidArgument("values: " + std::to_string(values.size()) + " values for " + std::to_string(points.size()) + " points");
  if (!std::isfinite(options.amplitude) || options.amplitude < 0)
    throw InvalidArgument("amplitude: must be finite and ≥ 0, got " + std::to_string(options.amplitude));
  const bool jitter = options.perturbation == TetgenPerturbation::Jitter;
  const bool weights = options.perturbation == TetgenPerturbation::Weights;
  TetgenReport rep;
  TetMesh mesh;
  // Merge duplicates (the later value wins).
  std::map<std::array<double, 3>, std::uint32_t> seen;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (double c : points[i])
      if (!std::isfinite(c)) throw InvalidArgument("points: point " + std::to_string(i) + " is not finite");
    const auto [it, inserted] = seen.emplace(points[i], std::uint32_t(mesh.points.size()));
    if (inserted) {
      mesh.points.push_back(points[i]);
      mesh.values.push_back(values[i]);
    } else {
      mesh.values[it->second] = values[i];
    }
  }
  if (mesh.points.size() < 4)
    throw InvalidArgument("points: TetGen needs at least 4 distinct points, got " + std::to_string(mesh.points.size()));
  rep.inputPoints = mesh.points.size();

  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = int(mesh.points.size());
  in.pointlist = new REAL[3 * mesh.points.size()];
  std::vector<std::array<double, 3>> used(jitter ? mesh.points.size() : 0);
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      double c = mesh.points[i][k];
      if (jitter) {
        c += options.amplitude * hashUnit(3 * std::uint64_t(i) + std::uint64_t(k));
        used[i][k] = c;
      }
      in.pointlist[3 * i + std::size_t(k)] = c;
    }
  if (weights) {
    // "-w" reads the weights from the first point attribute.
    in.numberofpointattributes = 1;
    in.pointattributelist = new REAL[mesh.points.size()];
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
      in.pointattributelist[i] = options.amplitude * 0.5 * (1.0 + hashUnit(std::uint64_t(i) ^ 0x5bd1e995ull));
  }
  char plain[] = "zQ", weighted[] = "zQw";
  char* switches = weights ? weighted : plain;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    tetrahedralize(switches, &in, &out);
  } catch (int code) {
    throw Error("TetGen failed with error code " + std::to_string(code) +
                " (1: out of memory, 2: internal error, 3: self-intersection, 4: very small feature, "
                "5: close facets, 10: duplicated input)");
  }
  rep.tetgenMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (out.numberofpoints != in.numberofpoints || out.numberofcorners != 4)
    throw Error("TetGen returned " + std::to_string(out.numberofpoints) + " points for " +
                std::to_string(in.numberofpoints) + " (expected the input points, unchanged)");
  rep.tetgenTets = std::size_t(out.numberoftetrahedra);
  mesh.tets.reserve(rep.tetgenTets);
  for (int t = 0; t < out.numberoftetrahedra; ++t) {
    std::array<std::uint32_t, 4> v;
    for (int k = 0; k < 4; ++k) v[std::size_t(k)] = std::uint32_t(out.tetrahedronlist[4 * t + k]);
    const auto& P = mesh.points;
    const double trueDet = orient(P[v[0]], P[v[1]], P[v[2]], P[v[3]]);
    const double meshedDet = jitter ? orient(used[v[0]], used[v[1]], used[v[2]], used[v[3]]) : trueDet;
    // Zero (to rounding) at the true coordinates: a flat tetrahedron from co-planar points.
    double scale = 0;
    for (int k = 1; k < 4; ++k)
      for (int c = 0; c < 3; ++c) scale = std::max(scale, std::abs(P[v[std::size_t(k)]][c] - P[v[0]][c]));
    if (std::abs(trueDet) <= 1e-12 * scale * scale * scale) {
      ++rep.droppedFlat;
      continue;
    }
    if ((trueDet > 0) != (meshedDet > 0)) {
      ++rep.droppedInverted;
      continue;
    }
    if (trueDet < 0) std::swap(v[2], v[3]);
    mesh.tets.push_back(v);
  }
  std::vector<std::uint8_t> inTet(mesh.points.size(), 0);
  for (const auto& t : mesh.tets)
    for (std::uint32_t v : t) inTet[v] = 1;
  for (std::uint8_t u : inTet) rep.unusedPoints += u ? 0 : 1;
  if (report) *report = rep;
  return mesh;
}

TetMesh tetgenTetrahedralize(const OctreeRefiner& refiner, const TetgenOptions& options, TetgenReport* report) {
  if (refiner.step() < 0) throw InvalidArgument("tetgenTetrahedralize: the refiner has no field yet (add a level first)");
  const Octree& t = refiner.tree();
  const auto& d = t.dims();
  std::vector<std::array<double, 3>> pts;
  std::vector<double> vals;
  pts.reserve(t.keptCount());
  vals.reserve(t.keptCount());
  const auto& kept = t.keptMask();
  std::size_t idx = 0;
  for (std::uint32_t z = 0; z < d[2]; ++z)
    for (std::uint32_t y = 0; y < d[1]; ++y)
      for (std::uint32_t x = 0; x < d[0]; ++x, ++idx)
        if (kept[idx]) {
          pts.push_back({double(x), double(y), double(z)});
          vals.push_back(refiner.value(x, y, z));
        }
  for (const auto& poly : refiner.settings().constraints)
    for (std::size_t i = 0; i < poly.vertexCount(); ++i) {
      std::array<double, 3> p{};
      bool inside = true;
      for (std::size_t k = 0; k < 3; ++k) {
        p[k] = poly.coords[3 * i + k];
        inside = inside && p[k] >= 0 && p[k] <= double(d[k] - 1);
      }
      if (!inside) continue; // outside the domain: no cell to carry it
      pts.push_back(p);
      vals.push_back(poly.values[i]);
    }
  return tetgenTetrahedralize(pts, vals, options, report);
}

} // namespace splinewave::mesh
