// SPDX-License-Identifier: AGPL-3.0-or-later
// No-data filling by push–pull (pull–push, Gortler et al., "The Lumigraph", 1996) plus
// Gauss–Seidel Laplace smoothing of the holes; N-D, linear time (see fill_no_data.hpp).
#include "splinewave/grid/fill_no_data.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace splinewave::grid {

namespace {

/// One pyramid level: values and weights in [0, 1], the known fraction of the cell (0 = hole,
/// 1 = every finer cell below it known).
struct Level {
  std::vector<std::size_t> dims;
  std::vector<double> value;
  std::vector<double> weight;
  std::size_t size() const { return value.size(); }
};

/// Gauss–Seidel sweeps on level k (0 = finest): cascadic schedule, more sweeps where there are
/// fewer cells (holes shrink by 2^rank per level), so the total work stays linear.
constexpr int kFinestSweeps = 8;
constexpr int kMaxSweeps = 64;
int sweepsOnLevel(std::size_t k) {
  return k >= 8 ? kMaxSweeps : std::min(kMaxSweeps, kFinestSweeps << k);
}

std::vector<std::size_t> stridesOf(const std::vector<std::size_t>& dims) {
  std::vector<std::size_t> s(dims.size());
  std::size_t acc = 1;
  for (std::size_t a = 0; a < dims.size(); ++a) s[a] = acc, acc *= dims[a];
  return s;
}

/// Advances the multi-index \p idx over \p dims (x fastest); false after the last cell.
bool nextIndex(std::vector<std::size_t>& idx, const std::vector<std::size_t>& dims) {
  for (std::size_t a = 0; a < dims.size(); ++a) {
    if (++idx[a] < dims[a]) return true;
    idx[a] = 0;
  }
  return false;
}

bool hasHole(const Level& l) {
  return std::any_of(l.weight.begin(), l.weight.end(), [](double w) { return w == 0.0; });
}

/// Averages \p fine down by 2 per axis: value = Σ w·v / Σ w over the (up to 2^rank) children,
/// weight = Σ w / number of children.
Level pushDown(const Level& fine) {
  const std::size_t rank = fine.dims.size();
  Level coarse;
  coarse.dims.resize(rank);
  for (std::size_t a = 0; a < rank; ++a) coarse.dims[a] = (fine.dims[a] + 1) / 2;
  std::size_t n = 1;
  for (std::size_t d : coarse.dims) n *= d;
  coarse.value.assign(n, 0.0);
  coarse.weight.assign(n, 0.0);
  std::vector<double> children(n, 0.0);
  const auto cs = stridesOf(coarse.dims);
  std::vector<std::size_t> idx(rank, 0);
  for (std::size_t i = 0; i < fine.size(); ++i, nextIndex(idx, fine.dims)) {
    const double w = fine.weight[i];
    std::size_t c = 0;
    for (std::size_t a = 0; a < rank; ++a) c += (idx[a] / 2) * cs[a];
    children[c] += 1.0;
    if (w == 0.0) continue;
    coarse.weight[c] += w;
    coarse.value[c] += w * fine.value[i];
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (coarse.weight[c] > 0) {
      coarse.value[c] /= coarse.weight[c];
      coarse.weight[c] = coarse.weight[c] / children[c];
    }
  }
  return coarse;
}

/// Blends multilinear interpolation of \p coarse into the cells of \p fine with weight < 1:
/// v = w·v + (1 − w)·interp. Fine cell i's centre is at coarse coordinate (i − ½)/2.
void pullUp(const Level& coarse, Level& fine) {
  const std::size_t rank = fine.dims.size();
  const auto cs = stridesOf(coarse.dims);
  // Per axis and fine index: lower coarse index and fraction.
  std::vector<std::vector<std::size_t>> lo(rank);
  std::vector<std::vector<double>> frac(rank);
  for (std::size_t a = 0; a < rank; ++a) {
    const std::size_t nc = coarse.dims[a];
    lo[a].resize(fine.dims[a]);
    frac[a].resize(fine.dims[a]);
    for (std::size_t i = 0; i < fine.dims[a]; ++i) {
      if (nc == 1) {
        lo[a][i] = 0, frac[a][i] = 0;
        continue;
      }
      const double x = std::clamp((double(i) - 0.5) / 2.0, 0.0, double(nc - 1));
      const std::size_t l = std::min(std::size_t(x), nc - 2);
      lo[a][i] = l, frac[a][i] = x - double(l);
    }
  }
  const std::size_t corners = std::size_t(1) << rank;
  std::vector<std::size_t> idx(rank, 0);
  for (std::size_t i = 0; i < fine.size(); ++i, nextIndex(idx, fine.dims)) {
    const double w = fine.weight[i];
    if (w >= 1.0) continue;
    double interp = 0.0;
    for (std::size_t corner = 0; corner < corners; ++corner) {
      double weight = 1.0;
      std::size_t c = 0;
      for (std::size_t a = 0; a < rank; ++a) {
        const double f = frac[a][idx[a]];
        const bool upper = (corner >> a) & 1;
        if (upper && coarse.dims[a] == 1) {
          weight = 0.0;
          break;
        }
        weight *= upper ? f : 1.0 - f;
        c += (lo[a][idx[a]] + (upper ? 1 : 0)) * cs[a];
      }
      if (weight != 0.0) interp += weight * coarse.value[c];
    }
    fine.value[i] = w * fine.value[i] + (1.0 - w) * interp;
  }
}

/// Gauss–Seidel sweeps of the Laplace equation over \p holes (the cells of \p l that are not
/// fully known; fully known cells are fixed): each becomes the mean of its axis neighbours
/// inside the grid (zero normal derivative at the grid boundary). Partially known coarse cells
/// are relaxed too, because their average is biased towards their known children.
void laplaceSweeps(Level& l, const std::vector<std::size_t>& holes, int sweeps) {
  const std::size_t rank = l.dims.size();
  const auto st = stridesOf(l.dims);
  std::vector<std::size_t> idx(rank);
  for (int s = 0; s < sweeps; ++s) {
    for (std::size_t h : holes) {
      std::size_t rest = h;
      for (std::size_t a = 0; a < rank; ++a) idx[a] = rest % l.dims[a], rest /= l.dims[a];
      double sum = 0.0;
      int count = 0;
      for (std::size_t a = 0; a < rank; ++a) {
        if (idx[a] > 0) sum += l.value[h - st[a]], ++count;
        if (idx[a] + 1 < l.dims[a]) sum += l.value[h + st[a]], ++count;
      }
      if (count > 0) l.value[h] = sum / count;
    }
  }
}

std::vector<std::size_t> holesOf(const Level& l) {
  std::vector<std::size_t> holes;
  for (std::size_t i = 0; i < l.size(); ++i)
    if (l.weight[i] < 1.0) holes.push_back(i);
  return holes;
}

} // namespace

void fillNoData(Grid& g) {
  if (g.noData.empty() || !g.hasNoData()) return;
  assert(g.noData.size() == g.values.size() && g.values.size() == g.size());

  std::vector<Level> pyramid(1);
  Level& finest = pyramid[0];
  finest.dims = g.dims;
  finest.value = g.values;
  finest.weight.resize(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    finest.weight[i] = g.noData[i] ? 0.0 : 1.0;
    if (g.noData[i]) finest.value[i] = 0.0;
  }
  auto isPoint = [](const Level& l) {
    return std::all_of(l.dims.begin(), l.dims.end(), [](std::size_t d) { return d == 1; });
  };
  while (hasHole(pyramid.back()) && !isPoint(pyramid.back())) pyramid.push_back(pushDown(pyramid.back()));

  // Coarsest level: any hole left means no known value at all.
  for (std::size_t i = 0; i < pyramid.back().size(); ++i)
    if (pyramid.back().weight[i] == 0.0) pyramid.back().value[i] = 0.0;

  for (std::size_t k = pyramid.size() - 1; k-- > 0;) {
    Level& fine = pyramid[k];
    const std::vector<std::size_t> holes = holesOf(fine);
    pullUp(pyramid[k + 1], fine);
    laplaceSweeps(fine, holes, sweepsOnLevel(k));
    pyramid.resize(k + 1); // free the coarser level
  }

  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.noData[i]) g.values[i] = pyramid[0].value[i];
}

} // namespace splinewave::grid
