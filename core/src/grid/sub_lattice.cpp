// SPDX-License-Identifier: AGPL-3.0-or-later
// A coarser lattice over a grid's domain (see sub_lattice.hpp).
#include "splinewave/grid/sub_lattice.hpp"

#include "splinewave/error.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

namespace splinewave::grid {

bool SubLattice::full() const {
  return std::all_of(step.begin(), step.end(), [](double s) { return s == 1.0; });
}

std::size_t SubLattice::size() const {
  return std::accumulate(dims.begin(), dims.end(), std::size_t(1), std::multiplies<>());
}

std::size_t SubLattice::nearestSample(std::size_t axis, std::size_t l, std::size_t n) const {
  return std::min(n - 1, std::size_t(std::lround(double(l) * step[axis])));
}

SubLattice subLattice(std::span<const std::size_t> dims, std::size_t maxPerAxis, std::size_t maxPoints) {
  if (maxPerAxis < 2) throw InvalidArgument("maxPerAxis: a lattice needs at least 2 points per axis");
  SubLattice v;
  v.dims.assign(dims.begin(), dims.end());
  v.step.assign(dims.size(), 1.0);
  std::size_t longest = 1, total = 1;
  for (std::size_t n : dims) longest = std::max(longest, n), total *= std::max<std::size_t>(n, 1);
  // One factor for every axis: the lattice keeps the data's aspect ratio.
  double factor = std::min(1.0, double(maxPerAxis) / double(longest));
  const std::size_t rank = std::size_t(std::count_if(dims.begin(), dims.end(), [](std::size_t n) { return n > 1; }));
  if (maxPoints > 0 && total > maxPoints && rank > 0)
    factor = std::min(factor, std::pow(double(maxPoints) / double(total), 1.0 / double(rank)));
  if (factor >= 1.0) return v;
  for (std::size_t a = 0; a < dims.size(); ++a) {
    const std::size_t n = dims[a];
    if (n < 2) continue;
    const std::size_t l = std::clamp<std::size_t>(std::size_t(std::floor(double(n) * factor)), 2, n);
    v.dims[a] = l;
    v.step[a] = double(n - 1) / double(l - 1);
  }
  return v;
}

void scaleSampleGeometry(Grid& g, const std::vector<double>& step) {
  for (std::size_t a = 0; a < g.spacing.size() && a < step.size(); ++a) g.spacing[a] *= step[a];
  if (g.geo && step.size() >= 2) {
    // Pixel (i, j)'s centre is gt0 + (i + ½)·gt1 + (j + ½)·gt2: keep pixel 0's centre in place.
    auto& gt = g.geo->geoTransform;
    const double cx = gt[0] + 0.5 * (gt[1] + gt[2]), cy = gt[3] + 0.5 * (gt[4] + gt[5]);
    gt[1] *= step[0], gt[4] *= step[0];
    gt[2] *= step[1], gt[5] *= step[1];
    gt[0] = cx - 0.5 * (gt[1] + gt[2]);
    gt[3] = cy - 0.5 * (gt[4] + gt[5]);
  }
  if (g.medical)
    for (auto& row : g.medical->srow)
      for (std::size_t c = 0; c < 3 && c < step.size(); ++c) row[c] *= step[c];
}

} // namespace splinewave::grid
