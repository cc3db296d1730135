// SPDX-License-Identifier: AGPL-3.0-or-later
// Paper §4.2 (Fig. 13): quadtree point insertion with a threshold or a budget, plus the error
// guarantee (every sample within ε of the final triangles) and §3.3 constraints (Fig. 10).
#include "splinewave/mesh/quadtree_insertion.hpp"

#include "lattice_error.hpp"
#include "splinewave/error.hpp"
#include "splinewave/grid/fill_no_data.hpp"
#include "splinewave/mesh/constraint_insertion.hpp"
#include "splinewave/mesh/guaranteed_simplification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>

namespace splinewave::mesh {
namespace {

double splitError(const Quadtree& tree, std::int32_t c, const detail::ErrorModel& model, SplitTest test) {
  return test == SplitTest::NextLevelVertices ? detail::nextLevelError(tree, c, model)
                                              : detail::cellSampleError(tree, c, model);
}

std::vector<double> weightsFor(const std::vector<double>& epsilon) {
  std::vector<double> w(epsilon.size());
  for (std::size_t k = 0; k < w.size(); ++k) w[k] = epsilon[k] > 0 ? 1.0 / epsilon[k] : 1e300;
  return w;
}

// Splits cells while the test says so (error > 1 in weighted units).
std::size_t refineByTest(Quadtree& tree, std::vector<std::int32_t> work, const detail::ErrorModel& model, SplitTest test,
                         int maxLevel) {
  std::size_t splits = 0;
  while (!work.empty()) {
    const std::int32_t c = work.back();
    work.pop_back();
    if (!tree.canSplit(c) || tree.cell(c).level >= maxLevel) continue;
    if (splitError(tree, c, model, test) <= 1.0) continue;
    const std::int32_t first = tree.split(c);
    ++splits;
    for (std::int32_t k = 0; k < tree.cell(c).childCount; ++k) work.push_back(first + k);
  }
  return splits;
}

} // namespace

int oneRootLevels(std::size_t n0, std::size_t n1) {
  const std::size_t n = std::max(n0, n1) - 1;
  int m = 0;
  while ((std::size_t(1) << m) < n) ++m;
  return m;
}

void refineToThreshold(Quadtree& tree, const LatticeValues& values, const std::vector<double>& epsilon, SplitTest test,
                       bool guarantee, int maxLevel, std::int32_t stride, InsertionReport* report,
                       std::vector<LatticeTriangle>* triangles) {
  if (epsilon.size() != values.components)
    throw InvalidArgument("refineToThreshold: epsilon needs one threshold per component");
  for (double e : epsilon)
    if (!(e >= 0)) throw InvalidArgument("refineToThreshold: epsilon must be ≥ 0");
  detail::ErrorModel model{&values, weightsFor(epsilon), stride};
  InsertionReport local;
  local.splits = refineByTest(tree, tree.leaves(), model, test, maxLevel);
  if (guarantee) {
    // Pass 1 checks every triangle; later passes only the leaves that changed: new leaves and the
    // leaves around their corners (whose sides may have gained vertices). With the all-sample
    // test (and one weight for all components) every leaf was tested at these values against the
    // better of its two diagonals, which is the one triangulateLeaf takes when the leaf has no
    // extra boundary vertex — exactly its 2 triangles: only the leaves fanned around a finer
    // neighbour's vertices (3 or more triangles) need the triangle check.
    const bool uniformWeight =
        std::all_of(model.weight.begin(), model.weight.end(), [&](double w) { return w == model.weight[0]; });
    const bool testedLeaves = test == SplitTest::AllSamples && uniformWeight;
    std::vector<LatticeTriangle> own;
    std::vector<LatticeTriangle>& tris = triangles ? *triangles : own; // the caller's buffer, reused
    tris.clear();
    triangulateLeaves(tree, &values, stride, tris);
    std::size_t checkFrom = 0;
    std::vector<std::uint8_t> dirty;
    while (true) {
      ++local.repairPasses;
      std::vector<std::int32_t> bad;
      for (std::size_t t = checkFrom; t < tris.size();) {
        std::size_t end = t + 1;
        while (end < tris.size() && tris[end].cell == tris[t].cell) ++end;
        if (!testedLeaves || end - t != 2)
          for (std::size_t u = t; u < end; ++u)
            if (detail::triangleError(tris[u].v, model) > 1.0) {
              bad.push_back(tris[u].cell);
              break;
            }
        t = end;
      }
      std::sort(bad.begin(), bad.end());
      bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
      const std::size_t cellsBefore = tree.cells().size();
      std::vector<std::int32_t> children;
      for (std::int32_t c : bad) {
        if (!tree.canSplit(c) || tree.cell(c).level >= maxLevel) continue;
        const std::int32_t first = tree.split(c);
        ++local.repairSplits;
        for (std::int32_t k = 0; k < tree.cell(c).childCount; ++k) children.push_back(first + k);
      }
      if (children.empty()) break; // tris is the triangulation of the unchanged tree
      local.repairSplits += refineByTest(tree, std::move(children), model, SplitTest::AllSamples, maxLevel);
      dirty.assign(tree.cells().size(), 0);
      for (std::size_t c = 0; c < cellsBefore; ++c)
        if (!tree.cells()[c].isLeaf()) dirty[c] = 1; // split parents lose their triangles (cheap superset)
      std::vector<std::int32_t> redo;
      auto mark = [&](std::int32_t c) {
        if (!dirty[std::size_t(c)]) {
          dirty[std::size_t(c)] = 1;
          redo.push_back(c);
        }
      };
      const std::int32_t last0 = std::int32_t(tree.n0()) - 1, last1 = std::int32_t(tree.n1()) - 1;
      for (std::size_t c = cellsBefore; c < tree.cells().size(); ++c) {
        const QuadCell& q = tree.cells()[c];
        if (!q.isLeaf()) continue;
        mark(std::int32_t(c));
        for (std::int32_t y : {q.y0, q.y1})
          for (std::int32_t x : {q.x0, q.x1})
            for (std::int32_t dy = -1; dy <= 0; ++dy)
              for (std::int32_t dx = -1; dx <= 0; ++dx) {
                const std::int32_t px = std::clamp(x + dx, 0, last0 - 1), py = std::clamp(y + dy, 0, last1 - 1);
                mark(tree.leafAt(px, py));
              }
      }
      std::erase_if(tris, [&](const LatticeTriangle& t) { return dirty[std::size_t(t.cell)] != 0; });
      checkFrom = tris.size();
      for (std::int32_t c : redo) triangulateLeaf(tree, c, &values, stride, tris);
    }
  }
  if (report) {
    report->splits += local.splits;
    report->repairSplits += local.repairSplits;
    report->repairPasses += local.repairPasses;
  }
}

void refineToBudget(Quadtree& tree, const LatticeValues& values, std::size_t maxTriangles, SplitTest test, int maxLevel,
                    std::int32_t stride, InsertionReport* report) {
  if (maxTriangles < 2) throw InvalidArgument("refineToBudget: maxTriangles must be at least 2");
  detail::ErrorModel model{&values, std::vector<double>(values.components, 1.0), stride};
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item> queue;
  auto push = [&](std::int32_t c) {
    if (!tree.canSplit(c) || tree.cell(c).level >= maxLevel) return;
    const double e = splitError(tree, c, model, test);
    if (e > 0) queue.push({e, c});
  };
  for (std::int32_t c : tree.leaves()) push(c);
  std::size_t splits = 0;
  while (!queue.empty()) {
    const std::int32_t c = queue.top().second;
    if (tree.triangleCount() + 2 * tree.newVertexCount(c) > maxTriangles) break;
    queue.pop();
    const std::int32_t first = tree.split(c);
    ++splits;
    for (std::int32_t k = 0; k < tree.cell(c).childCount; ++k) push(first + k);
  }
  if (report) report->splits += splits;
}

TerrainMesh buildTerrainMesh(Quadtree tree, const LatticeValues& values, std::int32_t stride,
                             const std::vector<constraint::Polyline>& constraints,
                             const std::vector<std::uint8_t>& noDataMask, LatticeEmbedding embedding,
                             const std::vector<LatticeTriangle>* triangles) {
  const std::size_t lattice = values.n0 * values.n1;
  if (!noDataMask.empty() && noDataMask.size() != lattice)
    throw InvalidArgument("noDataMask must be empty or have N0 · N1 entries");
  std::vector<LatticeTriangle> tris = triangles ? *triangles : triangulateLeaves(tree, &values, stride);
  std::vector<std::array<double, 3>> extra;
  std::vector<std::pair<std::int32_t, double>> overrides;
  insertPolylineVertices(tree, constraints, tris, extra, overrides);
  // The connectivity from the half-edge twins (several times faster than face by face).
  const std::vector<std::int32_t> twins = latticeTwins(tris, lattice + extra.size());
  TerrainMesh out{latticeMesh(tris, values, embedding, nullptr, extra, twins.empty() ? nullptr : &twins), {}, {},
                  std::move(tree), 0.0, {}};
  std::vector<std::int32_t> ids;
  // vertex ids in the order latticeMesh added them: used lattice samples ascending, then extras
  {
    std::vector<std::uint8_t> used(lattice + extra.size(), 0);
    for (const LatticeTriangle& t : tris)
      for (std::int32_t v : t.v) used[std::size_t(v)] = 1;
    for (std::size_t i = 0; i < used.size(); ++i)
      if (used[i]) ids.push_back(std::int32_t(i));
  }
  out.vertexSample.resize(ids.size());
  out.vertexNoData.assign(ids.size(), 0);
  std::vector<std::int32_t> vertexOfSample(lattice, -1);
  for (std::size_t v = 0; v < ids.size(); ++v) {
    const bool onLattice = std::size_t(ids[v]) < lattice;
    out.vertexSample[v] = onLattice ? ids[v] : -1;
    if (onLattice) {
      vertexOfSample[std::size_t(ids[v])] = std::int32_t(v);
      if (!noDataMask.empty()) out.vertexNoData[v] = noDataMask[std::size_t(ids[v])];
    }
  }
  const auto value = valueProperty(out.mesh);
  for (const auto& [sample, f] : overrides) {
    const OpenMesh::VertexHandle h(vertexOfSample[std::size_t(sample)]);
    TriMesh::Point p = out.mesh.point(h);
    p[2] = f;
    out.mesh.set_point(h, p);
    out.mesh.property(value, h) = f;
  }
  return out;
}

double thresholdInDataUnits(const LatticeValues& heights, const InsertionSettings& settings,
                            const std::vector<std::uint8_t>& noDataMask) {
  if (!(settings.epsilon >= 0)) throw InvalidArgument("meshTerrain: epsilon must be ≥ 0");
  if (settings.target != ErrorTarget::RelativeToRange) return settings.epsilon;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < heights.n0 * heights.n1; ++i) {
    if (!noDataMask.empty() && noDataMask[i]) continue;
    lo = std::min(lo, heights.values[i]);
    hi = std::max(hi, heights.values[i]);
  }
  return settings.epsilon * (hi > lo ? hi - lo : 0.0);
}

TerrainMesh meshTerrain(const LatticeValues& heights, const InsertionSettings& settings,
                        const std::vector<std::uint8_t>& noDataMask) {
  if (heights.components != 1) throw InvalidArgument("meshTerrain: heights must have one component");
  if (heights.values.size() != heights.n0 * heights.n1) throw InvalidArgument("meshTerrain: heights.values has the wrong size");
  if (settings.levels < -1 || settings.levels > 30) throw InvalidArgument("meshTerrain: levels must be −1 … 30");
  const int levels = settings.levels < 0 ? oneRootLevels(heights.n0, heights.n1) : settings.levels;
  Quadtree tree(heights.n0, heights.n1, levels);
  InsertionReport report;
  report.forcedSplits = refineAlongPolylines(tree, settings.constraints, levels);
  double eps = 0.0;
  std::vector<LatticeTriangle> tris;
  if (settings.target == ErrorTarget::TriangleBudget) {
    refineToBudget(tree, heights, settings.maxTriangles, settings.splitTest, levels, 1, &report);
  } else {
    eps = thresholdInDataUnits(heights, settings, noDataMask);
    refineToThreshold(tree, heights, {eps}, settings.splitTest, settings.guarantee, levels, 1, &report, &tris);
  }
  TerrainMesh out = buildTerrainMesh(std::move(tree), heights, 1, settings.constraints, noDataMask,
                                     LatticeEmbedding::HeightField, tris.empty() ? nullptr : &tris);
  if (settings.simplify && settings.target != ErrorTarget::TriangleBudget)
    report.removedVertices = removeVerticesWithinError(out, heights.values, heights.n0, heights.n1, eps, settings.constraints);
  out.epsilon = eps;
  out.report = report;
  return out;
}

TerrainMesh meshTerrain(const grid::Grid& grid, const InsertionSettings& settings) {
  if (grid.rank() != 2) throw InvalidArgument("meshTerrain: the grid must be 2-D, got rank " + std::to_string(grid.rank()));
  grid::Grid filled = grid;
  if (filled.hasNoData()) grid::fillNoData(filled);
  LatticeValues v{grid.dims[0], grid.dims[1], 1, std::move(filled.values)};
  return meshTerrain(v, settings, grid.noData);
}

void evaluateOnLattice(const wavelet::BSplineField& field, std::size_t n0, std::size_t n1, std::int32_t stride,
                       LatticeValues& out, std::size_t component, std::size_t components) {
  if (field.rank() != 2) throw InvalidArgument("evaluateOnLattice: the field must be 2-D");
  if (stride < 1) throw InvalidArgument("evaluateOnLattice: stride must be ≥ 1");
  out.n0 = n0;
  out.n1 = n1;
  out.components = components;
  out.values.resize(n0 * n1 * components, 0.0);
  std::vector<std::vector<double>> coords(2);
  std::vector<std::size_t> at[2];
  for (int a = 0; a < 2; ++a) {
    const std::int32_t last = std::int32_t(a == 0 ? n0 : n1) - 1;
    detail::forAvailable(0, last, stride, [&](std::int32_t x) {
      coords[std::size_t(a)].push_back(double(x));
      at[a].push_back(std::size_t(x));
    });
  }
  const grid::NdArray lattice = field.evaluateLattice(coords);
  const std::size_t l0 = at[0].size();
  for (std::size_t b = 0; b < at[1].size(); ++b)
    for (std::size_t a = 0; a < l0; ++a) out.at(component, at[0][a], at[1][b]) = lattice.data[a + l0 * b];
}

TerrainMesh meshTerrain(const wavelet::BSplineField& field, std::size_t n0, std::size_t n1,
                        const InsertionSettings& settings, const std::vector<std::uint8_t>& noDataMask) {
  LatticeValues v;
  evaluateOnLattice(field, n0, n1, 1, v);
  return meshTerrain(v, settings, noDataMask);
}

std::vector<std::uint8_t> noDataFaces(const TriMesh& mesh, const std::vector<std::uint8_t>& vertexNoData) {
  std::vector<std::uint8_t> out(mesh.n_faces(), 0);
  if (vertexNoData.empty()) return out;
  for (const auto f : mesh.faces()) {
    bool all = true;
    for (const auto v : mesh.fv_range(f)) all = all && std::size_t(v.idx()) < vertexNoData.size() && vertexNoData[std::size_t(v.idx())];
    out[std::size_t(f.idx())] = all ? 1 : 0;
  }
  return out;
}

} // namespace splinewave::mesh
