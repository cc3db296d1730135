// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §4.3, Figs. 15 and 17: parametric surfaces — per-coordinate label fields combined by
// Boolean OR, triangulated in parameter space and mapped to 3-D.
#include "splinewave/parametric/surface_insertion.hpp"

#include "../mesh/lattice_error.hpp"
#include "splinewave/error.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace splinewave::parametric {
namespace {

// Splits in \p out every cell that is split in any of \p trees (same geometry): the tree whose
// labels are the OR of theirs.
void unionSplits(mesh::Quadtree& out, const std::array<mesh::Quadtree, 3>& trees) {
  // cells are created in the same order for the same splits, so walk all four trees together
  std::vector<std::array<std::int32_t, 4>> work; // {out cell, cell in tree 0/1/2 or −1}
  for (std::int32_t c : out.leaves()) work.push_back({c, c, c, c});
  while (!work.empty()) {
    const auto w = work.back();
    work.pop_back();
    bool split = false;
    for (int k = 0; k < 3; ++k) split = split || (w[std::size_t(k) + 1] >= 0 && !trees[std::size_t(k)].cell(w[std::size_t(k) + 1]).isLeaf());
    if (!split) continue;
    const std::int32_t first = out.split(w[0]);
    for (std::int32_t i = 0; i < out.cell(w[0]).childCount; ++i) {
      std::array<std::int32_t, 4> child{first + i, -1, -1, -1};
      for (int k = 0; k < 3; ++k) {
        const std::int32_t c = w[std::size_t(k) + 1];
        if (c >= 0 && !trees[std::size_t(k)].cell(c).isLeaf()) child[std::size_t(k) + 1] = trees[std::size_t(k)].cell(c).firstChild + i;
      }
      work.push_back(child);
    }
  }
}

} // namespace

SurfaceMesh insertSurfacePoints(const mesh::LatticeValues& xyz, const SurfaceInsertionSettings& settings) {
  if (xyz.components != 3) throw InvalidArgument("insertSurfacePoints: need 3 coordinate components");
  if (xyz.values.size() != 3 * xyz.n0 * xyz.n1) throw InvalidArgument("insertSurfacePoints: values have the wrong size");
  if (!(settings.epsilon0 >= 0)) throw InvalidArgument("insertSurfacePoints: epsilon0 must be ≥ 0");
  if (settings.levels < -1 || settings.levels > 30) throw InvalidArgument("insertSurfacePoints: levels must be −1 … 30");
  const std::size_t n = xyz.n0 * xyz.n1;
  SurfaceMesh out;
  double d2 = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < n; ++i) {
      lo = std::min(lo, xyz.atIndex(k, i));
      hi = std::max(hi, xyz.atIndex(k, i));
    }
    d2 += (hi - lo) * (hi - lo);
  }
  out.diagonal = std::sqrt(d2);
  out.epsilon = settings.relativeToDiagonal ? settings.epsilon0 * out.diagonal : settings.epsilon0;
  const int levels = settings.levels < 0 ? mesh::oneRootLevels(xyz.n0, xyz.n1) : settings.levels;
  // each coordinate separately: its own label field
  std::array<mesh::Quadtree, 3> trees;
  for (std::size_t k = 0; k < 3; ++k) {
    mesh::LatticeValues one{xyz.n0, xyz.n1, 1,
                            std::vector<double>(xyz.values.begin() + std::ptrdiff_t(k * n), xyz.values.begin() + std::ptrdiff_t((k + 1) * n))};
    trees[k] = mesh::Quadtree(xyz.n0, xyz.n1, levels);
    mesh::refineToThreshold(trees[k], one, {out.epsilon}, settings.splitTest, false, levels, 1);
    out.labels[k] = trees[k].kept();
  }
  // Boolean OR of the label fields, then the guarantee on all three coordinates at once
  out.tree = mesh::Quadtree(xyz.n0, xyz.n1, levels);
  unionSplits(out.tree, trees);
  mesh::refineToThreshold(out.tree, xyz, std::vector<double>(3, out.epsilon), settings.splitTest, settings.guarantee, levels, 1);
  const std::vector<mesh::LatticeTriangle> tris = mesh::triangulateLeaves(out.tree, &xyz, 1);
  out.mesh = mesh::latticeMesh(tris, xyz, mesh::LatticeEmbedding::Components3, &out.vertexSample);
  out.fullGridTriangles = 2 * (xyz.n0 - 1) * (xyz.n1 - 1);
  double worst = 0.0;
  for (const mesh::LatticeTriangle& t : tris) {
    double p[3][3];
    for (int a = 0; a < 3; ++a)
      for (std::size_t k = 0; k < 3; ++k) p[a][k] = xyz.atIndex(k, std::size_t(t.v[a]));
    mesh::detail::forEachSampleInTriangle(t.v, xyz.n0, 1, [&](std::int32_t x, std::int32_t y, double e0, double e1, double e2, double area) {
      double e = 0.0;
      for (std::size_t k = 0; k < 3; ++k) {
        const double d = xyz.at(k, std::size_t(x), std::size_t(y)) - (e0 * p[0][k] + e1 * p[1][k] + e2 * p[2][k]) / area;
        e += d * d;
      }
      worst = std::max(worst, e);
    });
  }
  out.maxError = std::sqrt(worst);
  return out;
}

SurfaceMesh insertSurfacePoints(const grid::Grid& grid, const SurfaceInsertionSettings& settings) {
  if (grid.rank() != 3 || grid.dims[2] != 3 || grid.dims[0] < 2 || grid.dims[1] < 2)
    throw InvalidArgument("insertSurfacePoints: the grid must have dims {nu, nv, 3} (x, y, z components)");
  if (grid.values.size() != grid.size()) throw InvalidArgument("insertSurfacePoints: grid values do not match its dims");
  return insertSurfacePoints(mesh::LatticeValues{grid.dims[0], grid.dims[1], 3, grid.values}, settings);
}

SurfaceMesh insertSurfacePoints(std::span<const wavelet::BSplineField> xyz, std::size_t nu, std::size_t nv,
                                const SurfaceInsertionSettings& settings) {
  if (xyz.size() != 3) throw InvalidArgument("insertSurfacePoints: need 3 fields (x, y, z), got " + std::to_string(xyz.size()));
  mesh::LatticeValues v;
  for (std::size_t k = 0; k < 3; ++k) mesh::evaluateOnLattice(xyz[k], nu, nv, 1, v, k, 3);
  return insertSurfacePoints(v, settings);
}

} // namespace splinewave::parametric
