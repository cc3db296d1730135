// SPDX-License-Identifier: AGPL-3.0-or-later
// Octree point insertion (paper §4.2): cells compared with the trilinear interpolant of their
// corners, split into 8 above the threshold; channel-wise progressive refinement with
// ε(m) = ε0 · e^(M−m) (eq. 9); a tetrahedron budget (§1.2) by worst cells first; constraint
// polylines keep their neighbourhood (§3.3, Fig. 10).
#include "splinewave/mesh/octree_refiner.hpp"

#include "splinewave/error.hpp"
#include "splinewave/mesh/octree_tet_split.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <queue>
#include <string>

namespace splinewave::mesh {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::array<std::size_t, 3> toDims3(const std::vector<std::size_t>& dims) {
  if (dims.size() != 3)
    throw InvalidArgument("dims: octree insertion needs a 3-D grid, got rank " + std::to_string(dims.size()));
  return {dims[0], dims[1], dims[2]};
}

/// Squared distance from point p to segment [a, b].
double segmentDistance2(const double* p, const double* a, const double* b) {
  double ab[3], ap[3], len2 = 0, t = 0;
  for (int i = 0; i < 3; ++i) ab[i] = b[i] - a[i], ap[i] = p[i] - a[i], len2 += ab[i] * ab[i], t += ab[i] * ap[i];
  t = len2 > 0 ? std::clamp(t / len2, 0.0, 1.0) : 0.0;
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double d = ap[i] - t * ab[i];
    d2 += d * d;
  }
  return d2;
}

} // namespace

OctreeRefiner::OctreeRefiner(const std::vector<std::size_t>& dims, int levels, OctreeRefineSettings settings)
    : m_settings(std::move(settings)), m_tree(toDims3(dims), levels) {
  if (!std::isfinite(m_settings.epsilon) || m_settings.epsilon < 0)
    throw InvalidArgument("epsilon: must be finite and ≥ 0, got " + std::to_string(m_settings.epsilon));
  for (std::size_t i = 0; i < m_settings.constraints.size(); ++i) {
    constraint::validatePolyline(m_settings.constraints[i], i);
    if (m_settings.constraints[i].rank != 3)
      throw InvalidArgument("constraints: polyline " + std::to_string(i) + " has rank " +
                            std::to_string(m_settings.constraints[i].rank) + "; a volume needs rank 3");
  }
  m_values.assign(dims[0] * dims[1] * dims[2], std::numeric_limits<double>::quiet_NaN());
}

double OctreeRefiner::epsilon(int s) const {
  const double range = m_settings.relativeEpsilon ? (std::isfinite(m_range) ? m_range : 0.0) : 1.0;
  double e = m_settings.epsilon * range;
  if (!m_oneShot && m_settings.exponentialThreshold) e *= std::exp(double(levels() - s));
  return e;
}

void OctreeRefiner::resolveRange() {
  if (std::isfinite(m_range)) return;
  m_range = std::isfinite(m_settings.valueRange) ? m_settings.valueRange : m_latticeMax - m_latticeMin;
}

/// The lattice coordinates of one axis: multiples of \p spacing below \p last, then last.
static std::vector<std::uint32_t> latticeAxis(std::uint32_t spacing, std::uint32_t last) {
  std::vector<std::uint32_t> x;
  for (std::uint32_t v = 0; v < last; v += spacing) x.push_back(v);
  x.push_back(last);
  return x;
}

void OctreeRefiner::evaluateLattice(const wavelet::BSplineField& field, std::uint32_t spacing, OctreeStepReport& report) {
  if (field.rank() != 3)
    throw InvalidArgument("field: octree insertion needs a 3-D field, got rank " + std::to_string(field.rank()));
  const auto t0 = Clock::now();
  const auto& d = dims();
  std::vector<std::uint32_t> axes[3];
  std::vector<std::vector<double>> coords(3);
  for (std::size_t a = 0; a < 3; ++a) {
    axes[a] = latticeAxis(spacing, std::uint32_t(d[a] - 1));
    coords[a].assign(axes[a].begin(), axes[a].end());
  }
  const grid::NdArray v = field.evaluateLattice(coords);
  std::fill(m_values.begin(), m_values.end(), std::numeric_limits<double>::quiet_NaN());
  const std::size_t n0 = coords[0].size(), n1 = coords[1].size();
  m_latticeMin = std::numeric_limits<double>::infinity();
  m_latticeMax = -m_latticeMin;
  for (std::size_t k = 0; k < coords[2].size(); ++k)
    for (std::size_t j = 0; j < n1; ++j) {
      const double* src = v.data.data() + n0 * (j + n1 * k);
      const std::size_t row = m_tree.sampleIndex(0, axes[1][j], axes[2][k]);
      for (std::size_t i = 0; i < n0; ++i) {
        m_values[row + axes[0][i]] = src[i];
        m_latticeMin = std::min(m_latticeMin, src[i]);
        m_latticeMax = std::max(m_latticeMax, src[i]);
      }
    }
  m_field = field;
  report.evaluateMs = msSince(t0);
}

double OctreeRefiner::value(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
  const double v = m_values[m_tree.sampleIndex(x, y, z)];
  if (!std::isnan(v)) return v;
  const double p[3] = {double(x), double(y), double(z)};
  return m_field.value(p);
}

double OctreeRefiner::cellError(const OctreeNode& node, std::uint32_t spacing, bool onlyOdd, double stopAbove) const {
  const std::uint32_t h = m_tree.cellSize(node);
  if (h <= spacing) return 0.0;
  const auto hi = m_tree.upper(node);
  // Per axis: the lattice points lo + i·spacing below the (clipped) upper corner, then that
  // corner; odd = an odd multiple of spacing (the upper corner never is).
  struct Axis {
    std::vector<std::uint32_t> x;
    std::vector<char> odd;
    std::vector<double> t;
  };
  thread_local Axis axes[3];
  for (std::size_t a = 0; a < 3; ++a) {
    Axis& ax = axes[a];
    ax.x.clear(), ax.odd.clear(), ax.t.clear();
    const double len = double(hi[a] - node.lo[a]);
    for (std::uint32_t x = node.lo[a]; x < hi[a]; x += spacing) {
      ax.x.push_back(x);
      ax.odd.push_back(((x / spacing) & 1u) != 0);
      ax.t.push_back(double(x - node.lo[a]) / len);
    }
    ax.x.push_back(hi[a]);
    ax.odd.push_back(false);
    ax.t.push_back(1.0);
  }
  double c[8];
  for (int i = 0; i < 8; ++i)
    c[i] = value(i & 1 ? hi[0] : node.lo[0], i & 2 ? hi[1] : node.lo[1], i & 4 ? hi[2] : node.lo[2]);
  const Axis &X = axes[0], &Y = axes[1], &Z = axes[2];
  double worst = 0.0;
  const std::size_t nx = X.x.size(), ny = Y.x.size(), nz = Z.x.size();
  for (std::size_t k = 0; k < nz; ++k) {
    const double tz = Z.t[k];
    for (std::size_t j = 0; j < ny; ++j) {
      const double ty = Y.t[j];
      // Bilinear in (y, z) along the x-edges, then linear in x.
      const double a0 = (c[0] * (1 - ty) + c[2] * ty) * (1 - tz) + (c[4] * (1 - ty) + c[6] * ty) * tz;
      const double a1 = (c[1] * (1 - ty) + c[3] * ty) * (1 - tz) + (c[5] * (1 - ty) + c[7] * ty) * tz;
      const bool edgeYZ = (j == 0 || j + 1 == ny) && (k == 0 || k + 1 == nz);
      const bool oddYZ = Y.odd[j] || Z.odd[k];
      const std::size_t row = m_tree.sampleIndex(0, Y.x[j], Z.x[k]);
      for (std::size_t i = 0; i < nx; ++i) {
        if (edgeYZ && (i == 0 || i + 1 == nx)) continue; // a corner
        if (onlyOdd && !oddYZ && !X.odd[i]) continue;
        double f = m_values[row + X.x[i]];
        if (std::isnan(f)) f = value(X.x[i], Y.x[j], Z.x[k]);
        const double tx = X.t[i];
        const double e = std::abs(f - (a0 * (1 - tx) + a1 * tx));
        if (e > worst) {
          worst = e;
          if (worst > stopAbove) return worst;
        }
      }
    }
  }
  return worst;
}

std::size_t OctreeRefiner::applyConstraints(std::uint32_t spacing) {
  std::size_t splits = 0;
  const auto& d = dims();
  for (const auto& poly : m_settings.constraints) {
    const std::size_t nv = poly.vertexCount();
    const std::size_t segments = nv == 1 ? 1 : (poly.closed && nv > 2 ? nv : nv - 1);
    const double w = poly.width, w2 = w * w;
    for (std::size_t s = 0; s < segments; ++s) {
      const double* a = &poly.coords[3 * s];
      const double* b = &poly.coords[3 * ((s + 1) % nv)];
      std::array<std::uint32_t, 3> lo{}, hi{};
      bool empty = false;
      for (std::size_t ax = 0; ax < 3; ++ax) {
        const double mn = std::min(a[ax], b[ax]) - w, mx = std::max(a[ax], b[ax]) + w;
        const double last = double(d[ax] - 1);
        if (mx < 0 || mn > last) empty = true;
        const double l = std::ceil(std::max(mn, 0.0) / spacing) * spacing;
        const double u = std::floor(std::min(mx, last) / spacing) * spacing;
        if (u < l) empty = true;
        lo[ax] = std::uint32_t(std::max(l, 0.0));
        hi[ax] = std::uint32_t(std::max(u, 0.0));
      }
      if (empty) continue;
      for (std::uint32_t z = lo[2]; z <= hi[2]; z += spacing)
        for (std::uint32_t y = lo[1]; y <= hi[1]; y += spacing)
          for (std::uint32_t x = lo[0]; x <= hi[0]; x += spacing) {
            const double p[3] = {double(x), double(y), double(z)};
            if (segmentDistance2(p, a, b) <= w2) splits += m_tree.insertVertex({x, y, z});
          }
    }
  }
  return splits;
}

OctreeStepReport OctreeRefiner::addLevel(const wavelet::BSplineField& field) {
  if (m_oneShot) throw InvalidArgument("addLevel: the refiner already ran one-shot insertion");
  if (m_step >= levels())
    throw InvalidArgument("addLevel: all " + std::to_string(levels() + 1) + " levels were already added");
  const int s = m_step + 1;
  OctreeStepReport report;
  report.level = s;
  const std::uint32_t spacing = std::uint32_t(1) << (levels() - s);
  evaluateLattice(field, spacing, report);
  const auto t0 = Clock::now();
  if (s >= 1) {
    resolveRange();
    report.epsilon = epsilon(s);
    std::vector<std::size_t> work, fresh;
    for (std::size_t i : m_tree.leaves())
      if (m_tree.cellSize(m_tree.node(i)) > spacing) work.push_back(i);
    while (!work.empty()) {
      const std::size_t i = work.back();
      work.pop_back();
      if (cellError(m_tree.node(i), spacing, true, report.epsilon) <= report.epsilon) continue;
      fresh.clear();
      m_tree.split(i, fresh);
      ++report.splits;
      for (std::size_t child : fresh)
        if (m_tree.cellSize(m_tree.node(child)) > spacing) work.push_back(child);
    }
  }
  report.splits += applyConstraints(spacing);
  finishStep(report, s, msSince(t0));
  return report;
}

OctreeStepReport OctreeRefiner::beginOneShot(const wavelet::BSplineField& field, const char* caller) {
  if (m_step >= 0) throw InvalidArgument(std::string(caller) + ": the refiner is not fresh (levels were added)");
  m_oneShot = true;
  OctreeStepReport report;
  report.level = levels();
  evaluateLattice(field, 1, report);
  resolveRange();
  report.epsilon = epsilon(levels());
  return report;
}

void OctreeRefiner::finishStep(OctreeStepReport& report, int step, double refineMs) {
  m_step = step;
  report.refineMs = refineMs;
  report.leaves = m_tree.leafCount();
  report.keptVertices = m_tree.keptCount();
}

OctreeStepReport OctreeRefiner::refineOneShot(const wavelet::BSplineField& field, OneShotCheck check) {
  OctreeStepReport report = beginOneShot(field, "refineOneShot");
  const auto t0 = Clock::now();
  std::vector<std::size_t> work = m_tree.leaves();
  while (!work.empty()) {
    const std::size_t i = work.back();
    work.pop_back();
    const std::uint32_t h = m_tree.cellSize(m_tree.node(i));
    if (h < 2) continue;
    const std::uint32_t spacing = check == OneShotCheck::Midpoints ? h / 2 : 1;
    if (cellError(m_tree.node(i), spacing, false, report.epsilon) <= report.epsilon) continue;
    m_tree.split(i, work);
    ++report.splits;
  }
  report.splits += applyConstraints(1);
  if (check == OneShotCheck::PiecewiseLinear) {
    // Split where the tetrahedra of the (balanced) tree miss a sample by more than ε (or put it
    // on the wrong side of the isovalue); a
    // neighbour's refinement can change a leaf's tetrahedra, so check again until none does.
    const SampleValue value = [this](std::uint32_t x, std::uint32_t y, std::uint32_t z) { return this->value(x, y, z); };
    while (true) {
      report.splits += balanceOctree(m_tree);
      const auto bad = octreeTetSplitErrorLeaves(m_tree, value, report.epsilon, nullptr, m_settings.isovalue);
      if (bad.empty()) break;
      for (std::size_t i : bad) report.splits += m_tree.split(i) ? 1 : 0;
    }
  }
  finishStep(report, levels(), msSince(t0));
  return report;
}

OctreeStepReport OctreeRefiner::refineToBudget(const wavelet::BSplineField& field, std::size_t maxTetrahedra) {
  OctreeStepReport report = beginOneShot(field, "refineToBudget");
  report.epsilon = 0;
  const auto t0 = Clock::now();
  applyConstraints(1);
  const Octree initial = m_tree;
  // Greedy order: the leaf of largest trilinear error over all its samples first; record the
  // split sequence until 6 tetrahedra per leaf (a lower bound of the split's count) exceed the
  // budget.
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry> queue;
  auto push = [&](std::size_t i) {
    if (m_tree.cellSize(m_tree.node(i)) < 2) return;
    const double e = cellError(m_tree.node(i), 1, false, std::numeric_limits<double>::infinity());
    if (e > 0) queue.push({e, i});
  };
  for (std::size_t i : m_tree.leaves()) push(i);
  std::vector<std::size_t> order, fresh;
  while (!queue.empty() && 6 * m_tree.leafCount() <= maxTetrahedra) {
    const std::size_t i = queue.top().second;
    queue.pop();
    fresh.clear();
    m_tree.split(i, fresh);
    order.push_back(i);
    for (std::size_t child : fresh) push(child);
  }
  // The largest prefix whose conforming split fits (binary search; counts grow with splits).
  auto replay = [&](std::size_t count) {
    Octree t = initial;
    for (std::size_t k = 0; k < count; ++k) t.split(order[k]);
    return t;
  };
  std::size_t lo = 0, hi = order.size();
  if (octreeTetSplitCount(m_tree) > maxTetrahedra) {
    while (lo < hi) {
      const std::size_t mid = (lo + hi + 1) / 2;
      if (octreeTetSplitCount(replay(mid)) <= maxTetrahedra)
        lo = mid;
      else
        hi = mid - 1;
    }
    m_tree = replay(lo);
  } else {
    lo = order.size();
  }
  report.splits = lo;
  finishStep(report, levels(), msSince(t0));
  return report;
}

} // namespace splinewave::mesh
